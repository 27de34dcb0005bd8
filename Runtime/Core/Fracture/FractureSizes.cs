// The buffer lengths of a fracture's final slots, so the gathered result is allocated once at its final size.
using Unity.Collections;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Per final slot, <see cref="Stride"/> ints: positions, attributes, indices, submeshes and meshes. Written
    /// by each slot's <see cref="FractureMassJob"/>, summed by the first <see cref="FractureAppendJob"/> to
    /// reserve the result, so gathering copies each piece once and never regrows a buffer.
    /// </summary>
    internal static class FractureSizes
    {
        public const int Stride = 5;

        public static void Record(NativeArray<int> sizes, int slot, in MeshBatch batch)
        {
            int at = slot * Stride;
            sizes[at] = batch.Positions.Length;
            sizes[at + 1] = batch.Attributes.Length;
            sizes[at + 2] = batch.Indices.Length;
            sizes[at + 3] = batch.SubMeshes.Length;
            sizes[at + 4] = batch.Entries.Length;
        }

        /// <summary>Empties <paramref name="result"/> and gives each of its buffers at least the summed length of
        /// the first <paramref name="slots"/> slots as capacity.</summary>
        public static void Reserve(NativeArray<int> sizes, int slots, ref MeshBatch meshes, ref NativeList<FracturePiece> pieces,
            VertexLayout layout)
        {
            long positions = 0, attributes = 0, indices = 0, subMeshes = 0, entries = 0;
            for (int s = 0; s < slots; s++)
            {
                int at = s * Stride;
                positions += sizes[at];
                attributes += sizes[at + 1];
                indices += sizes[at + 2];
                subMeshes += sizes[at + 3];
                entries += sizes[at + 4];
            }
            meshes.Clear(layout);
            pieces.Clear();
            Grow(ref meshes.Positions, positions);
            Grow(ref meshes.Attributes, attributes);
            Grow(ref meshes.Indices, indices);
            Grow(ref meshes.SubMeshes, subMeshes);
            Grow(ref meshes.Entries, entries);
            Grow(ref pieces, entries);
        }

        static void Grow<T>(ref NativeList<T> list, long length) where T : unmanaged
        {
            if (list.Capacity < length)
                list.Capacity = (int)length;
        }
    }
}
