// The Voronoi local kernel's entry: the triangles near the cell, found through the grid, and their vertices' sides of its face planes.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Cuts cell <c>cell</c> out of one piece without sequential plane cuts:
    /// <list type="number">
    /// <item>the cell's polytope inside the piece's bounds grown by a margin (<see cref="VoronoiPolytope"/>);</item>
    /// <item>every triangle whose bounds overlap the polytope's and that no face plane has wholly outside is clipped by
    /// the face planes it crosses, with symbolic points made once: an input vertex; an input edge x plane, computed from
    /// the edge's endpoints in position order as <see cref="PlaneCut"/> computes a cut point (so the triangle across the
    /// edge, and the neighbouring cell across the plane, get the same bits); a triangle x two planes on a polytope edge.
    /// Attributes are interpolated with <see cref="VertexAttributes.Lerp"/> as the plane cut does;</item>
    /// <item>each face's cap is bounded by the section segments on the face and the intervals of the face's edges that
    /// lie inside the mesh (found by walking the face's boundary from the points where the surface crosses it; the
    /// box's corners and faces are outside the mesh), triangulated once (<see cref="CapLoopBuilder"/>,
    /// <see cref="CapTriangulator"/>, ears only), in the interior submesh with planar UVs at the set density and the cap
    /// colour, as the plane cut makes caps.</item>
    /// </list>
    /// A closed input's result is taken only when it is closed and consistently oriented at exact positions; every case
    /// the kernel does not decide (a vertex exactly on a plane, a face whose boundary walk does not alternate, a part of
    /// the polytope free of crossings whose inside the rays along the six axis directions do not agree on, a cap loop
    /// that does not close) returns <see cref="Failed"/> and the caller cuts the piece with the sequential plane cuts
    /// instead.
    /// </summary>
    internal static unsafe partial class VoronoiLocalCut
    {
        /// <summary>The kernel did not decide the piece: cut it the sequential way.</summary>
        public const int Failed = -1;
        /// <summary>Nothing of the piece is in the cell.</summary>
        public const int NothingLeft = 0;
        /// <summary>The cell's part of the piece is in the output.</summary>
        public const int Clipped = 1;
        /// <summary>The whole piece is in the cell, as it is.</summary>
        public const int Whole = 2;

        /// <summary>The margin the piece's bounds are grown by for the polytope's box, relative to their diagonal: its
        /// corners and faces are then strictly outside the piece.</summary>
        public const float BoxMargin = 1e-3f;

        /// <summary>
        /// How far inside every face plane an input vertex must be (<see cref="VoronoiLocalScratch.Vertex.Far"/>) for
        /// the snap to leave it out of its search: every point the kernel makes (an edge x plane or triangle x two
        /// planes point, a polytope corner, a cap vertex at one of those) lies on a face plane to within its rounding,
        /// far below <paramref name="scale"/> / 8192 (about a thousand units in the last place of the largest
        /// coordinate or plane offset); a vertex within <see cref="PieceSnap.Weld"/> of it in every coordinate is
        /// within sqrt(3) welds of that plane. So a far input vertex has no point the kernel made within the weld, and
        /// the only vertices it could be close to are the input's own (an input whose own vertices are that close
        /// keeps them there, as a piece kept whole keeps them).
        /// </summary>
        public static float FaceReach(float scale) => 4f * PieceSnap.Weld + scale * (1f / 8192f);

        const int k_MaxVertices = 1 << 27;
        const int k_MaxPlanes = 256;

        /// <summary>
        /// Writes cell <paramref name="cell"/>'s part of piece <paramref name="piece"/> of <paramref name="input"/> (whose
        /// last submesh is the interior one) to <paramref name="output"/>, and returns <see cref="Clipped"/>,
        /// <see cref="NothingLeft"/>, <see cref="Whole"/> (every triangle of the piece is in the cell; the output then
        /// holds nothing meaningful) or <see cref="Failed"/>. <paramref name="grid"/> is the grid over
        /// <paramref name="input"/>'s triangles (<see cref="VoronoiTriangleGrid"/>): the triangles near the cell and the
        /// inside test's rays are found through it, with the same answers as a pass over the whole piece.
        /// <paramref name="bounds"/> is the piece's bounds. <paramref name="order"/> and <paramref name="distanceSq"/>:
        /// the other sites nearest first. For an open input (<paramref name="inputClosed"/> false) the result is not
        /// required to be closed (a cell holding part of the input's boundary is as open as the input there), and a face
        /// whose section chains end at a hole is capped by its closed loops only, as the plane cut caps an open section.
        /// </summary>
        public static int Cut(in MeshBatch input, int piece, in VoronoiTriangleGrid grid, Aabb bounds, in NativeList<float3> sites, int cell,
            bool inputClosed, in CutOptions options, in NativeList<int> order, in NativeList<float> distanceSq, ref MeshBuffers output,
            ref VoronoiLocalScratch s)
        {
            MeshSource mesh = MeshSource.From(input, piece);
            output.Clear(mesh.Layout);
            if (!options.GenerateCaps || mesh.SubMeshCount == 0 || options.InteriorSubMesh != mesh.SubMeshCount - 1 ||
                mesh.VertexCount >= k_MaxVertices || !(options.CapMetresPerUv > 0f))
                return Failed;
            float diagonal = math.length(bounds.Max - bounds.Min);
            if (!(diagonal > 0f) || !math.isfinite(diagonal))
                return Failed;
            float3 grow = new float3(BoxMargin * diagonal);
            int built = VoronoiPolytope.Build(sites, cell, order, distanceSq, new Aabb(bounds.Min - grow, bounds.Max + grow), ref s);
            if (built == VoronoiPolytope.Empty)
                return NothingLeft;
            if (built != VoronoiPolytope.Built || s.Planes.Length > k_MaxPlanes)
                return Failed;
            var cellBox = Aabb.Empty;
            for (int i = 0; i < s.FaceVerts.Length; i++)
                cellBox.Encapsulate(s.PolyPoints[s.FaceVerts[i]]);
            float3 slack = new float3(1e-5f * diagonal);
            float3 boxMin = cellBox.Min - slack, boxMax = cellBox.Max + slack;

            s.PointPos.Clear();
            s.PointAttr.Clear();
            s.PointOut.Clear();
            s.PointFar.Clear();
            s.PointPlanes.Clear();
            s.Sections.Clear();
            s.Triples.Clear();
            int stride = mesh.Layout.Stride;
            s.Temp.ResizeUninitialized(math.max(1, stride));
            if (s.Active.Length > 64)
                return Failed;
            ulong all = s.Active.Length == 64 ? ulong.MaxValue : (1UL << s.Active.Length) - 1;
            NextStamp(mesh.VertexCount, ref s);
            MeshBatchEntry entry = input.Entries[piece];
            Candidates(grid, entry.IndexStart / 3, entry.IndexCount / 3, boxMin, boxMax, slack.x, ref s);
            // The edge x plane points: sized for about one per candidate triangle, so the map rarely grows.
            s.PointKeys.Reset(math.max(256, s.Candidates.Length));
            s.FarOutput.Clear();
            var sides = new VertexSides(mesh, all, math.max(math.cmax(math.abs(bounds.Min - grow)), math.cmax(math.abs(bounds.Max + grow))), ref s);
            VoronoiLocalScratch.Vertex* vx = sides.Vertices;
            int* indices = mesh.Indices;
            float3* positions = mesh.Positions;
            // The piece's triangles the cell keeps as they are: all of them, and the piece is whole in the cell.
            int unchanged = 0;
            for (int sub = 0; sub < mesh.SubMeshCount; sub++)
            {
                SubMeshRange range = mesh.SubMeshes[sub];
                int end = range.IndexStart + range.IndexCount;
                int* candidates = s.Candidates.GetUnsafePtr();
                int candidateCount = s.Candidates.Length;
                // The candidates ascend: those of this submesh are one run of them (none for an empty one, as the
                // root pieces' interior submesh).
                for (int n = range.IndexCount > 0 ? 0 : candidateCount; n < candidateCount; n++)
                {
                    int i = 3 * candidates[n];
                    if (i < range.IndexStart)
                        continue;
                    if (i >= end)
                        break;
                    int a = indices[i], b = indices[i + 1], c = indices[i + 2];
                    if (Misses(positions + a, positions + b, positions + c, boxMin, boxMax))
                        continue;
                    if (!sides.Classify(a) || !sides.Classify(b) || !sides.Classify(c))
                        return Failed;
                    // Outside a plane: not inside it (a classified vertex is on one side of each plane).
                    if ((~(vx[a].In | vx[b].In | vx[c].In) & all) != 0)
                        continue;
                    ulong crossing = ~(vx[a].In & vx[b].In & vx[c].In) & all;
                    if (crossing == 0)
                    {
                        // Inside every plane: the input vertices go to the output as they are, without surface points
                        // (a point is made for a vertex only when a clipped triangle uses it, and takes its output
                        // vertex then).
                        unchanged++;
                        AddTriangle(KeptVertex(mesh, a, sides, ref output, ref s), KeptVertex(mesh, b, sides, ref output, ref s),
                            KeptVertex(mesh, c, sides, ref output, ref s), ref output);
                        continue;
                    }
                    s.Crossing.Clear();
                    for (int j = 0; crossing != 0; j++, crossing >>= 1)
                        if ((crossing & 1UL) != 0)
                            s.Crossing.Add(s.Active[j]);
                    int va = VertexPoint(mesh, a, ref s), vb = VertexPoint(mesh, b, ref s), vc = VertexPoint(mesh, c, ref s);
                    s.Ring.Clear();
                    s.RingTag.Clear();
                    s.Ring.Add(va);
                    s.Ring.Add(vb);
                    s.Ring.Add(vc);
                    s.RingTag.Add(-1);
                    s.RingTag.Add(-2);
                    s.RingTag.Add(-3);
                    int left = 1;
                    for (int j = 0; j < s.Crossing.Length && left == 1; j++)
                        left = ClipRing(mesh, a, b, c, s.Crossing[j], ref s);
                    if (left < 0)
                        return Failed;
                    if (left == 0)
                        continue;
                    EmitRing(ref output, ref s);
                }
                if (sub == mesh.SubMeshCount - 1 && !BuildCaps(mesh, grid, entry.IndexStart / 3, bounds, inputClosed, options, ref output, ref s))
                    return Failed;
                output.CloseSubMesh();
            }
            if (3 * unchanged == mesh.IndexCount)
                return Whole;
            if (output.IndexCount == 0)
                return NothingLeft;
            // An open input's cell may hold part of its boundary: its result is as open as the input there.
            if (!inputClosed)
                return Clipped;
            return MeshStats.IsClosedAndOrientedExact(output, ref s.Edges) ? Clipped : Failed;
        }

        // The piece's triangles (numbered from 0) listed in the grid cells that overlap the box and are not wholly
        // outside one of the cell's active planes by more than `slack`, ascending, into s.Candidates: a triangle with a
        // point in the polytope is listed in the grid cell holding that point, so every triangle that reaches the cell
        // is one of them (the others would be clipped away to nothing). s.Marks is all zero between calls.
        static void Candidates(in VoronoiTriangleGrid grid, int first, int count, float3 boxMin, float3 boxMax, float slack,
            ref VoronoiLocalScratch s)
        {
            s.Candidates.Clear();
            int words = (count + 63) >> 6;
            if (s.Marks.Length < words)
            {
                int had = s.Marks.Length;
                s.Marks.ResizeUninitialized(words);
                for (int w = had; w < words; w++)
                    s.Marks[w] = 0;
            }
            int3 size = grid.Size;
            if (count == 0 || size.x == 0)
                return;
            ulong* marks = s.Marks.GetUnsafePtr();
            int* starts = grid.Starts.GetUnsafeReadOnlyPtr();
            int* triangles = grid.Triangles.GetUnsafeReadOnlyPtr();
            int3 lo = grid.CellOf(boxMin), hi = grid.CellOf(boxMax);
            float3 origin = grid.Frame[0], inverse = grid.Frame[1];
            int lowWord = words, highWord = -1;
            for (int z = lo.z; z <= hi.z; z++)
                for (int y = lo.y; y <= hi.y; y++)
                {
                    int2 run = RowInside(lo.x, hi.x, y, z, origin, inverse, slack, ref s);
                    if (run.x > run.y)
                        continue;
                    int row = grid.Linear(new int3(0, y, z));
                    for (int k = starts[row + run.x]; k < starts[row + run.y + 1]; k++)
                    {
                        int t = triangles[k] - first;
                        if ((uint)t >= (uint)count)
                            continue;
                        int w = t >> 6;
                        marks[w] |= 1UL << (t & 63);
                        lowWord = math.min(lowWord, w);
                        highWord = math.max(highWord, w);
                    }
                }
            for (int w = lowWord; w <= highWord; w++)
            {
                ulong bits = marks[w];
                marks[w] = 0;
                while (bits != 0)
                {
                    int bit = math.tzcnt(bits);
                    s.Candidates.Add((w << 6) + bit);
                    bits &= bits - 1;
                }
            }
        }

        // The grid cells x0..x1 of row (y, z) within lo..hi that are not wholly outside one of the cell's active planes
        // by more than `slack` (empty when x0 > x1): a superset of those cells, each taken a quarter of a grid cell
        // larger every way, so that no rounding of the grid's frame or of a position drops a grid cell that holds a
        // point of the polytope.
        static int2 RowInside(int lo, int hi, int y, int z, float3 origin, float3 inverse, float slack, ref VoronoiLocalScratch s)
        {
            float minY = origin.y + (y - 0.25f) / inverse.y, maxY = origin.y + (y + 1.25f) / inverse.y;
            float minZ = origin.z + (z - 0.25f) / inverse.z, maxZ = origin.z + (z + 1.25f) / inverse.z;
            float4* planes = s.Planes.GetUnsafePtr();
            float* keep = s.Keep.GetUnsafePtr();
            int* active = s.Active.GetUnsafePtr();
            for (int j = 0; j < s.Active.Length && lo <= hi; j++)
            {
                int k = active[j];
                float3 n = keep[k] * planes[k].xyz;
                // The row's farthest reach along the kept normal in y and z, and what x must then give.
                float reach = (n.y >= 0f ? n.y * maxY : n.y * minY) + (n.z >= 0f ? n.z * maxZ : n.z * minZ);
                float need = keep[k] * planes[k].w - slack - reach;
                if (n.x == 0f)
                {
                    if (0f < need)
                        return new int2(1, 0);
                    continue;
                }
                // The grid cell t where x reaches `need`: for n.x > 0 the cells from t - 1 on (x + 1.25 cells >= t) reach
                // it, otherwise the cells up to t + 1 (x - 0.25 cells <= t + 1).
                float t = math.floor((need / n.x - origin.x) * inverse.x);
                if (!math.isfinite(t))
                    continue;
                if (n.x > 0f)
                {
                    if (t - 1f > lo)
                        lo = t - 1f > hi ? hi + 1 : (int)(t - 1f);
                }
                else if (t + 1f < hi)
                    hi = t + 1f < lo ? lo - 1 : (int)(t + 1f);
            }
            return new int2(lo, hi);
        }

        // Whether the triangle's bounds miss the box (on some axis all three corners below its minimum or above its
        // maximum): the bounds test of min / max per axis, corner by corner.
        static bool Misses(float3* a, float3* b, float3* c, float3 boxMin, float3 boxMax)
        {
            return (a->x < boxMin.x && b->x < boxMin.x && c->x < boxMin.x) || (a->x > boxMax.x && b->x > boxMax.x && c->x > boxMax.x) ||
                (a->y < boxMin.y && b->y < boxMin.y && c->y < boxMin.y) || (a->y > boxMax.y && b->y > boxMax.y && c->y > boxMax.y) ||
                (a->z < boxMin.z && b->z < boxMin.z && c->z < boxMin.z) || (a->z > boxMax.z && b->z > boxMax.z && c->z > boxMax.z);
        }

        static void AddTriangle(int a, int b, int c, ref MeshBuffers output)
        {
            output.Indices.Add(a);
            output.Indices.Add(b);
            output.Indices.Add(c);
        }

        static int OutVertex(int point, ref MeshBuffers output, ref VoronoiLocalScratch s)
        {
            int o = s.PointOut[point];
            if (o >= 0)
                return o;
            int stride = output.Layout.Stride;
            float* attributes = stride > 0 ? s.PointAttr.GetUnsafePtr() + (long)point * stride : s.Temp.GetUnsafePtr();
            o = output.AddVertex(s.PointPos[point], attributes);
            s.PointOut[point] = o;
            if (s.PointFar[point] != 0)
                s.FarOutput.Add(o);
            return o;
        }

        // A new stamp for this call's per-vertex state, the array grown to the piece's vertex count.
        static void NextStamp(int vertexCount, ref VoronoiLocalScratch s)
        {
            int had = s.Vertices.Length;
            if (had < vertexCount)
            {
                s.Vertices.ResizeUninitialized(vertexCount);
                VoronoiLocalScratch.Vertex* vertices = s.Vertices.GetUnsafePtr();
                for (int v = had; v < vertexCount; v++)
                    vertices[v].Stamp = 0;
            }
            if (s.Stamp[0] == int.MaxValue)
            {
                VoronoiLocalScratch.Vertex* vertices = s.Vertices.GetUnsafePtr();
                for (int v = 0; v < s.Vertices.Length; v++)
                    vertices[v].Stamp = 0;
                s.Stamp[0] = 0;
            }
            s.Stamp[0] = s.Stamp[0] + 1;
        }

        // Input vertex v's output vertex for a triangle kept as it is: its surface point's when it has one, else the
        // vertex copied as it is (once per call).
        static int KeptVertex(in MeshSource mesh, int v, in VertexSides sides, ref MeshBuffers output, ref VoronoiLocalScratch s)
        {
            VoronoiLocalScratch.Vertex* vertex = sides.Vertices + v;
            int o = vertex->Output;
            if (o >= 0)
                return o;
            int point = vertex->Point;
            if (point >= 0)
                o = OutVertex(point, ref output, ref s);
            else
            {
                o = output.AddVertex(mesh.Positions[v], mesh.Attributes + (long)v * mesh.Layout.Stride);
                if (vertex->Far != 0)
                    s.FarOutput.Add(o);
            }
            vertex->Output = o;
            return o;
        }

        // Classifies the piece's vertices against the cell's active planes, once per call each, into their
        // VoronoiLocalScratch.Vertex (valid where its stamp is this call's). The planes carry the kept side's sign:
        // keep * (n . p - w) for keep = +-1 is (keep n) . p - keep w bit for bit.
        readonly struct VertexSides
        {
            public readonly VoronoiLocalScratch.Vertex* Vertices;
            readonly float3* m_Positions;
            readonly float4* m_Planes;
            readonly int m_PlaneCount, m_Stamp;
            readonly ulong m_All;
            // FaceReach over the largest of `scale` (the largest coordinate of the polytope's box) and the planes' offsets.
            readonly float m_Reach;

            public VertexSides(in MeshSource mesh, ulong all, float scale, ref VoronoiLocalScratch s)
            {
                s.ActivePlanes.Clear();
                for (int j = 0; j < s.Active.Length; j++)
                {
                    int k = s.Active[j];
                    float keep = s.Keep[k];
                    float4 plane = s.Planes[k];
                    s.ActivePlanes.Add(new float4(keep * plane.xyz, keep * plane.w));
                    scale = math.max(scale, math.abs(plane.w));
                }
                m_Reach = FaceReach(scale);
                Vertices = s.Vertices.GetUnsafePtr();
                m_Positions = mesh.Positions;
                m_Planes = s.ActivePlanes.GetUnsafePtr();
                m_PlaneCount = s.ActivePlanes.Length;
                m_Stamp = s.Stamp[0];
                m_All = all;
            }

            // Vertex v's sides of the active planes (bit j of In: inside plane Active[j], else outside it), and whether
            // it is farther than FaceReach inside all of them, once per call; false when it lies exactly on one (or a
            // distance is not a number), and then nothing is recorded.
            public bool Classify(int v)
            {
                VoronoiLocalScratch.Vertex* vertex = Vertices + v;
                if (vertex->Stamp == m_Stamp)
                    return true;
                float3 p = m_Positions[v];
                ulong inside = 0, outside = 0;
                float least = float.MaxValue;
                for (int j = 0; j < m_PlaneCount; j++)
                {
                    float4 plane = m_Planes[j];
                    float d = plane.x * p.x + plane.y * p.y + plane.z * p.z - plane.w;
                    ulong bit = 1UL << j;
                    inside |= d > 0f ? bit : 0UL;
                    outside |= d < 0f ? bit : 0UL;
                    least = math.min(least, d);
                }
                if ((inside | outside) != m_All)
                    return false;
                vertex->In = inside;
                vertex->Point = -1;
                vertex->Output = -1;
                vertex->Far = least > m_Reach ? (byte)1 : (byte)0;
                vertex->Stamp = m_Stamp;
                return true;
            }
        }
    }
}
