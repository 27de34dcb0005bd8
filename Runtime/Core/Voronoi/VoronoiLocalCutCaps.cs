// VoronoiLocalCut: each cell face's cap, bounded by its sections and the inside parts of its edges, triangulated once.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    internal static unsafe partial class VoronoiLocalCut
    {
        static bool BuildCaps(in MeshSource mesh, in VoronoiTriangleGrid grid, int first, Aabb bounds, bool inputClosed,
            in CutOptions options, ref MeshBuffers output, ref VoronoiLocalScratch s)
        {
            int corners = s.PolyPoints.Length, points = s.PointPos.Length;
            s.Status.ResizeUninitialized(corners);
            s.CornerLocal.ResizeUninitialized(corners);
            for (int v = 0; v < corners; v++)
            {
                s.Status[v] = 0;
                s.CornerLocal[v] = -1;
            }
            s.PointLocal.ResizeUninitialized(points);
            s.PointRole.ResizeUninitialized(points);
            for (int p = 0; p < points; p++)
            {
                s.PointLocal[p] = -1;
                s.PointRole[p] = 0;
            }
            // The box is outside the piece: so is every point of its faces.
            for (int f = 0; f < s.Faces.Length; f++)
            {
                int3 face = s.Faces[f];
                if (face.z >= 0)
                    continue;
                for (int k = 0; k < face.y; k++)
                    s.Status[s.FaceVerts[face.x + k]] = -1;
            }
            JoinSamePositions(ref s);
            GroupSections(ref s);
            s.CapPositions.Clear();
            s.CapSource.Clear();
            // An open input's face whose walk does not alternate (a section chain ending at a hole of the surface) records
            // nothing and is capped as the plane cut caps an open section: its closed loops only.
            bool lenient = !inputClosed;
            s.FaceOpen.ResizeUninitialized(s.Faces.Length);
            for (int f = 0; f < s.Faces.Length; f++)
            {
                s.FaceOpen[f] = 0;
                if (s.Faces[f].z < 0)
                    continue;
                if (lenient && !Walk(f, k_Check, ref s))
                    s.FaceOpen[f] = 1;
                else if (!Walk(f, k_Record, ref s))
                    return false;
            }
            if (!Spread(lenient, ref s))
                return false;
            // A part of the polytope's edges the surface crosses nowhere: one of its corners is tested against the piece.
            for (int v = 0; v < s.FaceVerts.Length; v++)
            {
                int corner = s.FaceVerts[v];
                if (s.Status[corner] != 0)
                    continue;
                int inside = ContainsEveryway(mesh, grid, first, s.PolyPoints[corner]);
                if (inside == 0)
                    return false;
                s.Status[corner] = (sbyte)inside;
                if (!Spread(lenient, ref s))
                    return false;
            }

            float scale = math.max(math.length(bounds.Max - bounds.Min), math.cmax(math.max(math.abs(bounds.Min), math.abs(bounds.Max))));
            int stride = mesh.Layout.Stride;
            float* temp = s.Temp.GetUnsafePtr();
            for (int f = 0; f < s.Faces.Length; f++)
            {
                int3 face = s.Faces[f];
                int plane = face.z;
                if (plane < 0)
                    continue;
                s.CapPositions.Clear();
                s.CapSource.Clear();
                SectionEdges(plane, ref s);
                bool walked = s.FaceOpen[f] == 0 && Walk(f, k_Emit, ref s);
                int count = s.CapPositions.Length;
                if (walked && count > 0)
                    walked = Triangulate(plane, scale, true, ref s);
                if (!walked && lenient)
                {
                    ForgetCapPoints(ref s);
                    SectionEdges(plane, ref s);
                    count = s.CapPositions.Length;
                    walked = true;
                    if (count > 0 && !Triangulate(plane, scale, false, ref s))
                        count = 0;
                }
                if (walked && count > 0)
                {
                    float4 pl = s.Planes[plane];
                    float3 n = pl.xyz;
                    Axes(n, out float3 u, out float3 v);
                    float3 normal = -s.Keep[plane] * n;
                    float tangentSign = math.dot(normal, n) > 0f ? 1f : -1f;
                    int baseVertex = output.VertexCount;
                    for (int i = 0; i < s.CapPositions.Length; i++)
                    {
                        float3 p = s.CapPositions[i];
                        if (stride > 0)
                        {
                            float2 uv = new float2(math.dot(p, u), math.dot(p, v)) / options.CapMetresPerUv + options.CapUvOffset;
                            VertexAttributes.WriteCap(mesh.Layout, normal, u, tangentSign, options.CapColor, uv, temp);
                        }
                        output.AddVertex(p, temp);
                    }
                    for (int i = 0; i < s.CapTriangles.Length; i++)
                    {
                        int3 t = s.CapTriangles[i];
                        AddTriangle(baseVertex + t.x, baseVertex + t.y, baseVertex + t.z, ref output);
                    }
                }
                ForgetCapPoints(ref s);
                if (!walked)
                    return false;
            }
            return true;
        }

        // The cap's edges: the section segments the surface makes on `plane`, as cap points (replacing any edges).
        static void SectionEdges(int plane, ref VoronoiLocalScratch s)
        {
            s.Cap.EdgeFrom.Clear();
            s.Cap.EdgeTo.Clear();
            for (int i = s.SectionStart[plane]; i < s.SectionStart[plane + 1]; i++)
            {
                int3 section = s.Sections[i];
                s.Cap.EdgeFrom.Add(LocalOf(section.x, 1, ref s));
                s.Cap.EdgeTo.Add(LocalOf(section.y, 1, ref s));
            }
        }

        // Empties the face's cap points, and the surface points' and corners' entries for them.
        static void ForgetCapPoints(ref VoronoiLocalScratch s)
        {
            for (int i = 0; i < s.CapSource.Length; i++)
            {
                int source = s.CapSource[i];
                if (source >= 0)
                    s.PointLocal[source] = -1;
                else
                    s.CornerLocal[-1 - source] = -1;
            }
            s.CapPositions.Clear();
            s.CapSource.Clear();
        }

        // Section endpoints at the same position (the two sides of a UV or normal seam, whose input edges are different
        // index pairs) become one point of the caps: the first of them.
        static void JoinSamePositions(ref VoronoiLocalScratch s)
        {
            int capacity = ExactPositionTable.Capacity(s.PointPos.Length);
            s.Slots.ResizeUninitialized(capacity);
            int* slots = s.Slots.GetUnsafePtr();
            UnsafeUtility.MemSet(slots, 0xFF, (long)capacity * sizeof(int));
            float3* positions = s.PointPos.GetUnsafePtr();
            for (int i = 0; i < s.Sections.Length; i++)
            {
                int3 section = s.Sections[i];
                s.Sections[i] = new int3(First(section.x, slots, capacity - 1, positions),
                    First(section.y, slots, capacity - 1, positions), section.z);
            }
        }

        // Orders the section segments by plane, each plane's in the order they were made (a stable counting sort), and
        // s.SectionStart[k] to where plane k's begin: a face's walk and edges read only its own.
        static void GroupSections(ref VoronoiLocalScratch s)
        {
            int planes = s.Planes.Length, count = s.Sections.Length;
            s.SectionStart.ResizeUninitialized(planes + 1);
            int* start = s.SectionStart.GetUnsafePtr();
            UnsafeUtility.MemClear(start, (long)(planes + 1) * sizeof(int));
            int3* sections = s.Sections.GetUnsafePtr();
            for (int i = 0; i < count; i++)
                start[sections[i].z + 1]++;
            for (int k = 0; k < planes; k++)
                start[k + 1] += start[k];
            s.SectionsByPlane.ResizeUninitialized(count);
            int3* grouped = s.SectionsByPlane.GetUnsafePtr();
            // start[k] runs up to plane k's end while filling, then is shifted back.
            for (int i = 0; i < count; i++)
                grouped[start[sections[i].z]++] = sections[i];
            for (int k = planes; k > 0; k--)
                start[k] = start[k - 1];
            start[0] = 0;
            NativeList<int3> ungrouped = s.Sections;
            s.Sections = s.SectionsByPlane;
            s.SectionsByPlane = ungrouped;
        }

        static int First(int point, int* slots, int mask, float3* positions)
        {
            int found = ExactPositionTable.Find(slots, mask, positions, positions[point], out int slot);
            if (found >= 0)
                return found;
            slots[slot] = point;
            return point;
        }

        // The plane cut's basis of a plane, cross(U, V) = normal, from the normal alone.
        static void Axes(float3 normal, out float3 u, out float3 v)
        {
            float3 helper = math.abs(normal.x) < 0.9f ? new float3(1f, 0f, 0f) : new float3(0f, 1f, 0f);
            u = math.normalize(math.cross(helper, normal));
            v = math.cross(normal, u);
        }

        // Loops and ears of the cap in s.Cap's edges; false when the loops run the wrong way, and when `strict`, also when
        // a loop stays open or is dropped (otherwise those are left uncapped, as the plane cut leaves an open section).
        static bool Triangulate(int plane, float scale, bool strict, ref VoronoiLocalScratch s)
        {
            Axes(s.Planes[plane].xyz, out float3 u, out float3 v);
            // Seen from outside the cell (along -keep n), the cap's loops run counter-clockwise.
            float3 v2 = -s.Keep[plane] * v;
            int count = s.CapPositions.Length;
            s.CapPoints2.ResizeUninitialized(count);
            for (int i = 0; i < count; i++)
            {
                float3 p = s.CapPositions[i];
                s.CapPoints2[i] = new float2(math.dot(p, u), math.dot(p, v2));
            }
            if (CapLoopBuilder.Build(count, s.CapPoints2.GetUnsafePtr(), ref s.Cap) != 0 && strict)
                return false;
            s.CapTriangles.Clear();
            var counts = CapTriangulator.Triangulate(ref s.Cap, ref s.CapPositions, ref s.CapPoints2, s.CapTriangles, scale,
                false, out bool inverted);
            return (counts.Uncapped == 0 || !strict) && !inverted && s.CapPositions.Length == count;
        }

        static int LocalOf(int source, int kind, ref VoronoiLocalScratch s)
        {
            if (kind == 1)
            {
                int local = s.PointLocal[source];
                if (local >= 0)
                    return local;
                local = s.CapPositions.Length;
                s.CapPositions.Add(s.PointPos[source]);
                s.CapSource.Add(source);
                s.PointLocal[source] = local;
                return local;
            }
            int corner = s.CornerLocal[source];
            if (corner >= 0)
                return corner;
            corner = s.CapPositions.Length;
            s.CapPositions.Add(s.PolyPoints[source]);
            s.CapSource.Add(-1 - source);
            s.CornerLocal[source] = corner;
            return corner;
        }
    }
}
