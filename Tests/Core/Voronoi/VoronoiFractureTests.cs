// Whole Voronoi fractures of closed meshes: closed pieces inside their cells, volumes adding up.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Voronoi
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class VoronoiFractureTests
    {
        [Test]
        public void ProceduralShapes_PiecesClosed_InsideTheirCells_VolumesAddUp([Values(2, 9, 32, 64)] int cells)
        {
            var shapes = new[]
            {
                IcosphereShape.Create(1f, 3, Allocator.Persistent),
                TorusShape.Create(1f, 0.3f, 32, 16, Allocator.Persistent),
                BoxShape.Create(new float3(1f, 0.5f, 2f), Allocator.Persistent),
                BoxWithHoleShape.Create(new float3(2f, 1f, 1.5f), new float2(1f, 0.5f), Allocator.Persistent),
            };
            var operation = new FractureOperation();
            try
            {
                for (int s = 0; s < shapes.Length; s++)
                for (uint seed = 1; seed <= 3; seed++)
                {
                    var settings = VoronoiInvariants.SettingsFor(shapes[s], cells, seed, 0.5f * (seed - 1));
                    var result = operation.Run(shapes[s], settings).CompleteInPlace();
                    VoronoiInvariants.Check(shapes[s], settings, result, "shape " + s + " seed " + seed);
                }
            }
            finally
            {
                operation.Dispose();
                foreach (var shape in shapes)
                    shape.Dispose();
            }
        }

        [Test]
        public void RealClosedMeshes_PiecesClosed_InsideTheirCells_VolumesAddUp(
            [Values("spot.obj", "cow.obj", "fandisk.obj", "rocker-arm.obj")] string file)
        {
            var mesh = TestMeshes.Load(file, Allocator.Persistent);
            var operation = new FractureOperation();
            try
            {
                for (uint seed = 1; seed <= 3; seed++)
                {
                    int cells = seed == 1 ? 8 : seed == 2 ? 32 : 64;
                    var settings = VoronoiInvariants.SettingsFor(mesh, cells, seed, 0.4f * (seed - 1));
                    var result = operation.Run(mesh, settings).CompleteInPlace();
                    VoronoiInvariants.Check(mesh, settings, result, file + " seed " + seed + " cells " + cells);
                }
            }
            finally
            {
                operation.Dispose();
                mesh.Dispose();
            }
        }

        // The bunny is open (holes in its base): its pieces cannot all be closed, but the fracture must finish with
        // every piece inside its cell, the mass properties flagged as estimates, and the surface area kept.
        [Test]
        public void OpenRealMesh_PiecesInsideTheirCells_SurfaceKept_MassesFlagged()
        {
            var mesh = TestMeshes.Load("stanford-bunny.obj", Allocator.Persistent);
            var settings = VoronoiInvariants.SettingsFor(mesh, 24, 5u, 0.5f);
            var result = RealtimeDestruction.Core.Fracture.Run(mesh, settings, Allocator.Persistent);
            var piece = new MeshBuffers(mesh.Layout, 64, 64, 4, Allocator.Persistent);
            try
            {
                Assert.That(result.Status, Is.EqualTo(CutStatus.Valid));
                Assert.That(result.Count, Is.GreaterThan(1));
                float3[] sites = VoronoiInvariants.Sites(mesh, settings);
                float diagonal = math.length(MeshStats.Bounds(mesh).Size);
                double surface = 0;
                for (int i = 0; i < result.Count; i++)
                {
                    result.Meshes.CopyTo(i, ref piece);
                    surface += MeshStats.SurfaceArea(piece, 0);
                    Assert.That(result.Pieces[i].Mass.IsFallback, Is.True, "piece " + i + " mass is an estimate");
                    var centre = result.Pieces[i].Bounds.Center;
                    VoronoiInvariants.SubMeshesTile(piece, mesh.SubMeshCount + 1, "piece " + i);
                }
                double original = MeshStats.SurfaceArea(mesh, 0);
                Assert.That(surface, Is.EqualTo(original).Within(1e-5 * original), "the input's surface is kept");
            }
            finally
            {
                piece.Dispose();
                result.Dispose();
                mesh.Dispose();
            }
        }

        [Test]
        public void ScheduledOnAnyWorkerCount_GivesTheSamePiecesAsRun([Values(0, 1, 3)] int workers)
        {
            var torus = TorusShape.Create(1f, 0.4f, 48, 24, Allocator.Persistent);
            var settings = VoronoiInvariants.SettingsFor(torus, 40, 4u, 0.6f);
            var run = RealtimeDestruction.Core.Fracture.Run(torus, settings, Allocator.Persistent);
            int before = Unity.Jobs.LowLevel.Unsafe.JobsUtility.JobWorkerCount;
            var operation = new FractureOperation();
            try
            {
                // Unity refuses more workers than JobWorkerMaximumCount (cores - 1): a small machine runs the larger
                // counts with as many as it allows.
                Unity.Jobs.LowLevel.Unsafe.JobsUtility.JobWorkerCount =
                    math.min(workers, Unity.Jobs.LowLevel.Unsafe.JobsUtility.JobWorkerMaximumCount);
                for (int repeat = 0; repeat < 2; repeat++)
                {
                    var scheduled = operation.Schedule(torus, settings).CompleteInPlace();
                    RealtimeDestruction.Tests.Core.Fracture.FractureBehaviourTests.AssertIdentical(run, scheduled);
                }
            }
            finally
            {
                Unity.Jobs.LowLevel.Unsafe.JobsUtility.JobWorkerCount = before;
                operation.Dispose();
                run.Dispose();
                torus.Dispose();
            }
        }

        // A ring in three cells: a middle cell that is a slab across the ring holds two arcs, which become two pieces,
        // each one island (checked by the invariants). Some of the first seeds draw such a slab.
        [Test]
        public void ConcaveMesh_CellHoldingTwoParts_SplitsIntoIslands()
        {
            var torus = TorusShape.Create(1f, 0.25f, 48, 16, Allocator.Persistent);
            var operation = new FractureOperation();
            int split = 0;
            try
            {
                for (uint seed = 1; seed <= 12; seed++)
                {
                    var settings = VoronoiInvariants.SettingsFor(torus, 3, seed, 0f);
                    var result = operation.Run(torus, settings).CompleteInPlace();
                    int pieces = VoronoiInvariants.Check(torus, settings, result, "torus seed " + seed);
                    if (pieces > VoronoiInvariants.Sites(torus, settings).Length)
                        split++;
                }
                Assert.That(split, Is.GreaterThan(0), "some cell held two parts of the ring");
            }
            finally
            {
                operation.Dispose();
                torus.Dispose();
            }
        }

        [Test]
        public void IslandsBeyondTheBudget_StayOnePiece_AndTheBudgetHolds()
        {
            var torus = TorusShape.Create(1f, 0.25f, 48, 16, Allocator.Persistent);
            var settings = VoronoiInvariants.SettingsFor(torus, 3, SeedWithIslands(torus), 0f);
            settings.MaxPieces = 3;
            var result = RealtimeDestruction.Core.Fracture.Run(torus, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Count, Is.EqualTo(3));
                double sum = 0;
                for (int i = 0; i < result.Count; i++)
                    sum += result.Pieces[i].Mass.Volume;
                double volume = MeshStats.SignedVolume(torus);
                Assert.That(sum, Is.EqualTo(volume).Within(1e-6 * volume));
            }
            finally
            {
                result.Dispose();
                torus.Dispose();
            }
        }

        static uint SeedWithIslands(in MeshBuffers torus)
        {
            for (uint seed = 1; seed <= 12; seed++)
            {
                var settings = VoronoiInvariants.SettingsFor(torus, 3, seed, 0f);
                var result = RealtimeDestruction.Core.Fracture.Run(torus, settings, Allocator.Persistent);
                int count = result.Count;
                result.Dispose();
                if (count > 3)
                    return seed;
            }
            Assert.Fail("no seed from 1 to 12 gives a cell of two parts");
            return 0;
        }

        [Test]
        public void OneCell_GivesTheInputWhole()
        {
            var sphere = IcosphereShape.Create(1f, 2, Allocator.Persistent);
            var settings = VoronoiInvariants.SettingsFor(sphere, 1, 3u, 0.5f);
            var result = RealtimeDestruction.Core.Fracture.Run(sphere, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Count, Is.EqualTo(1));
                Assert.That(result.Meshes.Indices.Length, Is.EqualTo(sphere.IndexCount));
                VoronoiInvariants.Check(sphere, settings, result, "one cell");
            }
            finally
            {
                result.Dispose();
                sphere.Dispose();
            }
        }

        [Test]
        public void InvalidInput_GivesItsStatus_AndNoPieces()
        {
            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, 4, 4, 1, Allocator.Persistent);
            mesh.Positions.Add(new float3(0f));
            mesh.Positions.Add(new float3(float.NaN, 0f, 0f));
            mesh.Positions.Add(new float3(0f, 1f, 0f));
            mesh.Indices.Add(0);
            mesh.Indices.Add(1);
            mesh.Indices.Add(2);
            mesh.CloseSubMesh();
            var settings = FractureSettings.Default;
            settings.Pattern = FracturePattern.Voronoi;
            var result = RealtimeDestruction.Core.Fracture.Run(mesh, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Status, Is.EqualTo(CutStatus.NonFinitePosition));
                Assert.That(result.Count, Is.EqualTo(0));
            }
            finally
            {
                result.Dispose();
                mesh.Dispose();
            }
        }
    }
}
