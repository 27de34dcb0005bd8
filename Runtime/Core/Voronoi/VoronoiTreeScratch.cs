// Working memory of VoronoiTree.Build: the cells' bounds and the polytope being clipped.
using System;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>Buffers <see cref="VoronoiTree.Build"/> works in; they grow, never shrink, so a pooled operation
    /// allocates them once.</summary>
    internal struct VoronoiTreeScratch : IDisposable
    {
        /// <summary>Per cell: the bounds of its polytope.</summary>
        public NativeList<Aabb> CellBox;
        /// <summary>The other sites of the cell being bounded, as (squared distance bits, index), nearest first.</summary>
        public NativeList<ulong> Order;
        /// <summary>The polytope: its faces' corners in order, and per face its first corner and corner count; the
        /// clip writes the next polytope into the New lists.</summary>
        public NativeList<float3> Points;
        public NativeList<int2> Faces;
        public NativeList<float3> NewPoints;
        public NativeList<int2> NewFaces;
        /// <summary>The points where the clipping plane crosses the polytope's edges, and their angles around their
        /// centre.</summary>
        public NativeList<float3> Section;
        public NativeList<float> Angles;

        public VoronoiTreeScratch(AllocatorManager.AllocatorHandle allocator)
        {
            CellBox = new NativeList<Aabb>(64, allocator);
            Order = new NativeList<ulong>(64, allocator);
            Points = new NativeList<float3>(128, allocator);
            Faces = new NativeList<int2>(32, allocator);
            NewPoints = new NativeList<float3>(128, allocator);
            NewFaces = new NativeList<int2>(32, allocator);
            Section = new NativeList<float3>(32, allocator);
            Angles = new NativeList<float>(32, allocator);
        }

        public bool IsCreated => CellBox.IsCreated;

        public void Dispose()
        {
            CellBox.Dispose();
            Order.Dispose();
            Points.Dispose();
            Faces.Dispose();
            NewPoints.Dispose();
            NewFaces.Dispose();
            Section.Dispose();
            Angles.Dispose();
        }
    }
}
