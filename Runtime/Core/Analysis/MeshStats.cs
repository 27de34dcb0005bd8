// Whole-mesh measures: signed volume, surface area, bounds, and the edge topology after welding positions.
using System;
using System.Runtime.CompilerServices;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Measures of a triangle mesh, used by tests, benchmarks and the editor to check the invariants of a cut
    /// (closed pieces, conserved volume and area). Triangles are read from the whole index list in threes (a
    /// trailing partial triangle is ignored); a triangle with an index outside [0, vertex count) is skipped by every
    /// measure. Winding: outward normal = cross(b - a, c - a), as in <see cref="MeshBuffers"/>. Sums accumulate in
    /// double precision. All methods are static, allocate only the scratch memory they are given and free it
    /// before returning, and may run concurrently on different meshes.
    /// </summary>
    public static unsafe class MeshStats
    {
        // ---- volume ------------------------------------------------------------------------------------------

        /// <summary>
        /// The signed volume enclosed by the triangles, sum of dot(a, cross(b, c)) / 6 (mesh units cubed): positive
        /// for a closed, outward-wound mesh, negative when it is inside out. For an open mesh it depends on where
        /// the origin is.
        /// </summary>
        public static double SignedVolume(in MeshBuffers mesh)
        {
            if (!mesh.IsCreated || mesh.IndexCount < 3)
                return 0.0;
            return SignedVolume((float3*)mesh.Positions.GetUnsafeReadOnlyPtr(), mesh.VertexCount,
                (int*)mesh.Indices.GetUnsafeReadOnlyPtr(), mesh.IndexCount);
        }

        /// <summary><see cref="SignedVolume(in MeshBuffers)"/> of a mesh read in place, such as one entry of a
        /// batch (<see cref="MeshSource.From(in MeshBatch, int)"/>).</summary>
        internal static double SignedVolume(in MeshSource mesh) =>
            SignedVolume(mesh.Positions, mesh.VertexCount, mesh.Indices, mesh.IndexCount);

        /// <summary><see cref="SignedVolume(in MeshBuffers)"/> over raw buffers: <paramref name="indexCount"/>
        /// indices into <paramref name="vertexCount"/> positions.</summary>
        public static double SignedVolume(float3* positions, int vertexCount, int* indices, int indexCount)
        {
            double sum = 0.0;
            int triangles = indexCount / 3;
            for (int t = 0; t < triangles; t++)
            {
                if (!Triangle(indices, indexCount, t, vertexCount, out int ia, out int ib, out int ic))
                    continue;
                float3 a = positions[ia], b = positions[ib], c = positions[ic];
                // dot(a, cross(b, c)), every product in double.
                double cx = (double)b.y * c.z - (double)b.z * c.y;
                double cy = (double)b.z * c.x - (double)b.x * c.z;
                double cz = (double)b.x * c.y - (double)b.y * c.x;
                sum += a.x * cx + a.y * cy + a.z * cz;
            }
            return sum / 6.0;
        }

        // ---- area --------------------------------------------------------------------------------------------

        /// <summary>Total area of the triangles, sum of |cross(b - a, c - a)| / 2 (mesh units squared).</summary>
        public static double SurfaceArea(in MeshBuffers mesh)
        {
            if (!mesh.IsCreated || mesh.IndexCount < 3)
                return 0.0;
            return SurfaceArea((float3*)mesh.Positions.GetUnsafeReadOnlyPtr(), mesh.VertexCount,
                (int*)mesh.Indices.GetUnsafeReadOnlyPtr(), mesh.IndexCount);
        }

        /// <summary>Area of the triangles of one submesh; 0 when <paramref name="subMesh"/> is out of range.</summary>
        public static double SurfaceArea(in MeshBuffers mesh, int subMesh)
        {
            if (!mesh.IsCreated || (uint)subMesh >= (uint)mesh.SubMeshCount)
                return 0.0;
            SubMeshRange range = mesh.SubMeshes[subMesh];
            if (range.IndexStart < 0 || range.IndexCount < 3 || range.IndexStart + range.IndexCount > mesh.IndexCount)
                return 0.0;
            return SurfaceArea((float3*)mesh.Positions.GetUnsafeReadOnlyPtr(), mesh.VertexCount,
                (int*)mesh.Indices.GetUnsafeReadOnlyPtr() + range.IndexStart, range.IndexCount);
        }

        /// <summary><see cref="SurfaceArea(in MeshBuffers)"/> over raw buffers.</summary>
        public static double SurfaceArea(float3* positions, int vertexCount, int* indices, int indexCount)
        {
            double sum = 0.0;
            int triangles = indexCount / 3;
            for (int t = 0; t < triangles; t++)
            {
                if (!Triangle(indices, indexCount, t, vertexCount, out int ia, out int ib, out int ic))
                    continue;
                float3 a = positions[ia], b = positions[ib], c = positions[ic];
                double ux = (double)b.x - a.x, uy = (double)b.y - a.y, uz = (double)b.z - a.z;
                double vx = (double)c.x - a.x, vy = (double)c.y - a.y, vz = (double)c.z - a.z;
                double nx = uy * vz - uz * vy;
                double ny = uz * vx - ux * vz;
                double nz = ux * vy - uy * vx;
                sum += Math.Sqrt(nx * nx + ny * ny + nz * nz);
            }
            return sum * 0.5;
        }

        // ---- bounds ------------------------------------------------------------------------------------------

        /// <summary>Bounds of every position (referenced by a triangle or not); <see cref="Aabb.Empty"/> for no
        /// vertices. NaN coordinates are ignored.</summary>
        public static Aabb Bounds(in MeshBuffers mesh)
        {
            if (!mesh.IsCreated)
                return Aabb.Empty;
            return Bounds((float3*)mesh.Positions.GetUnsafeReadOnlyPtr(), mesh.VertexCount);
        }

        /// <summary><see cref="Bounds(in MeshBuffers)"/> over a raw buffer of <paramref name="count"/> positions.</summary>
        public static Aabb Bounds(float3* positions, int count)
        {
            Aabb box = Aabb.Empty;
            for (int i = 0; i < count; i++)
            {
                KernelChecks.Index(i, count);
                box.Encapsulate(positions[i]);
            }
            return box;
        }

        // ---- edges -------------------------------------------------------------------------------------------

        /// <summary>
        /// Welds positions at <paramref name="weldTolerance"/> (mesh units; 0 = exact, see <see cref="PositionWelder"/>),
        /// then counts each undirected edge's uses in either direction over the triangles that are neither invalid
        /// nor degenerate (two corners welded together), and the connected components. Expected linear time.
        /// Scratch memory comes from <paramref name="scratchAllocator"/> and is freed before returning.
        /// </summary>
        public static EdgeReport AnalyzeEdges(in MeshBuffers mesh, float weldTolerance,
            AllocatorManager.AllocatorHandle scratchAllocator)
        {
            if (!mesh.IsCreated)
                return new EdgeReport { WeldTolerance = weldTolerance };
            return AnalyzeEdges((float3*)mesh.Positions.GetUnsafeReadOnlyPtr(), mesh.VertexCount,
                (int*)mesh.Indices.GetUnsafeReadOnlyPtr(), mesh.IndexCount, weldTolerance, scratchAllocator);
        }

        /// <summary><see cref="AnalyzeEdges(in MeshBuffers, float, AllocatorManager.AllocatorHandle)"/> over raw
        /// buffers: <paramref name="indexCount"/> indices into <paramref name="vertexCount"/> positions.</summary>
        public static EdgeReport AnalyzeEdges(float3* positions, int vertexCount, int* indices, int indexCount,
            float weldTolerance, AllocatorManager.AllocatorHandle scratchAllocator)
        {
            var scratch = new EdgeAnalysisScratch(scratchAllocator);
            EdgeReport report = Analyze(positions, vertexCount, indices, indexCount, weldTolerance, scratchAllocator,
                ref scratch);
            scratch.Dispose();
            return report;
        }

        /// <summary>
        /// <see cref="AnalyzeEdges(in MeshBuffers, float, AllocatorManager.AllocatorHandle)"/> at weld tolerance 0,
        /// in <paramref name="scratch"/>'s reused buffers instead of fresh ones: the same report, no allocation
        /// once the scratch has grown to the mesh.
        /// </summary>
        internal static EdgeReport AnalyzeEdgesExact(in MeshBuffers mesh, ref EdgeAnalysisScratch scratch)
        {
            if (!mesh.IsCreated)
                return new EdgeReport();
            return Analyze((float3*)mesh.Positions.GetUnsafeReadOnlyPtr(), mesh.VertexCount,
                (int*)mesh.Indices.GetUnsafeReadOnlyPtr(), mesh.IndexCount, 0f, Allocator.None, ref scratch);
        }

        /// <summary>
        /// <see cref="AnalyzeEdgesExact"/>'s <see cref="EdgeReport.IsClosedAndOriented"/> without the rest of the
        /// report: the same weld and edge tally, but no component or used-vertex count, so about a third less work,
        /// and the tally stops at the first edge not used once each way (an open mesh costs less still).
        /// </summary>
        internal static bool IsClosedAndOrientedExact(in MeshBuffers mesh, ref EdgeAnalysisScratch scratch)
        {
            if (!mesh.IsCreated)
                return false;
            return Analyze((float3*)mesh.Positions.GetUnsafeReadOnlyPtr(), mesh.VertexCount,
                (int*)mesh.Indices.GetUnsafeReadOnlyPtr(), mesh.IndexCount, 0f, Allocator.None, ref scratch,
                false).IsClosedAndOriented;
        }

        // The analysis in scratch's buffers (resized as needed); a positive tolerance's weld takes its working
        // memory from toleranceAllocator, the exact weld from the scratch.
        static EdgeReport Analyze(float3* positions, int vertexCount, int* indices, int indexCount, float weldTolerance,
            AllocatorManager.AllocatorHandle toleranceAllocator, ref EdgeAnalysisScratch scratch, bool components = true)
        {
            var report = new EdgeReport { WeldTolerance = weldTolerance, TriangleCount = indexCount / 3 };
            if (vertexCount <= 0)
            {
                report.InvalidTriangles = report.TriangleCount;
                return report;
            }
            scratch.Ids.ResizeUninitialized(vertexCount);
            KernelChecks.Range(0, vertexCount, scratch.Ids.Length);
            int* ids = (int*)scratch.Ids.GetUnsafePtr();
            int welded = weldTolerance > 0f
                ? PositionWelder.Weld(positions, vertexCount, weldTolerance, ids, toleranceAllocator)
                : PositionWelder.WeldExact(positions, vertexCount, ids, ref scratch.WeldTable);
            CountEdges(vertexCount, indices, ids, welded, ref scratch, ref report, components);
            return report;
        }

        // Counts edge uses over welded ids (one per vertex, welded distinct) in scratch's lists, and with
        // `components` the used vertices and the connected components too. Without `components` only
        // IsClosedAndOriented is asked for: the tally stops at the first edge that is not used once each way (a
        // boundary, non-manifold or misoriented edge, counted), so the other counts may be short.
        static void CountEdges(int vertexCount, int* indices, int* ids, int welded, ref EdgeAnalysisScratch scratch,
            ref EdgeReport report, bool components)
        {
            report.WeldedVertexCount = welded;
            // Edges are bucketed by their smaller welded id (a counting sort, linear), then each bucket is scanned
            // with per-id scratch: no hash table, and memory proportional to the mesh.
            int triangles = report.TriangleCount;
            scratch.Start.ResizeUninitialized(welded + 1);
            scratch.Entries.ResizeUninitialized(math.max(1, 3 * triangles));
            scratch.Stamp.ResizeUninitialized(welded);
            scratch.Uses.ResizeUninitialized(welded);
            scratch.Components.ResizeUninitialized(welded);
            int* start = (int*)scratch.Start.GetUnsafePtr();
            int* entries = (int*)scratch.Entries.GetUnsafePtr();
            int* stamp = (int*)scratch.Stamp.GetUnsafePtr();
            int2* uses = (int2*)scratch.Uses.GetUnsafePtr(); // x: uses low->high, y: high->low
            int* parent = (int*)scratch.Components.GetUnsafePtr();
            // The lists' lengths bound every index the passes compute (checks-only: unused where checks are off).
            int startLength = scratch.Start.Length, entriesLength = scratch.Entries.Length;
            int stampLength = scratch.Stamp.Length, usesLength = scratch.Uses.Length;
            int parentLength = scratch.Components.Length;
            KernelChecks.Range(0, welded + 1, startLength);
            KernelChecks.Range(0, welded, stampLength);
            KernelChecks.Range(0, welded, usesLength);
            KernelChecks.Range(0, welded, parentLength);
            UnsafeUtility.MemClear(start, (long)(welded + 1) * sizeof(int));
            UnsafeUtility.MemSet(stamp, 0xFF, (long)welded * sizeof(int));
            // parent[w] = -1 marks a welded position no counted triangle uses.
            if (components)
                UnsafeUtility.MemSet(parent, 0xFF, (long)welded * sizeof(int));

            // Pass 1: classify triangles, count edges per bucket, join components.
            for (int t = 0; t < triangles; t++)
            {
                if (!Triangle(indices, 3 * triangles, t, vertexCount, out int ia, out int ib, out int ic))
                {
                    report.InvalidTriangles++;
                    continue;
                }
                int a = ids[ia], b = ids[ib], c = ids[ic];
                if (a == b || b == c || c == a)
                {
                    report.DegenerateTriangles++;
                    continue;
                }
                int ab = math.min(a, b) + 1, bc = math.min(b, c) + 1, ca = math.min(c, a) + 1;
                KernelChecks.Index(ab, startLength);
                KernelChecks.Index(bc, startLength);
                KernelChecks.Index(ca, startLength);
                start[ab]++;
                start[bc]++;
                start[ca]++;

                if (!components)
                    continue;
                KernelChecks.Index(a, parentLength);
                KernelChecks.Index(b, parentLength);
                KernelChecks.Index(c, parentLength);
                if (parent[a] < 0) { parent[a] = a; report.UsedVertexCount++; }
                if (parent[b] < 0) { parent[b] = b; report.UsedVertexCount++; }
                if (parent[c] < 0) { parent[c] = c; report.UsedVertexCount++; }
                UnionFind.UnionByLowestIndex(parent, parentLength, a, b);
                UnionFind.UnionByLowestIndex(parent, parentLength, a, c);
            }
            for (int w = 0; w < welded; w++)
            {
                int after = w + 1;
                KernelChecks.Index(w, startLength);
                KernelChecks.Index(after, startLength);
                start[after] += start[w];
            }

            // Pass 2: fill the buckets (start[w] runs up to the next bucket's start, then is shifted back).
            for (int t = 0; t < triangles; t++)
            {
                if (!Triangle(indices, 3 * triangles, t, vertexCount, out int ia, out int ib, out int ic))
                    continue;
                int a = ids[ia], b = ids[ib], c = ids[ic];
                if (a == b || b == c || c == a)
                    continue;
                AddEntry(start, startLength, entries, entriesLength, a, b);
                AddEntry(start, startLength, entries, entriesLength, b, c);
                AddEntry(start, startLength, entries, entriesLength, c, a);
            }
            for (int w = welded; w > 0; w--)
            {
                int before = w - 1;
                KernelChecks.Index(w, startLength);
                KernelChecks.Index(before, startLength);
                start[w] = start[before];
            }
            start[0] = 0;

            // Pass 3: per bucket (edges whose smaller id is w), tally each distinct larger id's uses.
            for (int w = 0; w < welded; w++)
            {
                int after = w + 1;
                KernelChecks.Index(w, startLength);
                KernelChecks.Index(after, startLength);
                int begin = start[w], end = start[after];
                KernelChecks.Range(begin, end - begin, entriesLength);
                for (int i = begin; i < end; i++)
                {
                    KernelChecks.Index(i, entriesLength);
                    int m = entries[i] >> 1;
                    KernelChecks.Index(m, stampLength);
                    KernelChecks.Index(m, usesLength);
                    if (stamp[m] != w)
                    {
                        stamp[m] = w;
                        uses[m] = new int2(0, 0);
                    }
                    if ((entries[i] & 1) != 0)
                        uses[m].x++;
                    else
                        uses[m].y++;
                }
                for (int i = begin; i < end; i++)
                {
                    KernelChecks.Index(i, entriesLength);
                    int m = entries[i] >> 1;
                    KernelChecks.Index(m, stampLength);
                    KernelChecks.Index(m, usesLength);
                    if (stamp[m] != w)
                        continue; // already counted
                    stamp[m] = ~w;
                    int2 n = uses[m];
                    int total = n.x + n.y;
                    report.EdgeCount++;
                    if (total == 1)
                        report.BoundaryEdges++;
                    else if (total > 2)
                        report.NonManifoldEdges++;
                    if (math.abs(n.x - n.y) > (total & 1))
                        report.MisorientedEdges++;
                    if (!components && !(n.x == 1 && n.y == 1))
                        return;
                }
            }

            if (components)
                for (int w = 0; w < welded; w++)
                {
                    KernelChecks.Index(w, parentLength);
                    if (parent[w] == w)
                        report.Components++;
                }

        }

        // The corners of triangle t of the indexCount indices; false when one is outside [0, vertexCount): every
        // measure skips that triangle.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static bool Triangle(int* indices, int indexCount, int t, int vertexCount, out int a, out int b, out int c)
        {
            KernelChecks.Range(3 * t, 3, indexCount);
            a = indices[3 * t];
            b = indices[3 * t + 1];
            c = indices[3 * t + 2];
            bool inside = (uint)a < (uint)vertexCount && (uint)b < (uint)vertexCount && (uint)c < (uint)vertexCount;
            // The corners the caller will read, checked apart from the test above (checks-only).
            if (inside)
            {
                KernelChecks.Index(a, vertexCount);
                KernelChecks.Index(b, vertexCount);
                KernelChecks.Index(c, vertexCount);
            }
            return inside;
        }

        // Records the directed edge from -> to in the bucket of its smaller end: (larger end << 1) | (from < to).
        // The lengths bound the checks only.
        static void AddEntry(int* start, int startLength, int* entries, int entriesLength, int from, int to)
        {
            bool forward = from < to;
            int lo = forward ? from : to;
            int hi = forward ? to : from;
            KernelChecks.Index(lo, startLength);
            int slot = start[lo]++;
            KernelChecks.Index(slot, entriesLength);
            entries[slot] = (hi << 1) | (forward ? 1 : 0);
        }
    }
}
