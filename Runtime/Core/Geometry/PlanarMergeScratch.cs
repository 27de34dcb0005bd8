// Working memory of PlanarRegionMerger: regions, their boundaries and the re-triangulated polygons.
using System;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>Buffers reused by <see cref="PlanarRegionMerger"/>; they grow, never shrink.</summary>
    internal struct PlanarMergeScratch : IDisposable
    {
        public CapScratch Cap;
        // Per piece vertex: union-find parent, visit stamp, local boundary id, output remap.
        public NativeList<int> Parent;
        public NativeList<int> Stamp;
        public NativeList<int> Local;
        public NativeList<int> Remap;
        // Per piece vertex: boundary successor and predecessor, region (-1 if not on a boundary), position id,
        // flags (1: used by two submeshes, 2: dropped from its boundary). Parent, Stamp, RegionOf, Flags and
        // SubMeshOf hold for the vertices from SearchFirst on only (the searched submesh's, see PlanarRegionFinder).
        public NativeList<int> Next;
        public NativeList<int> Prev;
        public NativeList<int> RegionOf;
        public NativeList<int> PositionId;
        public NativeList<byte> Flags;
        // Per position id: how many vertices have it, and the first two.
        public NativeList<int> PositionCount;
        public NativeList<int2> PositionHolders;
        // Per position id: 1 where a new edge ends; per piece vertex: the mark of its position.
        public NativeList<byte> PositionMark;
        public NativeList<byte> VertexMark;
        // The piece's vertices before SearchFirst that have the position of a searched vertex (a position id).
        public NativeList<int> SharedBefore;
        // A bit filter of the searched vertices' x coordinates (PlanarSharedRuns.ComputePositionIds).
        public NativeList<ulong> PositionFilter;
        public PositionMap PositionIds;
        public int SearchFirst;
        public NativeList<PlanarRegion> Regions;
        // Regions found clean by their counts, checked only when they may share a point with another region.
        public NativeList<int> Deferred;
        // The piece's triangles grouped by region; the submesh of each vertex (-1: unused).
        public NativeList<int> Order;
        public NativeList<int> SubMeshOf;
        // Directed edge keys of one region, sorted to pair them.
        public NativeList<ulong> EdgeKeys;
        // The region's boundary vertices (piece indices) and their projection into its plane.
        public NativeList<int> Boundary;
        // The distinct vertices of the region being checked (piece indices), each once.
        public NativeList<int> RegionVertices;
        // The boundary points a re-triangulation keeps; local id = position in this list.
        public NativeList<int> Kept;
        public NativeList<float2> Points2;
        public NativeList<float3> Positions;
        public NativeList<int3> Triangles;
        // The piece's new index buffer (piece vertex indices) after its KeptIndexCount leading indices, which stay as
        // they are (the submeshes before the searched one, when it is the last; else 0), and the index count of each
        // submesh.
        public NativeList<int> NewIndices;
        public int KeptIndexCount;
        public NativeList<int> SubMeshCounts;
        // Edges that did not exist before (piece vertex pairs), and per kept boundary point whether its edge
        // spans dropped points.
        public NativeList<int2> CheckEdges;
        public NativeList<byte> Skips;
        // Per local id of a strip's boundary point: the local id its boundary edge runs to (-1: none yet).
        public NativeList<int> StripTo;
        // The region being checked, by local id (s.Local, its order in RegionVertices): where its half-edges start,
        // the half-edges (a neighbour's local id, + 1 for an edge out to it, negated for one in from it), and the
        // last vertex that found each vertex its neighbour by an edge in or out (PlanarRegionAnalyser).
        public NativeList<int> HalfEdgeStart;
        public NativeList<int> HalfEdges;
        public NativeList<int> MarkIn;
        public NativeList<int> MarkOut;

        public PlanarMergeScratch(AllocatorManager.AllocatorHandle allocator)
        {
            Cap = new CapScratch(allocator);
            Cap.BestFirstEars = true;
            SearchFirst = 0;
            KeptIndexCount = 0;
            Parent = new NativeList<int>(64, allocator);
            Stamp = new NativeList<int>(64, allocator);
            Local = new NativeList<int>(64, allocator);
            Remap = new NativeList<int>(64, allocator);
            Next = new NativeList<int>(64, allocator);
            Prev = new NativeList<int>(64, allocator);
            RegionOf = new NativeList<int>(64, allocator);
            PositionId = new NativeList<int>(64, allocator);
            Flags = new NativeList<byte>(64, allocator);
            PositionCount = new NativeList<int>(64, allocator);
            PositionHolders = new NativeList<int2>(64, allocator);
            PositionMark = new NativeList<byte>(64, allocator);
            VertexMark = new NativeList<byte>(64, allocator);
            SharedBefore = new NativeList<int>(64, allocator);
            PositionFilter = new NativeList<ulong>(16, allocator);
            PositionIds = new PositionMap(64, allocator);
            Regions = new NativeList<PlanarRegion>(16, allocator);
            Deferred = new NativeList<int>(16, allocator);
            Order = new NativeList<int>(64, allocator);
            SubMeshOf = new NativeList<int>(64, allocator);
            EdgeKeys = new NativeList<ulong>(64, allocator);
            Boundary = new NativeList<int>(64, allocator);
            RegionVertices = new NativeList<int>(64, allocator);
            Kept = new NativeList<int>(64, allocator);
            Points2 = new NativeList<float2>(64, allocator);
            Positions = new NativeList<float3>(64, allocator);
            Triangles = new NativeList<int3>(64, allocator);
            NewIndices = new NativeList<int>(64, allocator);
            SubMeshCounts = new NativeList<int>(8, allocator);
            CheckEdges = new NativeList<int2>(64, allocator);
            Skips = new NativeList<byte>(64, allocator);
            StripTo = new NativeList<int>(64, allocator);
            HalfEdgeStart = new NativeList<int>(64, allocator);
            HalfEdges = new NativeList<int>(64, allocator);
            MarkIn = new NativeList<int>(64, allocator);
            MarkOut = new NativeList<int>(64, allocator);
        }

        public bool IsCreated => Parent.IsCreated;

        public void Dispose()
        {
            Cap.Dispose();
            Parent.Dispose();
            Stamp.Dispose();
            Local.Dispose();
            Remap.Dispose();
            Next.Dispose();
            Prev.Dispose();
            RegionOf.Dispose();
            PositionId.Dispose();
            Flags.Dispose();
            PositionCount.Dispose();
            PositionHolders.Dispose();
            PositionMark.Dispose();
            VertexMark.Dispose();
            SharedBefore.Dispose();
            PositionFilter.Dispose();
            PositionIds.Dispose();
            Regions.Dispose();
            Deferred.Dispose();
            Order.Dispose();
            SubMeshOf.Dispose();
            EdgeKeys.Dispose();
            Boundary.Dispose();
            RegionVertices.Dispose();
            Kept.Dispose();
            Points2.Dispose();
            Positions.Dispose();
            Triangles.Dispose();
            NewIndices.Dispose();
            SubMeshCounts.Dispose();
            CheckEdges.Dispose();
            Skips.Dispose();
            StripTo.Dispose();
            HalfEdgeStart.Dispose();
            HalfEdges.Dispose();
            MarkIn.Dispose();
            MarkOut.Dispose();
        }
    }
}
