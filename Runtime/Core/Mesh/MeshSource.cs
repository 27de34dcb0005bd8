// A read-only view of one mesh's buffers, whether it lives in MeshBuffers or inside a MeshBatch.
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Pointers to and lengths of one mesh's streams, so a kernel reads a piece of a <see cref="MeshBatch"/> in
    /// place instead of copying it out first. Valid only while the buffers it was taken from are alive and
    /// unresized; never written through.
    /// </summary>
    internal unsafe struct MeshSource
    {
        public VertexLayout Layout;
        public float3* Positions;
        public float* Attributes;
        public int* Indices;
        public SubMeshRange* SubMeshes;
        public int VertexCount;
        public int AttributeCount;
        public int IndexCount;
        public int SubMeshCount;

        /// <summary>The whole of <paramref name="mesh"/>, which must be created.</summary>
        public static MeshSource From(in MeshBuffers mesh)
        {
            return new MeshSource
            {
                Layout = mesh.Layout,
                Positions = mesh.Positions.GetUnsafeReadOnlyPtr(),
                Attributes = mesh.Attributes.GetUnsafeReadOnlyPtr(),
                Indices = mesh.Indices.GetUnsafeReadOnlyPtr(),
                SubMeshes = mesh.SubMeshes.GetUnsafeReadOnlyPtr(),
                VertexCount = mesh.Positions.Length,
                AttributeCount = mesh.Attributes.Length,
                IndexCount = mesh.Indices.Length,
                SubMeshCount = mesh.SubMeshes.Length,
            };
        }

        /// <summary>Mesh <paramref name="index"/> of <paramref name="batch"/>, in place.</summary>
        public static MeshSource From(in MeshBatch batch, int index)
        {
            MeshBatchEntry e = batch.Entries[index];
            int stride = batch.Layout.Stride;
            return new MeshSource
            {
                Layout = batch.Layout,
                Positions = batch.Positions.GetUnsafeReadOnlyPtr() + e.VertexStart,
                Attributes = batch.Attributes.GetUnsafeReadOnlyPtr() + (long)e.VertexStart * stride,
                Indices = batch.Indices.GetUnsafeReadOnlyPtr() + e.IndexStart,
                SubMeshes = batch.SubMeshes.GetUnsafeReadOnlyPtr() + e.SubMeshStart,
                VertexCount = e.VertexCount,
                AttributeCount = e.VertexCount * stride,
                IndexCount = e.IndexCount,
                SubMeshCount = e.SubMeshCount,
            };
        }
    }
}
