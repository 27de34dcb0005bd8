// Copies each labelled part of a mesh into its own entry of a MeshBatch, for IslandSplitter.
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// The output step of <see cref="IslandSplitter"/> (see its contract for the order and content of the parts):
    /// appends the parts that <see cref="IslandLabeler"/> left in <see cref="IslandScratch"/> to a batch.
    /// </summary>
    internal static unsafe class IslandWriter
    {
        public static void WriteParts(in MeshBuffers mesh, int parts, ref MeshBatch output, ref IslandScratch scratch, int extraSubMeshes)
        {
            int vertexCount = mesh.VertexCount;
            int subMeshCount = mesh.SubMeshCount;
            int stride = mesh.Layout.Stride;
            float3* positions = mesh.Positions.GetUnsafeReadOnlyPtr();
            float* attributes = stride > 0 ? mesh.Attributes.GetUnsafeReadOnlyPtr() : null;
            int* indices = mesh.Indices.GetUnsafeReadOnlyPtr();
            SubMeshRange* subMeshes = mesh.SubMeshes.GetUnsafeReadOnlyPtr();
            int* vertexPart = scratch.VertexPart.GetUnsafePtr();
            int* trianglePart = scratch.TrianglePart.GetUnsafePtr();

            // Vertices: keep the used ones, numbered within their part in input order.
            scratch.VertexRemap.ResizeUninitialized(vertexCount);
            int* remap = scratch.VertexRemap.GetUnsafePtr();
            UnsafeUtility.MemSet(remap, 0xFF, (long)vertexCount * sizeof(int));
            int indexCount = mesh.IndexCount;
            for (int i = 0; i < indexCount; i++)
                remap[indices[i]] = 0;
            scratch.PartVertexStart.ResizeUninitialized(parts + 1);
            int* vertexStart = scratch.PartVertexStart.GetUnsafePtr();
            UnsafeUtility.MemClear(vertexStart, (long)(parts + 1) * sizeof(int));
            for (int v = 0; v < vertexCount; v++)
                if (remap[v] == 0)
                    remap[v] = vertexStart[vertexPart[v]]++;

            // Indices: count per part and submesh.
            int cells = parts * subMeshCount;
            scratch.PartIndexCursor.ResizeUninitialized(cells);
            int* cursor = scratch.PartIndexCursor.GetUnsafePtr();
            UnsafeUtility.MemClear(cursor, (long)cells * sizeof(int));
            for (int s = 0; s < subMeshCount; s++)
            {
                int first = subMeshes[s].IndexStart / 3, end = first + subMeshes[s].IndexCount / 3;
                for (int t = first; t < end; t++)
                    cursor[trianglePart[t] * subMeshCount + s] += 3;
            }

            // Entries and submesh ranges; counts become starts (vertices relative to the first part's first vertex,
            // index cursors absolute in the batch).
            int vertexBase = output.Positions.Length;
            int indexBase = output.Indices.Length;
            int subMeshBase = output.SubMeshes.Length;
            int entryBase = output.Entries.Length;
            int partSubMeshes = subMeshCount + extraSubMeshes;
            output.Entries.ResizeUninitialized(entryBase + parts);
            output.SubMeshes.ResizeUninitialized(subMeshBase + parts * partSubMeshes);
            MeshBatchEntry* entries = output.Entries.GetUnsafePtr() + entryBase;
            SubMeshRange* ranges = output.SubMeshes.GetUnsafePtr() + subMeshBase;
            int vertexRun = 0, indexRun = 0;
            for (int p = 0; p < parts; p++)
            {
                int partVertices = vertexStart[p];
                vertexStart[p] = vertexRun;
                int partIndexStart = indexRun;
                for (int s = 0; s < subMeshCount; s++)
                {
                    int count = cursor[p * subMeshCount + s];
                    ranges[p * partSubMeshes + s] = new SubMeshRange(indexRun - partIndexStart, count);
                    cursor[p * subMeshCount + s] = indexBase + indexRun;
                    indexRun += count;
                }
                for (int s = subMeshCount; s < partSubMeshes; s++)
                    ranges[p * partSubMeshes + s] = new SubMeshRange(indexRun - partIndexStart, 0);
                entries[p] = new MeshBatchEntry
                {
                    VertexStart = vertexBase + vertexRun,
                    VertexCount = partVertices,
                    IndexStart = indexBase + partIndexStart,
                    IndexCount = indexRun - partIndexStart,
                    SubMeshStart = subMeshBase + p * partSubMeshes,
                    SubMeshCount = partSubMeshes,
                };
                vertexRun += partVertices;
            }

            // Vertex data.
            output.Positions.ResizeUninitialized(vertexBase + vertexRun);
            output.Attributes.ResizeUninitialized((vertexBase + vertexRun) * stride);
            float3* outPositions = output.Positions.GetUnsafePtr() + vertexBase;
            float* outAttributes = stride > 0 ? output.Attributes.GetUnsafePtr() + (long)vertexBase * stride : null;
            for (int v = 0; v < vertexCount; v++)
            {
                int local = remap[v];
                if (local < 0)
                    continue;
                int at = vertexStart[vertexPart[v]] + local;
                outPositions[at] = positions[v];
                float* from = attributes + (long)v * stride;
                float* to = outAttributes + (long)at * stride;
                for (int k = 0; k < stride; k++)
                    to[k] = from[k];
            }

            // Index data, submesh by submesh, triangles in input order.
            output.Indices.ResizeUninitialized(indexBase + indexRun);
            int* outIndices = output.Indices.GetUnsafePtr();
            for (int s = 0; s < subMeshCount; s++)
            {
                int first = subMeshes[s].IndexStart / 3, end = first + subMeshes[s].IndexCount / 3;
                for (int t = first; t < end; t++)
                {
                    int cell = trianglePart[t] * subMeshCount + s;
                    int* dst = outIndices + cursor[cell];
                    dst[0] = remap[indices[3 * t]];
                    dst[1] = remap[indices[3 * t + 1]];
                    dst[2] = remap[indices[3 * t + 2]];
                    cursor[cell] += 3;
                }
            }
        }
    }
}
