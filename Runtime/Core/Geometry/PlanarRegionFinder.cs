// Finds the regions of a fracture piece for PlanarRegionMerger (a union-find over the triangles of the submeshes
// searched, grouped by a counting sort) and checks them with PlanarRegionAnalyser, leaving a region that is already
// its polygon unchecked unless it may share a point with another.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>The regions of one piece (see <see cref="PlanarRegionMerger"/>) into the merge scratch: the piece's
    /// triangles of one submesh connected through shared vertex indices, each checked or deferred.</summary>
    internal static unsafe class PlanarRegionFinder
    {
        // Finds the piece's regions (of submesh onlySubMesh only, when it is >= 0) into s.Regions and checks them,
        // recording their boundaries; returns how many passed, or -1 when there is nothing to search. With
        // deferClean, a region that is a polygon triangulated without interior points (CleanByCount) is left
        // unchecked and listed in s.Deferred.
        public static int FindRegions(in MeshBatch batch, in MeshBatchEntry e, int onlySubMesh, bool deferClean, ref PlanarMergeScratch s)
        {
            return FindRegions(batch, e, onlySubMesh, deferClean, -1, ref s);
        }

        // As above. leadingVertices, when not negative and onlySubMesh is the last submesh: the piece's vertices are
        // numbered in the order its triangles first use them, submesh by submesh (a plane cut's side, as PlaneCutter
        // writes it), and the submeshes before onlySubMesh use vertices [0, leadingVertices): the highest of their
        // indices is leadingVertices - 1, which the search then takes without a pass over them.
        public static int FindRegions(in MeshBatch batch, in MeshBatchEntry e, int onlySubMesh, bool deferClean,
            int leadingVertices, ref PlanarMergeScratch s)
        {
            s.Regions.Clear();
            s.Boundary.Clear();
            s.Deferred.Clear();
            int triangleCount = e.IndexCount / 3;
            if (triangleCount < 2 || onlySubMesh >= e.SubMeshCount)
                return -1;
            // Read-only pointers: the batch may be a job's [ReadOnly] input (InputPlanarJob, generation 1's parent), and
            // the search only reads it.
            float3* p = batch.Positions.GetUnsafeReadOnlyPtr() + e.VertexStart;
            float* attributes = batch.Attributes.GetUnsafeReadOnlyPtr() + (long)e.VertexStart * batch.Layout.Stride;
            int stride = batch.Layout.Stride;
            int* tri = batch.Indices.GetUnsafeReadOnlyPtr() + e.IndexStart;
            SubMeshRange* ranges = batch.SubMeshes.GetUnsafeReadOnlyPtr() + e.SubMeshStart;
            int vertexCount = e.VertexCount;
            // The triangles searched for regions: [tFirst, tEnd), one submesh's or all (the submeshes are in order).
            int tFirst = 0, tEnd = triangleCount;
            if (onlySubMesh >= 0)
            {
                tFirst = ranges[onlySubMesh].IndexStart / 3;
                tEnd = tFirst + ranges[onlySubMesh].IndexCount / 3;
            }
            int searched = tEnd - tFirst;
            if (searched < 2)
                return -1;
            s.Parent.ResizeUninitialized(vertexCount);
            s.Stamp.ResizeUninitialized(vertexCount);
            s.Local.ResizeUninitialized(vertexCount);
            s.Next.ResizeUninitialized(vertexCount);
            s.Prev.ResizeUninitialized(vertexCount);
            s.RegionOf.ResizeUninitialized(vertexCount);
            s.Flags.ResizeUninitialized(vertexCount);
            s.SubMeshOf.ResizeUninitialized(vertexCount);
            // The searched triangles' vertices are [first, vertexCount) when every vertex of the other submeshes
            // comes before the lowest of theirs (as the cut writes a piece: the caps' vertices of their own, after
            // the surface's); then the per-vertex state is kept for that range only, and no vertex is shared.
            int first = 0;
            if (onlySubMesh >= 0)
            {
                int lowest = int.MaxValue, highestOther = -1;
                for (int i = 3 * tFirst; i < 3 * tEnd; i++)
                    lowest = math.min(lowest, tri[i]);
                if (leadingVertices >= 0 && onlySubMesh == e.SubMeshCount - 1)
                    highestOther = leadingVertices - 1;
                else
                {
                    for (int sm = 0; sm < e.SubMeshCount; sm++)
                    {
                        if (sm == onlySubMesh)
                            continue;
                        for (int j = ranges[sm].IndexStart; j < ranges[sm].IndexStart + ranges[sm].IndexCount; j++)
                            highestOther = math.max(highestOther, tri[j]);
                    }
                }
                if (highestOther < lowest)
                    first = lowest;
            }
            s.SearchFirst = first;
            int span = vertexCount - first;
            int* parent = s.Parent.GetUnsafePtr();
            int* subMeshOf = s.SubMeshOf.GetUnsafePtr();
            int* stamp = s.Stamp.GetUnsafePtr();
            UnsafeUtility.MemSet(stamp + first, 0xFF, (long)span * sizeof(int));
            UnsafeUtility.MemSet(s.RegionOf.GetUnsafePtr() + first, 0xFF, (long)span * sizeof(int));
            UnsafeUtility.MemSet(subMeshOf + first, 0xFF, (long)span * sizeof(int));
            byte* flags = s.Flags.GetUnsafePtr();
            UnsafeUtility.MemClear(flags + first, span);
            for (int v = first; v < vertexCount; v++)
                parent[v] = v;
            // A vertex two submeshes share belongs to no region (flag 1).
            for (int sm = 0; sm < e.SubMeshCount; sm++)
            {
                if (first > 0 && sm != onlySubMesh)
                    continue;
                SubMeshRange r = ranges[sm];
                for (int j = r.IndexStart; j < r.IndexStart + r.IndexCount; j++)
                {
                    int v = tri[j];
                    if (subMeshOf[v] < 0)
                        subMeshOf[v] = sm;
                    else if (subMeshOf[v] != sm)
                        flags[v] |= 1;
                }
            }
            for (int t = tFirst; t < tEnd; t++)
                Union(parent, tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]);
            // The searched triangles grouped by region (counting sort on the root, stable). The counting pass also
            // points every vertex of the searched triangles at its root, which it does from here on (a triangle's
            // corners share one root).
            s.Order.ResizeUninitialized(searched);
            s.Remap.ResizeUninitialized(span + 1);
            int* start = s.Remap.GetUnsafePtr() - first;
            UnsafeUtility.MemClear(start + first, (long)(span + 1) * sizeof(int));
            for (int t = tFirst; t < tEnd; t++)
            {
                int root = Find(parent, tri[3 * t]);
                parent[tri[3 * t]] = root;
                parent[tri[3 * t + 1]] = root;
                parent[tri[3 * t + 2]] = root;
                start[root + 1]++;
            }
            for (int v = first; v < vertexCount; v++)
                start[v + 1] += start[v];
            int* order = s.Order.GetUnsafePtr();
            for (int t = tFirst; t < tEnd; t++)
                order[start[parent[tri[3 * t]]]++] = t;

            // The regions and their boundaries.
            int validCount = 0;
            for (int g0 = 0; g0 < searched;)
            {
                int root = parent[tri[3 * order[g0]]];
                int g1 = g0 + 1;
                while (g1 < searched && parent[tri[3 * order[g1]]] == root)
                    g1++;
                PlanarRegion region;
                if (deferClean && CleanByCount(tri, order, g0, g1, s.Regions.Length, stamp))
                {
                    region = new PlanarRegion { OrderStart = g0, OrderEnd = g1, BoundaryStart = s.Boundary.Length, InteriorVertex = -1 };
                    s.Deferred.Add(s.Regions.Length);
                }
                else
                    region = PlanarRegionAnalyser.Analyse(p, attributes, stride, tri, order, g0, g1, s.Regions.Length, ref s);
                region.SubMesh = subMeshOf[tri[3 * order[g0]]];
                s.Regions.Add(region);
                validCount += region.Valid ? 1 : 0;
                g0 = g1;
            }
            return validCount;
        }

        // Checks the regions CleanByCount deferred that hold a point exactly one other vertex of the piece has, that
        // vertex being in another region searched: only such a point can be dropped from a clean region (a shared
        // point on a straight run), or let its partner drop it. The others would be kept as they are, valid or not,
        // and no region can drop a point with them, so the pieces are those a check of every region gives. Returns
        // how many of them passed. Needs the position ids.
        public static int CheckDeferred(float3* p, float* attributes, int stride, int* tri, int onlySubMesh, ref PlanarMergeScratch s)
        {
            int* parent = s.Parent.GetUnsafePtr();
            int* subMeshOf = s.SubMeshOf.GetUnsafePtr();
            int* id = s.PositionId.GetUnsafePtr();
            int* positionCount = s.PositionCount.GetUnsafePtr();
            int2* holders = s.PositionHolders.GetUnsafePtr();
            byte* flags = s.Flags.GetUnsafePtr();
            int* order = s.Order.GetUnsafePtr();
            int valid = 0;
            for (int d = 0; d < s.Deferred.Length; d++)
            {
                int r = s.Deferred[d];
                ref PlanarRegion region = ref s.Regions.ElementAt(r);
                bool shares = false;
                for (int i = region.OrderStart; i < region.OrderEnd && !shares; i++)
                {
                    int t = order[i];
                    for (int j = 0; j < 3; j++)
                    {
                        int v = tri[3 * t + j];
                        int k = id[v];
                        if (positionCount[k] != 2)
                            continue;
                        int w = holders[k].x == v ? holders[k].y : holders[k].x;
                        if (w >= s.SearchFirst && (onlySubMesh < 0 ? subMeshOf[w] >= 0 : subMeshOf[w] == onlySubMesh) &&
                            (flags[w] & 1) == 0 && parent[w] != parent[v])
                        {
                            shares = true;
                            break;
                        }
                    }
                }
                if (!shares)
                    continue;
                PlanarRegion checkedRegion = PlanarRegionAnalyser.Analyse(p, attributes, stride, tri, order, region.OrderStart,
                    region.OrderEnd, r, ref s);
                checkedRegion.SubMesh = region.SubMesh;
                s.Regions[r] = checkedRegion;
                valid += checkedRegion.Valid ? 1 : 0;
            }
            return valid;
        }

        // Whether a region of t triangles and v distinct vertices has t = v - 2. A planar region of b boundary points,
        // i interior points and h holes has t = b + 2i + 2h - 2 triangles and v = b + i, so t - v + 2 = i + 2h:
        // zero only with no interior point and no hole, a polygon triangulated without interior points (the merge
        // leaves every region it re-triangulates so, and a region no cut reached since stays so). Such a region is
        // kept as it is unless a point of it can be dropped (CheckDeferred); a region that is no such disk (not
        // manifold) is kept as it is either way. Stamps of its vertices: -2 - index.
        static bool CleanByCount(int* tri, int* order, int g0, int g1, int index, int* stamp)
        {
            int mark = -2 - index, distinct = 0;
            for (int i = g0; i < g1; i++)
            {
                int t = order[i];
                for (int j = 0; j < 3; j++)
                {
                    int v = tri[3 * t + j];
                    if (stamp[v] != mark)
                    {
                        stamp[v] = mark;
                        distinct++;
                    }
                }
            }
            return g1 - g0 == distinct - 2;
        }

        static int Find(int* parent, int v)
        {
            while (parent[v] != v)
            {
                parent[v] = parent[parent[v]];
                v = parent[v];
            }
            return v;
        }

        // Joins a triangle's three vertices. The smallest index becomes the root, so every region's root is its
        // smallest vertex index and regions come out in a fixed order.
        static void Union(int* parent, int a, int b, int c)
        {
            int ra = Find(parent, a), rb = Find(parent, b), rc = Find(parent, c);
            if (ra == rb && rb == rc)
                return;
            int root = math.min(ra, math.min(rb, rc));
            parent[ra] = root;
            parent[rb] = root;
            parent[rc] = root;
        }
    }
}
