// VoronoiLocalCut: walks along the cell faces' boundaries finding which corners and edge parts are inside the mesh.
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    internal static unsafe partial class VoronoiLocalCut
    {
        // A polytope edge the surface does not cross is inside or outside along its whole length: the corners' status
        // spread along such edges; false on a contradiction. An open input's surface may end at a hole between two
        // corners of such an edge (a face's walk then finds one inside and another face's walk the other outside):
        // when `lenient`, a contradicting edge spreads nothing and each corner keeps its status (a face whose corners
        // then disagree is capped by its closed loops only, as the plane cut caps an open section).
        static bool Spread(bool lenient, ref VoronoiLocalScratch s)
        {
            bool spread = true;
            while (spread)
            {
                spread = false;
                for (int f = 0; f < s.Faces.Length; f++)
                {
                    int3 face = s.Faces[f];
                    for (int k = 0; k < face.y; k++)
                    {
                        int v = s.FaceVerts[face.x + k], w = s.FaceVerts[face.x + (k + 1) % face.y];
                        sbyte sv = s.Status[v], sw = s.Status[w];
                        if (sv == sw)
                            continue;
                        if (CrossingsOn(face.z, s.Faces[s.FaceNeighbour[face.x + k]].z, ref s) != 0)
                            continue;
                        if (sv != 0 && sw != 0)
                        {
                            if (lenient)
                                continue;
                            return false;
                        }
                        s.Status[v] = sv != 0 ? sv : sw;
                        s.Status[w] = sv != 0 ? sv : sw;
                        spread = true;
                    }
                }
            }
            return true;
        }

        static int CrossingsOn(int planeA, int planeB, ref VoronoiLocalScratch s)
        {
            int lo = math.min(planeA, planeB), hi = math.max(planeA, planeB);
            int count = 0;
            for (int i = 0; i < s.Triples.Length; i++)
                if (s.Triples[i].y == lo && s.Triples[i].z == hi)
                    count++;
            return count;
        }

        // What a walk does: only check, also record the corners' status, or also add the cap's edges.
        const int k_Check = 0, k_Record = 1, k_Emit = 2;

        // Walks face f's boundary counter-clockwise (seen from outside) through its corners and the points where the
        // surface crosses its edges: a crossing that ends a section chain of the face starts an inside interval, one
        // that starts a chain ends it. False on a contradiction (with the corners' status so far too); k_Record
        // records the corners' inside/outside status, k_Emit adds the inside intervals to the cap's edges (a face
        // without crossings: its whole boundary when its corners are inside).
        static bool Walk(int f, int mode, ref VoronoiLocalScratch s)
        {
            int3 face = s.Faces[f];
            int plane = face.z;
            for (int i = s.SectionStart[plane]; i < s.SectionStart[plane + 1]; i++)
            {
                int3 section = s.Sections[i];
                s.PointRole[section.x] |= 1;
                s.PointRole[section.y] |= 2;
            }
            bool ok = WalkRoles(face, plane, mode, ref s);
            for (int i = s.SectionStart[plane]; i < s.SectionStart[plane + 1]; i++)
            {
                int3 section = s.Sections[i];
                s.PointRole[section.x] = 0;
                s.PointRole[section.y] = 0;
            }
            return ok;
        }

        static bool WalkRoles(int3 face, int plane, int mode, ref VoronoiLocalScratch s)
        {
            bool emit = mode == k_Emit;
            int ends = 0;
            for (int i = s.SectionStart[plane]; i < s.SectionStart[plane + 1]; i++)
            {
                int3 section = s.Sections[i];
                if (s.PointRole[section.x] == 1)
                    ends++;
                if (s.PointRole[section.y] == 2)
                    ends++;
            }
            s.Items.Clear();
            s.ItemT.Clear();
            int crossings = 0, firstCrossing = -1;
            for (int k = 0; k < face.y; k++)
            {
                int v = s.FaceVerts[face.x + k], w = s.FaceVerts[face.x + (k + 1) % face.y];
                int other = s.Faces[s.FaceNeighbour[face.x + k]].z;
                s.Items.Add(new int2(v, 0));
                s.ItemT.Add(-1f);
                int start = s.Items.Length;
                int lo = math.min(plane, other), hi = math.max(plane, other);
                float3 pv = s.PolyPoints[v], along = s.PolyPoints[w] - pv;
                float lengthSq = math.lengthsq(along);
                for (int i = 0; i < s.Triples.Length; i++)
                {
                    int3 triple = s.Triples[i];
                    if (triple.y != lo || triple.z != hi)
                        continue;
                    float t = math.dot(s.PointPos[triple.x] - pv, along) / lengthSq;
                    int at = s.Items.Length;
                    s.Items.Add(new int2(triple.x, 1));
                    s.ItemT.Add(t);
                    while (at > start && s.ItemT[at - 1] > t)
                    {
                        s.Items[at] = s.Items[at - 1];
                        s.ItemT[at] = s.ItemT[at - 1];
                        at--;
                    }
                    s.Items[at] = new int2(triple.x, 1);
                    s.ItemT[at] = t;
                    crossings++;
                }
                if (firstCrossing < 0 && s.Items.Length > start)
                    firstCrossing = start;
            }
            if (ends != crossings)
                return false;
            int n = s.Items.Length;
            if (crossings == 0)
            {
                if (!emit)
                    return true;
                sbyte status = s.Status[s.FaceVerts[face.x]];
                for (int k = 1; k < face.y; k++)
                    if (s.Status[s.FaceVerts[face.x + k]] != status)
                        return false;
                if (status == 0)
                    return false;
                if (status > 0)
                    for (int k = 0; k < face.y; k++)
                    {
                        s.Cap.EdgeFrom.Add(LocalOf(s.FaceVerts[face.x + k], 0, ref s));
                        s.Cap.EdgeTo.Add(LocalOf(s.FaceVerts[face.x + (k + 1) % face.y], 0, ref s));
                    }
                return true;
            }
            bool inside;
            byte role0 = s.PointRole[s.Items[firstCrossing].x];
            if (role0 == 2)
                inside = true;
            else if (role0 == 1)
                inside = false;
            else
                return false;
            for (int j = 1; j <= n; j++)
            {
                int2 previous = s.Items[(firstCrossing + j - 1) % n];
                int2 item = s.Items[(firstCrossing + j) % n];
                if (inside && emit)
                {
                    s.Cap.EdgeFrom.Add(LocalOf(previous.x, previous.y, ref s));
                    s.Cap.EdgeTo.Add(LocalOf(item.x, item.y, ref s));
                }
                if (item.y == 0)
                {
                    sbyte status = (sbyte)(inside ? 1 : -1);
                    if (s.Status[item.x] != 0 && s.Status[item.x] != status)
                        return false;
                    if (mode != k_Check)
                        s.Status[item.x] = status;
                    continue;
                }
                byte role = s.PointRole[item.x];
                if (role == 2 && !inside)
                    inside = true;
                else if (role == 1 && inside)
                    inside = false;
                else
                    return false;
            }
            return true;
        }
    }
}
