// The piece budget holds for Voronoi fractures whatever the input's parts and the cells' islands.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Voronoi
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class VoronoiBudgetTests
    {
        // `count` disjoint closed tetrahedra on a grid (a soup of parts), each outward-wound with its own four vertices.
        static MeshBuffers Tetrahedra(int count)
        {
            var positions = new float3[4 * count];
            var indices = new int[12 * count];
            int side = (int)math.ceil(math.pow(count, 1f / 3f));
            for (int t = 0; t < count; t++)
            {
                var o = new float3(t % side, (t / side) % side, t / (side * side)) * 2f;
                positions[4 * t] = o;
                positions[4 * t + 1] = o + new float3(1f, 0f, 0f);
                positions[4 * t + 2] = o + new float3(0f, 1f, 0f);
                positions[4 * t + 3] = o + new float3(0f, 0f, 1f);
                int[] faces = { 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3 };
                for (int k = 0; k < 12; k++)
                    indices[12 * t + k] = 4 * t + faces[k];
            }
            return ArrayMesh.Create(positions, indices, Allocator.Persistent);
        }

        static void AssertBudgetAndVolume(in MeshBuffers mesh, in FractureSettings settings, in FractureResult result,
            string context)
        {
            Assert.That(result.Status, Is.EqualTo(CutStatus.Valid), context);
            Assert.That(result.Count, Is.LessThanOrEqualTo(settings.MaxPieces), context + ": the budget");
            double sum = 0;
            for (int i = 0; i < result.Count; i++)
                sum += result.Pieces[i].Mass.Volume;
            double volume = MeshStats.SignedVolume(mesh);
            Assert.That(sum, Is.EqualTo(volume).Within(1e-5 * volume), context + ": volume kept");
        }

        [Test]
        public void SoupOfTetrahedra_NeverMorePiecesThanTheBudget([Values(16, 64, 256)] int cells)
        {
            var soup = Tetrahedra(1000);
            var settings = VoronoiInvariants.SettingsFor(soup, cells, 1u, 0.5f);
            settings.MaxPieces = 256;
            var result = RealtimeDestruction.Core.Fracture.Run(soup, settings, Allocator.Persistent);
            try
            {
                AssertBudgetAndVolume(soup, settings, result, cells + " cells");
                Assert.That((result.Notes & FractureNotes.PartsMerged) != 0, Is.True, "the root's merge is reported");
                Assert.That(result.Count, Is.GreaterThanOrEqualTo(cells), "every cell holds tetrahedra, so has a piece");
            }
            finally
            {
                result.Dispose();
                soup.Dispose();
            }
        }

        // A tight budget on a soup: few cells, each overlapping dozens of tetrahedra.
        [Test]
        public void SoupOfTetrahedra_TightBudget_SmallestPartsTogether()
        {
            var soup = Tetrahedra(512);
            var settings = VoronoiInvariants.SettingsFor(soup, 4, 2u, 0f);
            settings.MaxPieces = 8;
            var result = RealtimeDestruction.Core.Fracture.Run(soup, settings, Allocator.Persistent);
            try
            {
                AssertBudgetAndVolume(soup, settings, result, "8 pieces");
                Assert.That(result.Count, Is.EqualTo(8), "each of the 4 cells holds more parts than its 2 pieces");
                int triangles = 0;
                for (int i = 0; i < result.Count; i++)
                {
                    Assert.That(result.Pieces[i].Mass.Volume, Is.GreaterThan(0.0), "piece " + i);
                    triangles += result.Meshes.Entries[i].IndexCount / 3;
                }
                Assert.That(triangles, Is.GreaterThanOrEqualTo(4 * 512), "no tetrahedron lost");
            }
            finally
            {
                result.Dispose();
                soup.Dispose();
            }
        }

        // A concave mesh whose cells split into many islands: a sphere with 8 x 8 bumps; a cell near its surface cuts
        // the bumps it overlaps off as separate islands.
        static MeshBuffers BumpySphere()
        {
            var sphere = IcosphereShape.Create(1f, 4, Allocator.Persistent);
            for (int v = 0; v < sphere.VertexCount; v++)
            {
                float3 p = math.normalize(sphere.Positions[v]);
                float longitude = math.atan2(p.z, p.x), latitude = math.atan2(p.y, math.length(p.xz));
                float bump = math.max(0f, math.cos(8f * longitude) * math.cos(8f * latitude));
                sphere.Positions[v] = p * (1f + 0.6f * bump);
            }
            return sphere;
        }

        [Test]
        public void ConcaveMesh_IslandsBeyondTheBudget_BudgetHolds_VolumeKept([Values(16, 20, 28)] int maxPieces)
        {
            var mesh = BumpySphere();
            var settings = VoronoiInvariants.SettingsFor(mesh, 16, 1u, 0f);
            var loose = RealtimeDestruction.Core.Fracture.Run(mesh, settings, Allocator.Persistent);
            settings.MaxPieces = maxPieces;
            var result = RealtimeDestruction.Core.Fracture.Run(mesh, settings, Allocator.Persistent);
            try
            {
                Assert.That(loose.Count, Is.GreaterThan(maxPieces), "without a budget the cells give more islands");
                Assert.That(result.Notes & FractureNotes.PartsMerged, Is.EqualTo(FractureNotes.None),
                    "one connected input: the note is the root's, for more parts than the budget");
                VoronoiInvariants.Check(mesh, settings, result, maxPieces + " pieces", 1e-6, 1e-4f, false);
            }
            finally
            {
                loose.Dispose();
                result.Dispose();
                mesh.Dispose();
            }
        }
    }
}
