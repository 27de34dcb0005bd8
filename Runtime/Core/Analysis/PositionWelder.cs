// Welds vertex positions that lie within a distance tolerance, in expected linear time (hash grid + union-find).
using System;
using System.Diagnostics;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Maps each vertex to a canonical position id, so topology can be read from positions rather than from vertex
    /// indices (UV and normal seams split vertices that share a position).
    /// <para>What it guarantees, for a tolerance <c>tol</c> (same units as the positions):</para>
    /// <list type="bullet">
    /// <item><c>tol &lt;= 0</c> (or NaN): exact weld. Two vertices share an id exactly when their positions compare
    /// equal component by component (so -0 equals +0).</item>
    /// <item><c>tol &gt; 0</c>: any two vertices whose Euclidean distance, evaluated in double precision, is at most
    /// <c>tol</c> share an id, wherever they sit relative to the grid cells. The ids are the connected components
    /// of the graph "closer than or at <c>tol</c>" (the transitive closure), so a chain of close points can weld
    /// two points farther apart than <c>tol</c>; two vertices with different ids are always farther apart than
    /// <c>tol</c>.</item>
    /// <item>Vertices with a NaN or infinite coordinate never weld: each gets an id of its own.</item>
    /// <item>Ids are dense, in [0, uniqueCount), and numbered in order of first appearance: vertex 0 gets id 0, and a
    /// vertex whose cluster has no earlier member gets the next unused id. The result depends only on the positions
    /// and their order, not on hashing or memory.</item>
    /// </list>
    /// <para>Cost: exact duplicates are found through a hash table, in expected O(1) each; the distinct positions then
    /// go into a hash grid of cells just over 2 <c>tol</c> wide, and each is compared with the points of the 8 cells
    /// its tolerance ball can reach (its own and one neighbour per axis). Expected time is linear when a cell holds a bounded number of distinct positions (a
    /// tolerance small against the edge lengths); a tolerance as large as the mesh makes it quadratic.
    /// Memory: O(n) scratch from the caller's allocator (at most about 70 bytes per vertex), all released before
    /// returning.</para>
    /// Single-threaded; the methods touch only their arguments, so separate calls may run on separate threads.
    /// </summary>
    public static unsafe class PositionWelder
    {
        // The grid's cells are a little over twice the tolerance wide. A point within the tolerance of p is then
        // less than half a cell from p on each axis, so on each axis it lies in p's cell or in the one neighbour on
        // the side of p's nearer cell face: 2 x 2 x 2 = 8 cells to search, not 27. The 0.1% margin absorbs
        // rounding in p / cell. Cell coordinates are clamped to +-k_MaxCell, which keeps them in int range;
        // clamping is monotone and 1-Lipschitz, so the argument survives it.
        const double k_CellScale = 2.002;
        const double k_MaxCell = 1.0e9;

        /// <summary>
        /// Welds <paramref name="count"/> positions and writes each vertex's id to <paramref name="ids"/> (room for
        /// <paramref name="count"/> ints; it may not alias <paramref name="positions"/>). Returns the number of
        /// distinct ids. Scratch memory comes from <paramref name="scratchAllocator"/> and is freed before returning.
        /// A negative count or a null pointer is a programming error: an ArgumentException where collection checks
        /// are on, else 0 ids and nothing written.
        /// </summary>
        public static int Weld(float3* positions, int count, float tolerance, int* ids,
            AllocatorManager.AllocatorHandle scratchAllocator)
        {
            CheckArguments(positions, count, ids);
            if (count <= 0 || positions == null || ids == null)
                return 0;

            // ids[] doubles as the union-find parent array. Every union makes the smaller index the root, so a
            // vertex's parent is never after it; that lets the last pass turn parents into ids in place.
            WeldExact(positions, count, ids, scratchAllocator);
            if (tolerance > 0f)
                WeldWithinTolerance(positions, count, tolerance, ids, scratchAllocator);
            return NumberClusters(ids, count);
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckArguments(float3* positions, int count, int* ids)
        {
            if (count < 0)
                throw new ArgumentException("PositionWelder.Weld: count must not be negative");
            if (count > 0 && (positions == null || ids == null))
                throw new ArgumentException("PositionWelder.Weld: positions and ids must not be null");
        }

        /// <summary>
        /// Welds every position of <paramref name="positions"/>; <paramref name="ids"/> is resized to the same length
        /// and receives each vertex's id. Returns the number of distinct ids.
        /// </summary>
        public static int Weld(NativeList<float3> positions, float tolerance, NativeList<int> ids,
            AllocatorManager.AllocatorHandle scratchAllocator)
        {
            int count = positions.Length;
            ids.ResizeUninitialized(count);
            if (count == 0)
                return 0;
            return Weld((float3*)positions.GetUnsafeReadOnlyPtr(), count, tolerance, (int*)ids.GetUnsafePtr(),
                scratchAllocator);
        }

        /// <summary>
        /// Welds every position of <paramref name="positions"/> into a new array of ids (one per vertex) allocated
        /// with <paramref name="allocator"/>, which the caller disposes; scratch memory uses the same allocator.
        /// </summary>
        public static NativeArray<int> Weld(NativeList<float3> positions, float tolerance, Allocator allocator,
            out int uniqueCount)
        {
            int count = positions.Length;
            var ids = new NativeArray<int>(count, allocator, NativeArrayOptions.UninitializedMemory);
            uniqueCount = count == 0
                ? 0
                : Weld((float3*)positions.GetUnsafeReadOnlyPtr(), count, tolerance,
                    (int*)NativeArrayUnsafeUtility.GetUnsafePtr(ids), allocator);
            return ids;
        }

        static bool IsFinite(float3 p)
        {
            return math.abs(p.x) < float.PositiveInfinity && math.abs(p.y) < float.PositiveInfinity &&
                   math.abs(p.z) < float.PositiveInfinity;
        }

        static uint HashCell(int x, int y, int z)
        {
            uint h = (uint)x * 0x8DA6B343u ^ (uint)y * 0xD8163841u ^ (uint)z * 0xCB1AB31Fu;
            h ^= h >> 15;
            h *= 0x2C1B3C6Du;
            h ^= h >> 12;
            return h;
        }

        /// <summary>
        /// <see cref="Weld(float3*, int, float, int*, AllocatorManager.AllocatorHandle)"/> at tolerance 0, with the
        /// hash table in the caller's <paramref name="table"/> (resized as needed and kept), so repeated welds
        /// allocate nothing once it has grown.
        /// </summary>
        internal static int WeldExact(float3* positions, int count, int* ids, ref NativeList<int> table)
        {
            if (count <= 0)
                return 0;
            int capacity = ExactPositionTable.Capacity(count);
            table.ResizeUninitialized(capacity);
            KernelChecks.Range(0, capacity, table.Length);
            WeldExact(positions, count, ids, (int*)table.GetUnsafePtr(), capacity);
            return NumberClusters(ids, count);
        }

        // Stage 1: parent[i] = the first vertex with exactly the same position (i itself when it is the first).
        static void WeldExact(float3* positions, int count, int* parent, AllocatorManager.AllocatorHandle allocator)
        {
            int capacity = ExactPositionTable.Capacity(count);
            var table = new NativeList<int>(capacity, allocator);
            table.ResizeUninitialized(capacity);
            KernelChecks.Range(0, capacity, table.Length);
            WeldExact(positions, count, parent, (int*)table.GetUnsafePtr(), capacity);
            table.Dispose();
        }

        static void WeldExact(float3* positions, int count, int* parent, int* slots, int capacity)
        {
            int mask = capacity - 1;
            KernelChecks.Index(mask, capacity); // the mask's highest slot is in the table
            UnsafeUtility.MemSet(slots, 0xFF, (long)capacity * sizeof(int));

            for (int i = 0; i < count; i++)
            {
                KernelChecks.Index(i, count);
                float3 p = positions[i];
                parent[i] = i;
                if (!IsFinite(p))
                    continue;
                int first = ExactPositionTable.Find(slots, mask, positions, p, out int slot);
                if (first < 0)
                {
                    KernelChecks.Index(slot, capacity);
                    slots[slot] = i;
                }
                else
                {
                    KernelChecks.Index(first, i); // the first occurrence comes before i
                    parent[i] = first;
                }
            }
        }

        // The cell of a coordinate, and (through `side`) which neighbour its tolerance can reach: -1 when the
        // coordinate is in the lower half of its cell, +1 otherwise.
        static int CellCoordinate(float value, double inverseCell, out int side)
        {
            double v = value * inverseCell;
            if (v > k_MaxCell) v = k_MaxCell;
            if (v < -k_MaxCell) v = -k_MaxCell;
            int t = (int)v; // truncates toward zero
            int cell = v < t ? t - 1 : t;
            side = v - cell < 0.5 ? -1 : 1;
            return cell;
        }

        // Stage 2: unions between distinct finite positions at most `tolerance` apart.
        static void WeldWithinTolerance(float3* positions, int count, float tolerance, int* parent,
            AllocatorManager.AllocatorHandle allocator)
        {
            int unique = 0;
            for (int i = 0; i < count; i++)
            {
                KernelChecks.Index(i, count);
                if (parent[i] == i && IsFinite(positions[i]))
                    unique++;
            }
            if (unique < 2)
                return;

            double inverseCell = 1.0 / (tolerance * k_CellScale);
            double toleranceSq = (double)tolerance * tolerance;

            int capacity = ExactPositionTable.Capacity(unique);
            int mask = capacity - 1;
            var cellKeys = new NativeList<int3>(capacity, allocator);
            var cellHeads = new NativeList<int>(capacity, allocator);
            var nextInCell = new NativeList<int>(count, allocator);
            cellKeys.ResizeUninitialized(capacity);
            cellHeads.ResizeUninitialized(capacity);
            nextInCell.ResizeUninitialized(count);
            KernelChecks.Range(0, capacity, cellKeys.Length);
            KernelChecks.Range(0, capacity, cellHeads.Length);
            KernelChecks.Range(0, count, nextInCell.Length);
            KernelChecks.Index(mask, capacity); // the mask's highest slot is in the table
            int3* keys = (int3*)cellKeys.GetUnsafePtr();
            int* heads = (int*)cellHeads.GetUnsafePtr();
            int* next = (int*)nextInCell.GetUnsafePtr();
            UnsafeUtility.MemSet(heads, 0xFF, (long)capacity * sizeof(int));

            for (int i = 0; i < count; i++)
            {
                KernelChecks.Index(i, count);
                if (parent[i] != i)
                    continue; // an exact duplicate: it follows its first occurrence
                float3 p = positions[i];
                if (!IsFinite(p))
                    continue;
                int cx = CellCoordinate(p.x, inverseCell, out int sx);
                int cy = CellCoordinate(p.y, inverseCell, out int sy);
                int cz = CellCoordinate(p.z, inverseCell, out int sz);

                int root = i; // i has not been united with anything yet
                for (int corner = 0; corner < 8; corner++)
                {
                    KernelChecks.Index(corner, 8);
                    int x = cx + ((corner & 1) != 0 ? sx : 0);
                    int y = cy + ((corner & 2) != 0 ? sy : 0);
                    int z = cz + ((corner & 4) != 0 ? sz : 0);
                    int slot = (int)(HashCell(x, y, z) & (uint)mask);
                    int head = -1;
                    int probesLeft = mask + 1;
                    KernelChecks.Index(slot, capacity);
                    while (heads[slot] >= 0)
                    {
                        KernelChecks.Step(ref probesLeft);
                        int3 k = keys[slot];
                        if (k.x == x && k.y == y && k.z == z)
                        {
                            head = heads[slot];
                            break;
                        }
                        slot = (slot + 1) & mask;
                        KernelChecks.Index(slot, capacity);
                    }
                    int chainLeft = count;
                    for (int j = head; j >= 0; j = next[j])
                    {
                        KernelChecks.Step(ref chainLeft);
                        KernelChecks.Index(j, count);
                        int rj = UnionFind.Find(parent, count, j);
                        if (rj == root)
                            continue;
                        float3 q = positions[j];
                        double ex = (double)p.x - q.x;
                        double ey = (double)p.y - q.y;
                        double ez = (double)p.z - q.z;
                        if (ex * ex + ey * ey + ez * ez > toleranceSq)
                            continue;
                        // Union by smallest index: the root of a cluster is its first vertex.
                        if (rj < root)
                        {
                            parent[root] = rj;
                            root = rj;
                        }
                        else
                        {
                            parent[rj] = root;
                        }
                    }
                }

                // Insert i into its own cell.
                int own = (int)(HashCell(cx, cy, cz) & (uint)mask);
                int slotsLeft = mask + 1;
                while (true)
                {
                    KernelChecks.Step(ref slotsLeft);
                    KernelChecks.Index(own, capacity);
                    if (heads[own] < 0)
                    {
                        keys[own] = new int3(cx, cy, cz);
                        next[i] = -1;
                        heads[own] = i;
                        break;
                    }
                    int3 k = keys[own];
                    if (k.x == cx && k.y == cy && k.z == cz)
                    {
                        next[i] = heads[own];
                        heads[own] = i;
                        break;
                    }
                    own = (own + 1) & mask;
                }
            }

            cellKeys.Dispose();
            cellHeads.Dispose();
            nextInCell.Dispose();
        }

        // Turns the parent forest into dense ids in order of first appearance, in place. Valid because
        // parent[i] <= i, with equality exactly at the roots (each cluster's first vertex).
        static int NumberClusters(int* idsOrParents, int count)
        {
            int next = 0;
            for (int i = 0; i < count; i++)
            {
                KernelChecks.Index(i, count);
                int p = idsOrParents[i];
                KernelChecks.Index(p, i + 1); // a parent is never after its vertex
                idsOrParents[i] = p == i ? next++ : idsOrParents[p];
            }
            return next;
        }
    }
}
