// The planar merge's region checks on hand-made regions of one flat submesh: a fan around one interior point is a
// region with its four corners as the boundary, in the winding's order; an edge used twice the same way, an edge of
// three triangles, or a closed sheet (every edge once each way, no boundary) is no region the merge may take.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    public class PlanarRegionCheckTests
    {
        // A unit square in z = 0 (corners 0 to 3 counter-clockwise seen from +z), its centre 4, and one more point 5
        // off the square, in the same plane.
        static readonly float3[] k_Points =
        {
            new float3(0f, 0f, 0f), new float3(1f, 0f, 0f), new float3(1f, 1f, 0f), new float3(0f, 1f, 0f),
            new float3(0.5f, 0.5f, 0f), new float3(0.5f, -1f, 0f),
        };

        static readonly int[] k_Fan = { 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4 };

        // The regions the merge's search finds in a mesh of the points and triangles given (one submesh).
        static void Find(int[] triangles, out NativeList<PlanarRegion> regions, out int[] boundary, out int[] next,
            out int valid)
        {
            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, k_Points.Length, triangles.Length, 1, Allocator.Persistent);
            var batch = new MeshBatch(VertexLayout.PositionsOnly, k_Points.Length, triangles.Length, Allocator.Persistent);
            var s = new PlanarMergeScratch(Allocator.Persistent);
            try
            {
                foreach (float3 q in k_Points)
                    mesh.Positions.Add(q);
                foreach (int i in triangles)
                    mesh.Indices.Add(i);
                mesh.SubMeshes.Add(new SubMeshRange(0, triangles.Length));
                Assert.That(batch.Add(mesh), Is.EqualTo(0));
                valid = PlanarRegionFinder.FindRegions(batch, batch.Entries[0], -1, false, ref s);
                regions = new NativeList<PlanarRegion>(s.Regions.Length, Allocator.Persistent);
                for (int r = 0; r < s.Regions.Length; r++)
                    regions.Add(s.Regions[r]);
                boundary = s.Boundary.AsArray().ToArray();
                next = new int[k_Points.Length];
                for (int v = 0; v < k_Points.Length; v++)
                    next[v] = s.Next[v];
            }
            finally
            {
                s.Dispose();
                batch.Dispose();
                mesh.Dispose();
            }
        }

        [Test]
        public void Fan_IsARegion_WithItsCornersAsTheBoundary_InWindingOrder()
        {
            Find(k_Fan, out var regions, out int[] boundary, out int[] next, out int valid);
            try
            {
                Assert.That(valid, Is.EqualTo(1));
                Assert.That(regions.Length, Is.EqualTo(1));
                PlanarRegion region = regions[0];
                Assert.That(region.Valid, Is.True);
                Assert.That(region.BoundaryCount, Is.EqualTo(4));
                Assert.That(region.InteriorCount, Is.EqualTo(1));
                Assert.That(region.InteriorVertex, Is.EqualTo(4));
                // The boundary edges' from-points in the order of their edge keys (lower vertex, then higher, then
                // direction), the first of them the region's origin.
                Assert.That(boundary, Is.EqualTo(new[] { 0, 3, 1, 2 }));
                Assert.That(new[] { next[0], next[1], next[2], next[3] }, Is.EqualTo(new[] { 1, 2, 3, 0 }));
            }
            finally
            {
                regions.Dispose();
            }
        }

        [TestCase(new[] { 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4, 0, 1, 4 }, TestName = "EdgeUsedTwiceTheSameWay_IsNoRegion")]
        [TestCase(new[] { 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4, 1, 0, 5, 0, 1, 5 }, TestName = "EdgeOfThreeTriangles_IsNoRegion")]
        [TestCase(new[] { 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4, 0, 4, 1, 1, 4, 2, 2, 4, 3, 3, 4, 0 }, TestName = "ClosedSheet_IsNoRegion")]
        public void BrokenRegion_IsNotTaken(int[] triangles)
        {
            Find(triangles, out var regions, out _, out _, out int valid);
            try
            {
                Assert.That(valid, Is.EqualTo(0));
                Assert.That(regions.Length, Is.EqualTo(1), "one connected group");
                Assert.That(regions[0].Valid, Is.False);
                Assert.That(regions[0].BoundaryCount, Is.EqualTo(0));
            }
            finally
            {
                regions.Dispose();
            }
        }
    }
}
