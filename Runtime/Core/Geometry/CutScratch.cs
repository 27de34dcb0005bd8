// Working memory of PlaneCut, kept between cuts so the kernel allocates nothing after warm-up.
using System;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Reusable working buffers for <see cref="PlaneCut.Cut"/>. Create one per thread (a job owns its own),
    /// pass it to every cut, dispose it when done. Buffers grow to the largest mesh cut and stay that size.
    /// Not thread-safe.
    /// </summary>
    public struct CutScratch : IDisposable
    {
        // Per input vertex.
        internal NativeList<float> Distance;
        internal NativeList<sbyte> Side;
        internal NativeList<int> RemapPositive;
        internal NativeList<int> RemapNegative;
        internal NativeList<int> VertexCapPoint;
        internal NativeList<int> VertexMidKey;
        internal NativeList<byte> VertexIsMidEndpoint;
        // Per input triangle.
        internal NativeList<byte> TriangleClass;
        internal NativeList<int> Special;
        // Needles lying in the plane, sided by their edge-neighbours: corner positions, edges, votes.
        internal NativeList<int> InPlaneNeedles;
        internal PositionMap NeedleCorners;
        internal EdgeMap NeedleEdges;
        internal NativeList<int2> NeedleVotes;
        // Cut points: one per input edge that crosses the plane.
        internal EdgeMap CutEdges;
        internal NativeList<float3> CutPosition;
        internal NativeList<float> CutAttributes;
        internal NativeList<int> CutCapPoint;
        internal NativeList<int> CutOutPositive;
        internal NativeList<int> CutOutNegative;
        internal NativeList<int3> StraddleCuts;
        // Four-way split: edges split at their midpoint, by welded endpoint positions.
        internal PositionMap MidEndpoints;
        internal EdgeMap MidEdges;
        internal NativeList<ulong> MidDistanceFilter;
        internal EdgeMap MidOutPositive;
        internal EdgeMap MidOutNegative;
        // Cap.
        internal PositionMap CapPoints;
        internal EdgeMap BoundaryIndex;
        internal NativeList<int3> BoundaryEdges;
        internal NativeList<float3> CapPosition;
        internal NativeList<float2> CapPoint2;
        internal NativeList<int> CapOutPositive;
        internal NativeList<int> CapOutNegative;
        internal NativeList<int3> CapTriangles;
        internal CapScratch Cap;
        // One vertex's attributes while it is built.
        internal NativeList<float> VertexTemp;
        // After a cut that wrote both sides (CutStatus.Cut): per side (positive, negative), how many of its vertices
        // the submeshes before the interior one use. The emission numbers a side's vertices in the order its
        // triangles first use them, submesh by submesh, so those are vertices [0, count) and no earlier submesh uses
        // a later one (PlanarRegionMerger's search needs no pass over their indices to know it).
        internal NativeList<int> LeadingVertexCounts;

        public CutScratch(AllocatorManager.AllocatorHandle allocator)
        {
            Distance = new NativeList<float>(64, allocator);
            Side = new NativeList<sbyte>(64, allocator);
            RemapPositive = new NativeList<int>(64, allocator);
            RemapNegative = new NativeList<int>(64, allocator);
            VertexCapPoint = new NativeList<int>(64, allocator);
            VertexMidKey = new NativeList<int>(64, allocator);
            VertexIsMidEndpoint = new NativeList<byte>(64, allocator);
            TriangleClass = new NativeList<byte>(64, allocator);
            Special = new NativeList<int>(64, allocator);
            InPlaneNeedles = new NativeList<int>(4, allocator);
            NeedleCorners = new PositionMap(4, allocator);
            NeedleEdges = new EdgeMap(4, allocator);
            NeedleVotes = new NativeList<int2>(4, allocator);
            CutEdges = new EdgeMap(64, allocator);
            CutPosition = new NativeList<float3>(64, allocator);
            CutAttributes = new NativeList<float>(64, allocator);
            CutCapPoint = new NativeList<int>(64, allocator);
            CutOutPositive = new NativeList<int>(64, allocator);
            CutOutNegative = new NativeList<int>(64, allocator);
            StraddleCuts = new NativeList<int3>(64, allocator);
            MidEndpoints = new PositionMap(64, allocator);
            MidEdges = new EdgeMap(64, allocator);
            MidDistanceFilter = new NativeList<ulong>(16, allocator);
            MidOutPositive = new EdgeMap(64, allocator);
            MidOutNegative = new EdgeMap(64, allocator);
            CapPoints = new PositionMap(64, allocator);
            BoundaryIndex = new EdgeMap(64, allocator);
            BoundaryEdges = new NativeList<int3>(64, allocator);
            CapPosition = new NativeList<float3>(64, allocator);
            CapPoint2 = new NativeList<float2>(64, allocator);
            CapOutPositive = new NativeList<int>(64, allocator);
            CapOutNegative = new NativeList<int>(64, allocator);
            CapTriangles = new NativeList<int3>(64, allocator);
            Cap = new CapScratch(allocator);
            VertexTemp = new NativeList<float>(16, allocator);
            LeadingVertexCounts = new NativeList<int>(2, allocator);
            LeadingVertexCounts.Resize(2, NativeArrayOptions.ClearMemory);
        }

        public bool IsCreated => Distance.IsCreated;

        public void Dispose()
        {
            if (!IsCreated)
                return;
            Distance.Dispose();
            Side.Dispose();
            RemapPositive.Dispose();
            RemapNegative.Dispose();
            VertexCapPoint.Dispose();
            VertexMidKey.Dispose();
            VertexIsMidEndpoint.Dispose();
            TriangleClass.Dispose();
            Special.Dispose();
            InPlaneNeedles.Dispose();
            NeedleCorners.Dispose();
            NeedleEdges.Dispose();
            NeedleVotes.Dispose();
            CutEdges.Dispose();
            CutPosition.Dispose();
            CutAttributes.Dispose();
            CutCapPoint.Dispose();
            CutOutPositive.Dispose();
            CutOutNegative.Dispose();
            StraddleCuts.Dispose();
            MidEndpoints.Dispose();
            MidEdges.Dispose();
            MidDistanceFilter.Dispose();
            MidOutPositive.Dispose();
            MidOutNegative.Dispose();
            CapPoints.Dispose();
            BoundaryIndex.Dispose();
            BoundaryEdges.Dispose();
            CapPosition.Dispose();
            CapPoint2.Dispose();
            CapOutPositive.Dispose();
            CapOutNegative.Dispose();
            CapTriangles.Dispose();
            Cap.Dispose();
            VertexTemp.Dispose();
            LeadingVertexCounts.Dispose();
        }
    }
}
