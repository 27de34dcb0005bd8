// Labels the connected parts of a Voronoi cell's local result, probing the input vertices far from the cell faces only
// where a part can meet them.
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// <see cref="IslandLabeler.Label(in MeshBuffers, ref IslandScratch)"/>'s parts (the same count, and the same
    /// triangle and vertex parts left in <see cref="IslandScratch"/> for <see cref="IslandSplitter.AppendCounted"/>) of a
    /// mesh the local kernel wrote (<see cref="VoronoiLocalCut"/>), given which of its vertices lie at input positions
    /// far from every cell face (<see cref="VoronoiLocalScratch.FarOutput"/>: all of those, whichever way the kernel
    /// wrote them). Two vertices at one exact position are both far or both not (the same position is as far from the
    /// faces; a point the kernel makes lies on a face within its rounding, far below
    /// <see cref="VoronoiLocalCut.FaceReach"/>), so when no vertex outside the largest set of the union over triangles is
    /// far, the far vertices inside it cannot share a position with one outside and are not looked up: the joins, so
    /// the parts, are the labeller's. A surface without seams and its caps: only the vertices near the faces are looked
    /// up. Lives beside the kernel (the labeller is the plane fracture's).
    /// </summary>
    internal static unsafe class VoronoiPartLabeler
    {
        /// <summary>The parts of <paramref name="mesh"/>, as <see cref="IslandSplitter.CountCutOutput"/> counts them;
        /// <paramref name="far"/>: one byte per vertex, 1 for those at far input positions (all of them).</summary>
        public static int Label(in MeshBuffers mesh, byte* far, ref IslandScratch scratch)
        {
            if (!scratch.IsCreated || mesh.VertexCount == 0 || mesh.IndexCount == 0)
                return 0;
            float3* positions = mesh.Positions.GetUnsafeReadOnlyPtr();
            int* indices = mesh.Indices.GetUnsafeReadOnlyPtr();
            int vertexCount = mesh.VertexCount, triangleCount = mesh.IndexCount / 3;

            scratch.Parent.ResizeUninitialized(vertexCount);
            int* parent = scratch.Parent.GetUnsafePtr();
            UnsafeUtility.MemSet(parent, 0xFF, (long)vertexCount * sizeof(int));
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

        // The labeller's join of the sets that share an exact position (a table of the vertices outside the largest set,
        // probed by those inside it), but for the far vertices inside it while no far vertex is in the table; returns
        // how many joins it made.
        static int JoinSharedPositions(float3* positions, int vertexCount, int* parent, int largest, int outside, byte* far,
            ref IslandScratch scratch)
        {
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
                farOutside += far[v];
                int same = ExactPositionTable.Find(table, mask, positions, positions[v], out int slot);
                if (same < 0)
                    table[slot] = v;
                else if (UnionFind.UnionBySize(parent, vertexCount, same, v))
                    joins++;
            }
            for (int v = 0; v < vertexCount; v++)
            {
                if (inLargest[v] == 0 || (farOutside == 0 && far[v] != 0))
                    continue;
                int same = ExactPositionTable.Find(table, mask, positions, positions[v], out _);
                if (same >= 0 && UnionFind.UnionBySize(parent, vertexCount, same, v))
                    joins++;
            }
            return joins;
        }
    }
}
