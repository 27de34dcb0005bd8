// A mesh as flat native buffers: what the cut and fracture kernels read and write.
using System;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// A triangle mesh in the mesh's local space, held in native lists so jobs can read and write it.
    /// <list type="bullet">
    /// <item><see cref="Positions"/>: one float3 per vertex.</item>
    /// <item><see cref="Attributes"/>: <see cref="VertexLayout.Stride"/> floats per vertex (normals, tangents,
    /// colours, UVs), laid out by <see cref="Layout"/>.</item>
    /// <item><see cref="Indices"/>: 32-bit vertex indices, three per triangle (a, b, c) whose outward normal is
    /// cross(b - a, c - a): Unity's clockwise front faces, and the counter-clockwise faces of a Wavefront OBJ,
    /// both give that same formula.</item>
    /// <item><see cref="SubMeshes"/>: contiguous, ordered ranges of <see cref="Indices"/>, one per submesh.</item>
    /// </list>
    /// The owner disposes it. Copying the struct copies the handles, not the data.
    /// </summary>
    public struct MeshBuffers : IDisposable
    {
        public VertexLayout Layout;
        public NativeList<float3> Positions;
        public NativeList<float> Attributes;
        public NativeList<int> Indices;
        public NativeList<SubMeshRange> SubMeshes;

        /// <summary>Allocates empty buffers with room for the given counts (they grow as needed).</summary>
        public MeshBuffers(VertexLayout layout, int vertexCapacity, int indexCapacity, int subMeshCapacity,
            AllocatorManager.AllocatorHandle allocator)
        {
            Layout = layout;
            Positions = new NativeList<float3>(math.max(1, vertexCapacity), allocator);
            Attributes = new NativeList<float>(math.max(1, vertexCapacity * layout.Stride), allocator);
            Indices = new NativeList<int>(math.max(1, indexCapacity), allocator);
            SubMeshes = new NativeList<SubMeshRange>(math.max(1, subMeshCapacity), allocator);
        }

        public bool IsCreated => Positions.IsCreated;
        public int VertexCount => Positions.Length;
        public int IndexCount => Indices.Length;
        public int SubMeshCount => SubMeshes.Length;

        /// <summary>Empties every buffer and sets a new layout; capacity is kept.</summary>
        public void Clear(VertexLayout layout)
        {
            Layout = layout;
            Positions.Clear();
            Attributes.Clear();
            Indices.Clear();
            SubMeshes.Clear();
        }

        /// <summary>Appends a vertex; <paramref name="attributes"/> points at <see cref="VertexLayout.Stride"/> floats
        /// (ignored when the stride is 0). Returns its index.</summary>
        public unsafe int AddVertex(float3 position, float* attributes)
        {
            int index = Positions.Length;
            Positions.Add(position);
            int stride = Layout.Stride;
            if (stride > 0)
            {
                int start = Attributes.Length;
                Attributes.ResizeUninitialized(start + stride);
                UnsafeUtility.MemCpy((float*)Attributes.GetUnsafePtr() + start, attributes, stride * sizeof(float));
            }
            return index;
        }

        /// <summary>Appends a submesh made of the indices added since the previous submesh ended.</summary>
        public void CloseSubMesh()
        {
            int start = 0;
            if (SubMeshes.Length > 0)
            {
                var last = SubMeshes[SubMeshes.Length - 1];
                start = last.IndexStart + last.IndexCount;
            }
            SubMeshes.Add(new SubMeshRange(start, Indices.Length - start));
        }

        public void Dispose()
        {
            if (Positions.IsCreated) Positions.Dispose();
            if (Attributes.IsCreated) Attributes.Dispose();
            if (Indices.IsCreated) Indices.Dispose();
            if (SubMeshes.IsCreated) SubMeshes.Dispose();
        }
    }
}
