// A uniform grid over the root pieces' triangles: which triangles a cell's box, or a ray's column, can meet.
using System;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// A uniform grid over the bounds of a batch's triangles: per grid cell, the triangles (numbered by their first
    /// index in the batch's index buffer over 3) whose bounds overlap it, in ascending order. A coordinate's grid cell
    /// along an axis is <c>floor((x - origin) * inverse size)</c> clamped to the grid, which never decreases as x
    /// grows, so a triangle whose bounds overlap a box (or hold a point) is listed in a grid cell of the box's range
    /// (or in the point's column): a query through the grid meets every triangle a pass over the whole batch with the
    /// same bounds test would, and the same test then decides as that pass does. Built once per fracture, after the
    /// root (<see cref="VoronoiTriangleGridJob"/>); the cells read it concurrently.
    /// </summary>
    internal struct VoronoiTriangleGrid : IDisposable
    {
        /// <summary>About how many triangles a grid cell holds on average (<see cref="Build"/>).</summary>
        public const int TrianglesPerCell = 4;
        /// <summary>The most grid cells along one axis.</summary>
        public const int MaxDimension = 128;
        /// <summary>How many entries the grid may hold per triangle before it is made coarser: a mesh of long triangles
        /// crossing many cells gets a coarser grid, never an unbounded one.</summary>
        public const int MaxEntriesPerTriangle = 16;

        /// <summary>[0]: the grid's origin, [1]: the inverse of a grid cell's size per axis, [2] (while built): the
        /// bounds' extent.</summary>
        public NativeList<float3> Frame;
        /// <summary>[0]: the number of grid cells along each axis (0 for an empty grid).</summary>
        public NativeList<int3> Dimensions;
        /// <summary>Per grid cell (x fastest, then y, then z) the start of its triangles in <see cref="Triangles"/>,
        /// and one more entry: the end of the last.</summary>
        public NativeList<int> Starts;
        public NativeList<int> Triangles;
        /// <summary>While the grid is built: per chunk (<see cref="Chunks"/>) and grid cell, its entries' count, then
        /// where its next entry goes; [0] of <see cref="State"/>: the build step reached.</summary>
        public NativeList<int> ChunkCounts;
        public NativeList<int> State;
        /// <summary>While the grid is built: per triangle, the range of grid cells its bounds overlap (<see cref="Pack"/>),
        /// written by its chunk's count and read by its fill.</summary>
        public NativeList<ulong> Ranges;

        public VoronoiTriangleGrid(AllocatorManager.AllocatorHandle allocator)
        {
            Frame = new NativeList<float3>(2, allocator);
            Dimensions = new NativeList<int3>(1, allocator);
            Starts = new NativeList<int>(64, allocator);
            Triangles = new NativeList<int>(256, allocator);
            ChunkCounts = new NativeList<int>(256, allocator);
            State = new NativeList<int>(1, allocator);
            Ranges = new NativeList<ulong>(256, allocator);
        }

        public bool IsCreated => Starts.IsCreated;

        public int3 Size => Dimensions.Length > 0 ? Dimensions[0] : new int3(0);

        /// <summary>The grid cell of <paramref name="p"/> along each axis, clamped to the grid.</summary>
        public int3 CellOf(float3 p)
        {
            int3 dims = Size;
            float3 origin = Frame[0], inverse = Frame[1];
            return new int3(Cell(p.x, origin.x, inverse.x, dims.x), Cell(p.y, origin.y, inverse.y, dims.y),
                Cell(p.z, origin.z, inverse.z, dims.z));
        }

        /// <summary>The grid cell of coordinate <paramref name="x"/> along an axis of <paramref name="dimension"/>
        /// cells: never smaller for a larger x.</summary>
        public static int Cell(float x, float origin, float inverse, int dimension)
        {
            // floor(t), clamped to the grid, compared as a float first (a point far outside the grid stays in range; not a
            // number gives 0): floor(t) > 0 exactly when t >= 1, floor(t) >= dimension - 1 (a whole number) exactly when t
            // is, and a positive t truncates to its floor, so no floor is taken.
            float t = (x - origin) * inverse;
            if (!(t >= 1f))
                return 0;
            return t >= dimension - 1 ? dimension - 1 : (int)t;
        }

        /// <summary>Component <paramref name="axis"/> (0, 1 or 2) of <paramref name="v"/>.</summary>
        public static int Component(int3 v, int axis) => axis == 0 ? v.x : axis == 1 ? v.y : v.z;

        /// <summary><paramref name="v"/> with component <paramref name="axis"/> set to <paramref name="value"/>.</summary>
        public static int3 WithComponent(int3 v, int axis, int value) =>
            axis == 0 ? new int3(value, v.y, v.z) : axis == 1 ? new int3(v.x, value, v.z) : new int3(v.x, v.y, value);

        /// <summary>The linear index of grid cell <paramref name="c"/>.</summary>
        public int Linear(int3 c)
        {
            int3 dims = Size;
            return c.x + dims.x * (c.y + dims.y * c.z);
        }

        /// <summary>
        /// Rebuilds the grid over every triangle of <paramref name="batch"/>: about <see cref="TrianglesPerCell"/>
        /// triangles per grid cell, at most <see cref="MaxDimension"/> cells per axis, each axis's cell count in
        /// proportion to the bounds' extent along it, and coarser until the grid holds at most
        /// <see cref="MaxEntriesPerTriangle"/> entries per triangle. Deterministic: the grid depends only on the batch.
        /// The steps a fracture runs as jobs (<see cref="Prepare"/>, <see cref="CountChunk"/> per chunk,
        /// <see cref="Sum"/>, <see cref="FillChunk"/> per chunk), one after the other.
        /// </summary>
        public void Build(in MeshBatch batch)
        {
            Prepare(batch);
            for (int k = 0; k < Chunks; k++)
                CountChunk(batch, k);
            Sum(batch);
            for (int k = 0; k < Chunks; k++)
                FillChunk(batch, k);
        }

        /// <summary>How many ranges of triangles the grid is counted and filled in (<see cref="CountChunk"/>,
        /// <see cref="FillChunk"/>): a constant, so the grid is the same however many workers run the chunks.</summary>
        public const int Chunks = 4;

        /// <summary>
        /// The first step of <see cref="Build"/>: the bounds, the frame and the dimensions for the triangle count (the
        /// empty grid when the batch has no finite bounds or no triangles, and nothing left to do), and the chunks'
        /// counts cleared.
        /// </summary>
        public void Prepare(in MeshBatch batch)
        {
            Frame.Clear();
            Dimensions.Clear();
            Starts.Clear();
            Triangles.Clear();
            ChunkCounts.Clear();
            State.Clear();
            var bounds = BoundsOf(batch);
            int triangles = batch.Indices.Length / 3;
            if (bounds.IsEmpty || triangles == 0 || !math.all(math.isfinite(bounds.Min)) || !math.all(math.isfinite(bounds.Max)))
            {
                Frame.Add(float3.zero);
                Frame.Add(float3.zero);
                Dimensions.Add(new int3(0));
                Starts.Add(0);
                State.Add(k_Done);
                return;
            }
            float3 size = bounds.Max - bounds.Min;
            float diagonal = math.length(size);
            // A flat or thin input still gets a finite cell size along its thin axes.
            size = math.max(size, new float3(math.max(diagonal * 1e-3f, 1e-30f)));
            float target = math.max(1, triangles / TrianglesPerCell);
            float edge = math.pow(size.x / target * size.y * size.z, 1f / 3f);
            var dims = new int3(Dimension(size.x, edge), Dimension(size.y, edge), Dimension(size.z, edge));
            SetFrame(bounds.Min, size, dims);
            State.Add(k_Counting);
            ChunkCounts.Resize(Chunks * (dims.x * dims.y * dims.z), NativeArrayOptions.ClearMemory);
            Ranges.ResizeUninitialized(triangles);
        }

        /// <summary>Counts, per grid cell, the entries of chunk <paramref name="chunk"/>'s triangles (the triangles of
        /// the batch's index buffer from <c>chunk * n / Chunks</c> to <c>(chunk + 1) * n / Chunks</c>) into its own
        /// stretch of the chunks' counts. Chunks may run at once: each writes only its stretch.</summary>
        public unsafe void CountChunk(in MeshBatch batch, int chunk)
        {
            if (State[0] != k_Counting)
                return;
            int3 dims = Size;
            int cells = dims.x * dims.y * dims.z;
            WalkChunk(batch, chunk, dims, ChunkCounts.GetUnsafePtr() + (long)chunk * cells, null);
        }

        /// <summary>After every chunk's count: the grid cells' starts, and each chunk's counts turned into where its
        /// first entry of each grid cell goes (the chunks in order, so each grid cell lists its triangles ascending). A
        /// grid of more than <see cref="MaxEntriesPerTriangle"/> entries per triangle is made coarser and filled here,
        /// on one thread (the chunks' fills then do nothing).</summary>
        public unsafe void Sum(in MeshBatch batch)
        {
            if (State[0] != k_Counting)
                return;
            int3 dims = Size;
            int cells = dims.x * dims.y * dims.z;
            long entries = 0;
            for (int i = 0; i < Chunks * cells; i++)
                entries += ChunkCounts[i];
            int triangles = batch.Indices.Length / 3;
            long limit = (long)MaxEntriesPerTriangle * triangles + 1024;
            if (entries > limit && !math.all(dims == 1))
            {
                float3 origin = Frame[0], size = Frame[2];
                while (true)
                {
                    dims = new int3(math.max(1, dims.x / 2), math.max(1, dims.y / 2), math.max(1, dims.z / 2));
                    SetFrame(origin, size, dims);
                    cells = dims.x * dims.y * dims.z;
                    ChunkCounts.Clear();
                    ChunkCounts.Resize(Chunks * cells, NativeArrayOptions.ClearMemory);
                    for (int k = 0; k < Chunks; k++)
                        WalkChunk(batch, k, dims, ChunkCounts.GetUnsafePtr() + (long)k * cells, null);
                    entries = 0;
                    for (int i = 0; i < Chunks * cells; i++)
                        entries += ChunkCounts[i];
                    if (entries <= limit || math.all(dims == 1))
                        break;
                }
                PlaceEntries(cells);
                for (int k = 0; k < Chunks; k++)
                    WalkChunk(batch, k, dims, ChunkCounts.GetUnsafePtr() + (long)k * cells, Triangles.GetUnsafePtr());
                State[0] = k_Done;
                return;
            }
            PlaceEntries(cells);
            State[0] = k_Filling;
        }

        // The grid cells' starts, and each chunk's counts turned into where its first entry of each grid cell goes (the
        // chunks in order, so each grid cell lists its triangles ascending); Triangles sized for every entry.
        unsafe void PlaceEntries(int cells)
        {
            int* counts = ChunkCounts.GetUnsafePtr();
            Starts.ResizeUninitialized(cells + 1);
            int* starts = Starts.GetUnsafePtr();
            int at = 0;
            for (int c = 0; c < cells; c++)
            {
                starts[c] = at;
                for (int k = 0; k < Chunks; k++)
                {
                    int n = counts[(long)k * cells + c];
                    counts[(long)k * cells + c] = at;
                    at += n;
                }
            }
            starts[cells] = at;
            Triangles.ResizeUninitialized(at);
        }

        /// <summary>Writes chunk <paramref name="chunk"/>'s entries where <see cref="Sum"/> put them. Chunks may run at
        /// once: each writes only its own entries.</summary>
        public unsafe void FillChunk(in MeshBatch batch, int chunk)
        {
            if (State[0] != k_Filling)
                return;
            int3 dims = Size;
            int cells = dims.x * dims.y * dims.z;
            WalkChunk(batch, chunk, dims, ChunkCounts.GetUnsafePtr() + (long)chunk * cells, Triangles.GetUnsafePtr());
        }

        // Walks chunk `chunk`'s triangles over a grid of `dims` cells: with `triangles` null, counts each grid cell's
        // entries into `cursor` and keeps each triangle's range of grid cells in Ranges; otherwise writes each entry
        // where `cursor` says for its grid cell (the kept range: the count's walk, at the same dims) and advances it.
        unsafe void WalkChunk(in MeshBatch batch, int chunk, int3 dims, int* cursor, int* triangles)
        {
            float3 origin = Frame[0], inverse = Frame[1];
            ulong* ranges = Ranges.GetUnsafePtr();
            ChunkRange(batch, chunk, out int from, out int to);
            for (int e = 0; e < batch.Count; e++)
            {
                MeshBatchEntry entry = batch.Entries[e];
                float3* positions = batch.Positions.GetUnsafeReadOnlyPtr() + entry.VertexStart;
                int* indices = batch.Indices.GetUnsafeReadOnlyPtr();
                int begin = math.max(entry.IndexStart, 3 * from), end = math.min(entry.IndexStart + entry.IndexCount, 3 * to);
                for (int i = begin; i + 2 < end; i += 3)
                {
                    int triangle = i / 3;
                    int3 lo, hi;
                    if (triangles == null)
                    {
                        TriangleCells(positions, indices + i, origin, inverse, dims, out lo, out hi);
                        ranges[triangle] = Pack(lo, hi);
                    }
                    else
                        Unpack(ranges[triangle], out lo, out hi);
                    for (int z = lo.z; z <= hi.z; z++)
                        for (int y = lo.y; y <= hi.y; y++)
                        {
                            int c = lo.x + dims.x * (y + dims.y * z);
                            for (int x = lo.x; x <= hi.x; x++, c++)
                            {
                                if (triangles == null)
                                    cursor[c]++;
                                else
                                    triangles[cursor[c]++] = triangle;
                            }
                        }
                }
            }
        }

        /// <summary>A range of grid cells in one number: 10 bits per coordinate (at most <see cref="MaxDimension"/>
        /// cells per axis).</summary>
        public static ulong Pack(int3 lo, int3 hi) =>
            (ulong)(uint)lo.x | (ulong)(uint)lo.y << 10 | (ulong)(uint)lo.z << 20 | (ulong)(uint)hi.x << 30 |
            (ulong)(uint)hi.y << 40 | (ulong)(uint)hi.z << 50;

        /// <summary>The range <see cref="Pack"/> made.</summary>
        public static void Unpack(ulong packed, out int3 lo, out int3 hi)
        {
            lo = new int3((int)(packed & 1023), (int)((packed >> 10) & 1023), (int)((packed >> 20) & 1023));
            hi = new int3((int)((packed >> 30) & 1023), (int)((packed >> 40) & 1023), (int)((packed >> 50) & 1023));
        }

        // The frame and dimensions of a grid of `dims` cells over the extent `size` from `origin`; the extent is kept
        // for a coarser grid (Sum).
        void SetFrame(float3 origin, float3 size, int3 dims)
        {
            Frame.Clear();
            Dimensions.Clear();
            Frame.Add(origin);
            Frame.Add(new float3(dims.x / size.x, dims.y / size.y, dims.z / size.z));
            Frame.Add(size);
            Dimensions.Add(dims);
        }

        // The triangles [from, to) of chunk `chunk`, numbered by their first index over 3.
        static void ChunkRange(in MeshBatch batch, int chunk, out int from, out int to)
        {
            long triangles = batch.Indices.Length / 3;
            from = (int)(chunk * triangles / Chunks);
            to = (int)((chunk + 1) * triangles / Chunks);
        }

        const int k_Counting = 1;
        const int k_Filling = 2;
        const int k_Done = 3;

        static int Dimension(float extent, float edge)
        {
            float cells = math.ceil(extent / edge);
            return cells >= MaxDimension ? MaxDimension : cells >= 1f ? (int)cells : 1;
        }

        /// <summary>The range of grid cells the bounds of the triangle at <paramref name="indices"/> overlap.</summary>
        public unsafe void TriangleCells(float3* positions, int* indices, out int3 lo, out int3 hi) =>
            TriangleCells(positions, indices, Frame[0], Frame[1], Size, out lo, out hi);

        /// <summary>As above, with the grid's origin, inverse cell size and dimensions given.</summary>
        public static unsafe void TriangleCells(float3* positions, int* indices, float3 origin, float3 inverse, int3 dims,
            out int3 lo, out int3 hi)
        {
            // Per coordinate (math.min and math.max of floats, as the float3 forms are per component): the vector
            // structs' operators cost several times as much in this loop off Burst.
            float3* a = positions + indices[0], b = positions + indices[1], c = positions + indices[2];
            lo = new int3(Cell(math.min(a->x, math.min(b->x, c->x)), origin.x, inverse.x, dims.x),
                Cell(math.min(a->y, math.min(b->y, c->y)), origin.y, inverse.y, dims.y),
                Cell(math.min(a->z, math.min(b->z, c->z)), origin.z, inverse.z, dims.z));
            hi = new int3(Cell(math.max(a->x, math.max(b->x, c->x)), origin.x, inverse.x, dims.x),
                Cell(math.max(a->y, math.max(b->y, c->y)), origin.y, inverse.y, dims.y),
                Cell(math.max(a->z, math.max(b->z, c->z)), origin.z, inverse.z, dims.z));
        }

        // The batch's bounds (Aabb.Encapsulate's min and max, per coordinate).
        static unsafe Aabb BoundsOf(in MeshBatch batch)
        {
            var bounds = Aabb.Empty;
            int count = batch.Positions.Length;
            if (count == 0)
                return bounds;
            float3* positions = batch.Positions.GetUnsafeReadOnlyPtr();
            float minX = bounds.Min.x, minY = bounds.Min.y, minZ = bounds.Min.z;
            float maxX = bounds.Max.x, maxY = bounds.Max.y, maxZ = bounds.Max.z;
            for (int v = 0; v < count; v++)
            {
                float3* p = positions + v;
                minX = math.min(minX, p->x);
                minY = math.min(minY, p->y);
                minZ = math.min(minZ, p->z);
                maxX = math.max(maxX, p->x);
                maxY = math.max(maxY, p->y);
                maxZ = math.max(maxZ, p->z);
            }
            return new Aabb(new float3(minX, minY, minZ), new float3(maxX, maxY, maxZ));
        }

        public void Dispose()
        {
            if (Frame.IsCreated) Frame.Dispose();
            if (Dimensions.IsCreated) Dimensions.Dispose();
            if (Starts.IsCreated) Starts.Dispose();
            if (Triangles.IsCreated) Triangles.Dispose();
            if (ChunkCounts.IsCreated) ChunkCounts.Dispose();
            if (State.IsCreated) State.Dispose();
            if (Ranges.IsCreated) Ranges.Dispose();
        }
    }
}
