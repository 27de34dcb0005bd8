// Working memory of VoronoiSnap: the vertices in projected order, their groups and the triangles' position triples.
using System;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>Buffers <see cref="VoronoiSnap"/> works in; they grow, never shrink.</summary>
    internal struct VoronoiSnapScratch : IDisposable
    {
        /// <summary>Per vertex: its position's projection (sortable bits) and its index, sorted.</summary>
        public NativeList<ulong> Keys;
        /// <summary>Union-find over the sorted order.</summary>
        public NativeList<int> Parent;
        /// <summary>Per vertex: its new position, and its group (the root's place in the sorted order), then its new
        /// index once unused vertices go (-1 for those).</summary>
        public NativeList<float3> Snapped;
        public NativeList<int> GroupOf;
        /// <summary>Per triangle: 1 when it is dropped; and its groups in canonical rotation with (index, winding).</summary>
        public NativeList<byte> Drop;
        public NativeList<int4> Faces;

        public VoronoiSnapScratch(AllocatorManager.AllocatorHandle allocator)
        {
            Keys = new NativeList<ulong>(64, allocator);
            Parent = new NativeList<int>(64, allocator);
            Snapped = new NativeList<float3>(64, allocator);
            GroupOf = new NativeList<int>(64, allocator);
            Drop = new NativeList<byte>(64, allocator);
            Faces = new NativeList<int4>(64, allocator);
        }

        public bool IsCreated => Keys.IsCreated;

        public void Dispose()
        {
            Keys.Dispose();
            Parent.Dispose();
            Snapped.Dispose();
            GroupOf.Dispose();
            Drop.Dispose();
            Faces.Dispose();
        }
    }
}
