// The convex polytope of one Voronoi cell inside a box, with the plane of every face and the face across every edge.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Builds a cell's polytope for <see cref="VoronoiLocalCut"/>: a box clipped by the bisector planes of the cell's
    /// site and the others, nearest first, until the remaining sites are more than twice as far from the site as the
    /// polytope's farthest vertex (their planes cannot reach it), keeping the topology: shared vertex ids, every face's plane, its corners counter-clockwise seen from outside, and the face
    /// across each of its edges. The planes are <see cref="VoronoiCell.Bisector"/>'s, normalised as the plane cut
    /// normalises them, so a surface point on a face gets the bits the neighbouring cell computes for it.
    /// </summary>
    internal static unsafe class VoronoiPolytope
    {
        /// <summary>Built: the polytope is in the scratch.</summary>
        public const int Built = 1;
        /// <summary>Nothing of the box is in the cell.</summary>
        public const int Empty = 0;
        /// <summary>A polytope vertex lies exactly on a plane, or the faces do not close: the caller takes another way.</summary>
        public const int Degenerate = -1;

        /// <summary>
        /// Fills <c>s.Planes</c>, <c>s.Keep</c>, <c>s.PolyPoints</c>, <c>s.Faces</c>, <c>s.FaceVerts</c>,
        /// <c>s.FaceNeighbour</c> and <c>s.Active</c> with cell <paramref name="cell"/>'s polytope inside
        /// <paramref name="box"/>; <paramref name="order"/> and <paramref name="distanceSq"/> are the other sites, nearest
        /// first, and their squared distances to the cell's site.
        /// </summary>
        public static int Build(in NativeList<float3> sites, int cell, in NativeList<int> order, in NativeList<float> distanceSq,
            Aabb box, ref VoronoiLocalScratch s)
        {
            s.Planes.Clear();
            s.Keep.Clear();
            s.Active.Clear();
            StartBox(box, ref s);
            float3 site = sites[cell];
            float reachSq = FarthestSq(site, s);
            for (int k = 0; k < order.Length; k++)
            {
                if (distanceSq[k] > 4f * reachSq)
                    break;
                int other = order[k];
                CutPlane plane = VoronoiCell.Bisector(sites, cell, other).Normalized();
                s.Planes.Add(new float4(plane.Normal, plane.Distance));
                s.Keep.Add(cell > other ? 1f : -1f);
                int result = Clip(s.Planes.Length - 1, ref s, out bool cut);
                if (result != Built)
                    return result;
                // A plane that cuts nothing off leaves the polytope, and so its farthest vertex, as they were.
                if (cut)
                    reachSq = FarthestSq(site, s);
            }
            return Neighbours(ref s) ? Built : Degenerate;
        }

        // The box's corners (index x + 2y + 4z over low/high) and faces, each counter-clockwise seen from outside.
        static void StartBox(Aabb b, ref VoronoiLocalScratch s)
        {
            s.PolyPoints.Clear();
            s.Faces.Clear();
            s.FaceVerts.Clear();
            for (int i = 0; i < 8; i++)
                s.PolyPoints.Add(new float3((i & 1) != 0 ? b.Max.x : b.Min.x, (i & 2) != 0 ? b.Max.y : b.Min.y,
                    (i & 4) != 0 ? b.Max.z : b.Min.z));
            AddFace(-1, 0, 4, 6, 2, ref s);
            AddFace(-2, 1, 3, 7, 5, ref s);
            AddFace(-3, 0, 1, 5, 4, ref s);
            AddFace(-4, 2, 6, 7, 3, ref s);
            AddFace(-5, 0, 2, 3, 1, ref s);
            AddFace(-6, 4, 5, 7, 6, ref s);
        }

        static void AddFace(int plane, int a, int b, int c, int d, ref VoronoiLocalScratch s)
        {
            s.Faces.Add(new int3(s.FaceVerts.Length, 4, plane));
            s.FaceVerts.Add(a);
            s.FaceVerts.Add(b);
            s.FaceVerts.Add(c);
            s.FaceVerts.Add(d);
        }

        static float FarthestSq(float3 site, in VoronoiLocalScratch s)
        {
            float far = 0f;
            for (int f = 0; f < s.Faces.Length; f++)
            {
                int3 face = s.Faces[f];
                for (int k = 0; k < face.y; k++)
                    far = math.max(far, math.distancesq(s.PolyPoints[s.FaceVerts[face.x + k]], site));
            }
            return far;
        }

        /// <summary>The signed distance of <paramref name="p"/> to plane <paramref name="plane"/>, positive inside the cell.</summary>
        public static float Inside(in VoronoiLocalScratch s, int plane, float3 p)
        {
            float4 pl = s.Planes[plane];
            return s.Keep[plane] * (math.dot(pl.xyz, p) - pl.w);
        }

        // Clips the polytope by plane `plane`, keeping the cell's side: every face clipped in turn (the point on an edge
        // made once, from its lower vertex id), and the edges the plane leaves on the faces chained into its own face.
        // `cut`: whether the plane cut something off (otherwise the polytope is as it was).
        static int Clip(int plane, ref VoronoiLocalScratch s, out bool cut)
        {
            cut = false;
            int pointCount = s.PolyPoints.Length;
            s.PointSide.ResizeUninitialized(pointCount);
            bool anyOut = false, anyIn = false;
            // Inside's distance, the plane read once: keep * (n . p - w), the dot product in math.dot's order.
            float4 pl = s.Planes[plane];
            float keep = s.Keep[plane];
            float3* points = s.PolyPoints.GetUnsafePtr();
            int* faceVerts = s.FaceVerts.GetUnsafePtr();
            float* side = s.PointSide.GetUnsafePtr();
            for (int f = 0; f < s.Faces.Length; f++)
            {
                int3 face = s.Faces[f];
                for (int k = 0; k < face.y; k++)
                {
                    int v = faceVerts[face.x + k];
                    float3 p = points[v];
                    float d = keep * (pl.x * p.x + pl.y * p.y + pl.z * p.z - pl.w);
                    if (d == 0f)
                        return Degenerate;
                    side[v] = d;
                    if (d < 0f)
                        anyOut = true;
                    else
                        anyIn = true;
                }
            }
            if (!anyOut)
                return Built;
            if (!anyIn)
                return Empty;
            cut = true;
            s.NewFaces.Clear();
            s.NewFaceVerts.Clear();
            s.ClipEdges.Clear();
            s.Section.Clear();
            for (int f = 0; f < s.Faces.Length; f++)
            {
                int3 face = s.Faces[f];
                int start = s.NewFaceVerts.Length;
                int entry = -1, exit = -1;
                for (int k = 0; k < face.y; k++)
                {
                    int a = s.FaceVerts[face.x + k], b = s.FaceVerts[face.x + (k + 1) % face.y];
                    float da = s.PointSide[a], db = s.PointSide[b];
                    if (da > 0f)
                        s.NewFaceVerts.Add(a);
                    if ((da > 0f) != (db > 0f))
                    {
                        int x = EdgePoint(a, b, ref s);
                        s.NewFaceVerts.Add(x);
                        if (da > 0f)
                            exit = x;
                        else
                            entry = x;
                    }
                }
                int count = s.NewFaceVerts.Length - start;
                if (entry >= 0 && exit >= 0)
                    s.Section.Add(new int2(entry, exit));
                if (count >= 3)
                    s.NewFaces.Add(new int3(start, count, face.z));
                else
                    s.NewFaceVerts.ResizeUninitialized(start);
            }
            if (s.Section.Length < 3)
                return Degenerate;
            // The new face runs against the clipped faces' new edges (exit to entry there, entry to exit here).
            int first = s.NewFaceVerts.Length;
            int current = s.Section[0].x;
            for (int n = 0; n < s.Section.Length; n++)
            {
                s.NewFaceVerts.Add(current);
                int next = -1;
                for (int i = 0; i < s.Section.Length; i++)
                    if (s.Section[i].x == current)
                    {
                        next = s.Section[i].y;
                        break;
                    }
                if (next < 0)
                    return Degenerate;
                current = next;
            }
            if (current != s.Section[0].x)
                return Degenerate;
            s.NewFaces.Add(new int3(first, s.Section.Length, plane));
            NativeList<int3> faces = s.Faces;
            s.Faces = s.NewFaces;
            s.NewFaces = faces;
            NativeList<int> verts = s.FaceVerts;
            s.FaceVerts = s.NewFaceVerts;
            s.NewFaceVerts = verts;
            return Built;
        }

        static int EdgePoint(int a, int b, ref VoronoiLocalScratch s)
        {
            int lo = math.min(a, b), hi = math.max(a, b);
            for (int i = 0; i < s.ClipEdges.Length; i++)
                if (s.ClipEdges[i].x == lo && s.ClipEdges[i].y == hi)
                    return s.ClipEdges[i].z;
            float dl = s.PointSide[lo], dh = s.PointSide[hi];
            float3 pl = s.PolyPoints[lo], ph = s.PolyPoints[hi];
            float3 x = pl + (ph - pl) * (dl / (dl - dh));
            int id = s.PolyPoints.Length;
            s.PolyPoints.Add(x);
            s.ClipEdges.Add(new int3(lo, hi, id));
            return id;
        }

        // The face across every edge (the one holding the edge reversed), and the bisector planes that are faces.
        static bool Neighbours(ref VoronoiLocalScratch s)
        {
            s.FaceNeighbour.ResizeUninitialized(s.FaceVerts.Length);
            for (int f = 0; f < s.Faces.Length; f++)
            {
                int3 face = s.Faces[f];
                if (face.z >= 0)
                    s.Active.Add(face.z);
                for (int k = 0; k < face.y; k++)
                {
                    int a = s.FaceVerts[face.x + k], b = s.FaceVerts[face.x + (k + 1) % face.y];
                    int across = -1;
                    for (int g = 0; g < s.Faces.Length && across < 0; g++)
                    {
                        if (g == f)
                            continue;
                        int3 other = s.Faces[g];
                        for (int j = 0; j < other.y; j++)
                            if (s.FaceVerts[other.x + j] == b && s.FaceVerts[other.x + (j + 1) % other.y] == a)
                            {
                                across = g;
                                break;
                            }
                    }
                    if (across < 0)
                        return false;
                    s.FaceNeighbour[face.x + k] = across;
                }
            }
            return true;
        }
    }
}
