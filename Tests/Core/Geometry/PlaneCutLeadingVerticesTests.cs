// A cut numbers each side's vertices in the order its triangles first use them, submesh by submesh, and records
// how many of them the submeshes before the interior one use (CutScratch.LeadingVertexCounts): the planar-region
// merge takes that count instead of reading those submeshes' indices, so it must be exactly one more than their
// highest index, and the caps' triangles (old and new) must use only the vertices after them.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    public class PlaneCutLeadingVerticesTests
    {
        static MeshBuffers Shape(string name)
        {
            switch (name)
            {
                case "icosphere": return IcosphereShape.Create(1f, 3, Allocator.Persistent);
                case "two-submesh box": return BoxShape.CreateWithAlternatingSubMeshes(new float3(1f, 2f, 0.5f), Allocator.Persistent);
                default: return TestMeshes.Load(name, Allocator.Persistent);
            }
        }

        static void CheckSide(in MeshBuffers side, int leading, string what)
        {
            int interior = side.SubMeshCount - 1;
            int highestBefore = -1, lowestInterior = int.MaxValue;
            for (int sm = 0; sm < side.SubMeshCount; sm++)
            {
                SubMeshRange r = side.SubMeshes[sm];
                for (int j = r.IndexStart; j < r.IndexStart + r.IndexCount; j++)
                {
                    if (sm < interior)
                        highestBefore = math.max(highestBefore, side.Indices[j]);
                    else
                        lowestInterior = math.min(lowestInterior, side.Indices[j]);
                }
            }
            Assert.That(leading, Is.EqualTo(highestBefore + 1), what + ": the count is one more than the surface's highest index");
            Assert.That(side.SubMeshes[interior].IndexCount, Is.GreaterThan(0), what + ": the side has caps");
            Assert.That(lowestInterior, Is.GreaterThanOrEqualTo(leading), what + ": the caps use only the vertices after the surface's");
        }

        // A piece with caps of its own (the first cut's, appended as the last submesh) cut again by planes of several
        // directions and offsets: both sides, the old cap crossed or not.
        [Test]
        public void SecondCut_RecordsTheSurfaceVertexCount_OfBothSides(
            [Values("icosphere", "two-submesh box", "spot.obj")] string shape,
            [Values(0, 1, 2, 3)] int direction, [Values(-0.2f, 0f, 0.25f)] float offset)
        {
            var mesh = Shape(shape);
            var scratch = new CutScratch(Allocator.Persistent);
            try
            {
                Aabb bounds = MeshStats.Bounds(mesh);
                var first = CutPlane.FromPointNormal(bounds.Center, math.normalize(new float3(0.3f, 1f, 0.2f)));
                using (var once = CutOutcome.Run(mesh, first, CutOptions.Default, ref scratch))
                {
                    Assert.That(once.Result.Status, Is.EqualTo(CutStatus.Cut), "first cut");
                    var normals = new[]
                    {
                        new float3(1f, 0f, 0f), new float3(0.2f, 1f, -0.4f), new float3(0.7f, -0.3f, 0.6f), new float3(0f, 0.1f, 1f),
                    };
                    float3 normal = math.normalize(normals[direction]);
                    Aabb pieceBounds = MeshStats.Bounds(once.Positive);
                    float3 through = pieceBounds.Center + offset * (pieceBounds.Max - pieceBounds.Min);
                    var options = CutOptions.Default;
                    options.InteriorSubMesh = once.Positive.SubMeshCount - 1;
                    using (var twice = CutOutcome.Run(once.Positive, CutPlane.FromPointNormal(through, normal), options, ref scratch))
                    {
                        Assume.That(twice.Result.Status, Is.EqualTo(CutStatus.Cut), "the plane crosses the piece");
                        CheckSide(twice.Positive, scratch.LeadingVertexCounts[0], shape + ", positive side");
                        CheckSide(twice.Negative, scratch.LeadingVertexCounts[1], shape + ", negative side");
                    }
                }
            }
            finally
            {
                scratch.Dispose();
                mesh.Dispose();
            }
        }
    }
}
