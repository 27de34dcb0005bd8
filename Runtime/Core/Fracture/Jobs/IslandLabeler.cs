// Labels the connected parts (islands) of a mesh for IslandSplitter, and merges the smallest beyond a budget.
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// The labelling behind <see cref="IslandSplitter"/> (see its contract): which part each triangle and vertex
    /// belongs to, left in <see cref="IslandScratch"/> for <see cref="IslandWriter"/>. Expects a valid mesh and a
    /// created scratch; the splitter checks both.
    /// </summary>
    internal static unsafe class IslandLabeler
    {
        // Labels the parts, numbered by first triangle, and returns their count. Two steps:
        // 1. a union-find over vertex indices joins the corners of every triangle (no hashing);
        // 2. sets that share an exact position (UV seams, the cap against the sides) are joined through a hash
        //    table of the positions of every vertex outside the largest set, probed by the vertices inside it.
        //    A mesh that step 1 leaves in one set needs no table; a cut piece's largest set is most of it.
        // For more than one part, leaves VertexPart (-1 where no triangle reaches) and TrianglePart filled.
        public static int Label(in MeshBuffers mesh, ref IslandScratch scratch)
        {
            return Label(mesh.Positions.GetUnsafeReadOnlyPtr(), mesh.VertexCount, mesh.Indices.GetUnsafeReadOnlyPtr(),
                mesh.IndexCount, ref scratch);
        }

        /// <summary>
        /// The same parts of a mesh a Voronoi cell's local kernel wrote (<see cref="VoronoiLocalCut"/>), given which of
        /// its vertices lie at input positions far from every cell face (<paramref name="far"/>: one byte per vertex, 1
        /// for those; <see cref="VoronoiLocalScratch.FarOutput"/>, all of them whichever way the kernel wrote them).
        /// Two vertices at one exact position are both far or both not (a point the kernel makes lies on a face within
        /// its rounding, far below <see cref="VoronoiLocalCut.FaceReach"/>), so when no vertex outside the largest set is
        /// far, the far vertices inside it can not share a position with one outside and are not looked up in step 2:
        /// the joins, so the parts, are the same. 0 for an empty mesh or a scratch not created.
        /// </summary>
        public static int Label(in MeshBuffers mesh, byte* far, ref IslandScratch scratch)
        {
            if (!scratch.IsCreated || mesh.VertexCount == 0 || mesh.IndexCount == 0)
                return 0;
            return Label(mesh.Positions.GetUnsafeReadOnlyPtr(), mesh.VertexCount, mesh.Indices.GetUnsafeReadOnlyPtr(),
                mesh.IndexCount, ref scratch, far);
        }

        /// <summary><see cref="Label(in MeshBuffers, ref IslandScratch)"/> of a mesh given by its buffers (indices
        /// relative to <paramref name="positions"/>), such as the tail of a batch a cut has just written; with
        /// <paramref name="far"/>, as <see cref="Label(in MeshBuffers, byte*, ref IslandScratch)"/>.</summary>
        public static int Label(float3* positions, int vertexCount, int* indices, int indexCount, ref IslandScratch scratch,
            byte* far = null)
        {
            int triangleCount = indexCount / 3;

            scratch.Parent.ResizeUninitialized(vertexCount);
            int* parent = scratch.Parent.GetUnsafePtr();
            UnsafeUtility.MemSet(parent, 0xFF, (long)vertexCount * sizeof(int)); // every vertex a root of size 1
            int sets = vertexCount;
            for (int t = 0; t < triangleCount; t++)
            {
                int a = UnionFind.FindSized(parent, vertexCount, indices[3 * t]);
                int b = UnionFind.FindSized(parent, vertexCount, indices[3 * t + 1]);
                if (a != b)
                {
                    a = UnionFind.LinkBySize(parent, vertexCount, a, b);
                    sets--;
                }
                int c = UnionFind.FindSized(parent, vertexCount, indices[3 * t + 2]);
                if (a != c)
                {
                    UnionFind.LinkBySize(parent, vertexCount, a, c);
                    sets--;
                }
            }

            // One set left holds every vertex, so every triangle: one part, without labelling the triangles. (More
            // sets may still be one part when some vertices are used by no triangle; the labelling below decides.)
            if (sets == 1)
                return 1;
            int largest = -1;
            for (int v = 0; v < vertexCount; v++)
                if (parent[v] < 0 && (largest < 0 || parent[v] < parent[largest]))
                    largest = v;
            int outside = vertexCount + parent[largest];
            sets -= JoinSharedPositions(positions, vertexCount, parent, largest, outside, far, ref scratch);
            if (sets == 1)
                return 1;

            scratch.RootPart.ResizeUninitialized(vertexCount);
            int* rootPart = scratch.RootPart.GetUnsafePtr();
            UnsafeUtility.MemSet(rootPart, 0xFF, (long)vertexCount * sizeof(int));
            scratch.TrianglePart.ResizeUninitialized(triangleCount);
            int* trianglePart = scratch.TrianglePart.GetUnsafePtr();
            int parts = 0;
            for (int t = 0; t < triangleCount; t++)
            {
                int root = UnionFind.FindSized(parent, vertexCount, indices[3 * t]);
                if (rootPart[root] < 0)
                    rootPart[root] = parts++;
                trianglePart[t] = rootPart[root];
            }
            if (parts <= 1)
                return parts;
            scratch.VertexPart.ResizeUninitialized(vertexCount);
            int* vertexPart = scratch.VertexPart.GetUnsafePtr();
            for (int v = 0; v < vertexCount; v++)
                vertexPart[v] = rootPart[UnionFind.FindSized(parent, vertexCount, v)];
            return parts;
        }

        // Step 2 of Label: joins every set that has a vertex at the exact position of a vertex of another set, and
        // returns how many joins it made. Load factor at most 1/2, linear probing; the table holds one vertex per
        // distinct position outside the largest set. With far (may be null), the far vertices inside the largest set
        // are not looked up while no far vertex is outside it.
        static int JoinSharedPositions(float3* positions, int vertexCount, int* parent, int largest, int outside,
            byte* far, ref IslandScratch scratch)
        {
            // Which vertices are in the largest set, fixed before any join moves roots.
            scratch.VertexPart.ResizeUninitialized(vertexCount);
            int* inLargest = scratch.VertexPart.GetUnsafePtr();
            for (int v = 0; v < vertexCount; v++)
                inLargest[v] = UnionFind.FindSized(parent, vertexCount, v) == largest ? 1 : 0;

            int capacity = ExactPositionTable.Capacity(outside);
            int mask = capacity - 1;
            scratch.Table.ResizeUninitialized(capacity);
            int* table = scratch.Table.GetUnsafePtr();
            UnsafeUtility.MemSet(table, 0xFF, (long)capacity * sizeof(int));
            int joins = 0, farOutside = 0;
            for (int v = 0; v < vertexCount; v++)
            {
                if (inLargest[v] != 0)
                    continue;
                if (far != null)
                    farOutside += far[v];
                int same = ExactPositionTable.Find(table, mask, positions, positions[v], out int slot);
                if (same < 0)
                    table[slot] = v;
                else if (UnionFind.UnionBySize(parent, vertexCount, same, v))
                    joins++;
            }
            for (int v = 0; v < vertexCount; v++)
            {
                if (inLargest[v] == 0 || (far != null && farOutside == 0 && far[v] != 0))
                    continue;
                int same = ExactPositionTable.Find(table, mask, positions, positions[v], out _);
                if (same >= 0 && UnionFind.UnionBySize(parent, vertexCount, same, v))
                    joins++;
            }
            return joins;
        }

        // Relabels the parts that Label left in scratch so that only `keep` remain: the keep - 1 largest by triangle
        // count, and one part holding all the others. Returns the new part count. Linear: a counting pass over the
        // part sizes finds the size threshold instead of sorting.
        public static int MergeSmallest(in MeshBuffers mesh, int parts, int keep, ref IslandScratch scratch)
        {
            if (keep <= 1)
                return 1; // one part: the mesh as it is
            int vertexCount = mesh.VertexCount;
            int triangleCount = mesh.IndexCount / 3;
            int* trianglePart = scratch.TrianglePart.GetUnsafePtr();
            int* vertexPart = scratch.VertexPart.GetUnsafePtr();

            scratch.PartVertexStart.ResizeUninitialized(parts);
            int* size = scratch.PartVertexStart.GetUnsafePtr();
            UnsafeUtility.MemClear(size, (long)parts * sizeof(int));
            for (int t = 0; t < triangleCount; t++)
                size[trianglePart[t]]++;

            // histogram[s]: parts of s triangles. Walking down from the largest size finds the threshold: every part
            // larger than it stays, and of the parts exactly at it the first `atThreshold` (in part order) too.
            scratch.PartIndexCursor.ResizeUninitialized(math.max(parts, triangleCount + 1));
            int* histogram = scratch.PartIndexCursor.GetUnsafePtr();
            UnsafeUtility.MemClear(histogram, (long)(triangleCount + 1) * sizeof(int));
            for (int p = 0; p < parts; p++)
                histogram[size[p]]++;
            int wanted = keep - 1, above = 0, threshold = triangleCount;
            while (threshold > 0 && above + histogram[threshold] < wanted)
                above += histogram[threshold--];
            int atThreshold = wanted - above;

            // New numbers in part order, so the parts stay numbered by their first triangle; the merged part takes
            // the place of its first member.
            int* newPart = histogram;
            int next = 0, mergedPart = -1;
            for (int p = 0; p < parts; p++)
            {
                bool stays = size[p] > threshold || (size[p] == threshold && atThreshold-- > 0);
                if (stays)
                    newPart[p] = next++;
                else
                {
                    if (mergedPart < 0)
                        mergedPart = next++;
                    newPart[p] = mergedPart;
                }
            }
            for (int t = 0; t < triangleCount; t++)
                trianglePart[t] = newPart[trianglePart[t]];
            for (int v = 0; v < vertexCount; v++)
                if (vertexPart[v] >= 0)
                    vertexPart[v] = newPart[vertexPart[v]];
            return next;
        }
    }
}
