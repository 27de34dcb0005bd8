// No dust: a part of a cut with almost no volume stays with the largest part on its side of the plane, so no piece is
// below the volume floor while the cuts themselves, and so the piece counts, stay what they are without the floor.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class DustTests
    {
        [Test]
        public void RealClosedMeshes_NoPieceBelowTheVolumeFloor(
            [Values("spot.obj", "cow.obj", "fandisk.obj", "rocker-arm.obj")] string file)
        {
            var mesh = TestMeshes.Load(file, Allocator.Persistent);
            var operation = new FractureOperation();
            double smallest = double.MaxValue;
            try
            {
                double volume = MeshStats.SignedVolume(mesh);
                for (uint seed = 1; seed <= 12; seed++)
                {
                    var settings = FractureInvariantTests.SettingsFor(mesh, 6, seed);
                    operation.Run(mesh, settings);
                    FractureResult result = operation.CompleteInPlace();
                    for (int i = 0; i < result.Count; i++)
                    {
                        MeshBatchEntry e = result.Meshes.Entries[i];
                        double v = System.Math.Abs(Volume(result.Meshes, e));
                        smallest = System.Math.Min(smallest, v / System.Math.Abs(volume));
                    }
                }
                TestContext.WriteLine(file + ": smallest piece " + smallest.ToString("G3") + " of the input's volume");
                Assert.That(smallest, Is.GreaterThanOrEqualTo(FractureSettings.MinPieceVolumeFraction));
            }
            finally
            {
                operation.Dispose();
                mesh.Dispose();
            }
        }

        // The floor joins dust to its sibling instead of refusing the cut, and a plane that only clips dust off moves
        // through the piece's vertex mean, so it costs about the dust pieces themselves: every piece of the
        // floor-free fracture that is not dust has its count back, give or take one (below a moved plane the two
        // fractures cut different pieces, whose islands and dust differ: rocker-arm seed 1 makes 75 pieces against
        // 79 floor-free with 3 dust). The floor-free counts include dust cut again and again (fandisk seed 2: 55 of
        // its 139 pieces are dust), which no piece may be.
        [Test]
        public void RealClosedMeshes_PieceCountsStayNearTheFloorFreeCounts_PiecesClosedAndVolumeKept(
            [Values("spot.obj", "cow.obj", "fandisk.obj", "rocker-arm.obj")] string file)
        {
            var mesh = TestMeshes.Load(file, Allocator.Persistent);
            var operation = new FractureOperation();
            try
            {
                int withFloor = 0, withoutFloor = 0;
                for (uint seed = 1; seed <= 4; seed++)
                {
                    var settings = FractureInvariantTests.SettingsFor(mesh, 6, seed);
                    settings.WithoutVolumeFloor = true;
                    operation.Run(mesh, settings);
                    FractureResult freeResult = operation.CompleteInPlace();
                    int free = freeResult.Count, freeDust = 0;
                    for (int i = 0; i < free; i++)
                        if (System.Math.Abs(Volume(freeResult.Meshes, freeResult.Meshes.Entries[i])) < FractureSettings.MinPieceVolumeFraction * System.Math.Abs(MeshStats.SignedVolume(mesh)))
                            freeDust++;
                    settings.WithoutVolumeFloor = false;
                    operation.Run(mesh, settings);
                    FractureResult result = operation.CompleteInPlace();
                    TestContext.WriteLine(file + " seed " + seed + ": " + result.Count + " pieces, " + free + " without the floor (" + freeDust + " dust)");
                    FractureInvariantTests.CheckPieces(mesh, settings, result, file + " seed " + seed);
                    Assert.That(result.Count, Is.GreaterThanOrEqualTo(free - freeDust - 1), file + " seed " + seed + ": pieces");
                    Assert.That(result.Count, Is.LessThanOrEqualTo(free + free / 10), file + " seed " + seed + ": pieces");
                    withFloor += result.Count;
                    withoutFloor += free;
                }
                TestContext.WriteLine(file + ": " + withFloor + " pieces, " + withoutFloor + " without the floor");
            }
            finally
            {
                operation.Dispose();
                mesh.Dispose();
            }
        }

        // The volume floor is a fraction of the input's volume, the sum of its parts' volumes, whichever way each part
        // was wound: a mesh beside an inside-out copy of itself (reoriented before the fracture) holds twice the mesh's
        // volume, not nothing, and no piece of its fracture is below the floor of that volume.
        [Test]
        public void AMeshBesideItsInsideOutCopy_KeepsTheFloorOfBothVolumes([Values("fandisk.obj", "cow.obj")] string file)
        {
            var mesh = TestMeshes.Load(file, Allocator.Persistent);
            var copy = TestMeshes.Load(file, Allocator.Persistent);
            MeshBuffers both = default;
            var operation = new FractureOperation();
            try
            {
                for (int i = 0; i < copy.Indices.Length; i += 3)
                    (copy.Indices[i + 1], copy.Indices[i + 2]) = (copy.Indices[i + 2], copy.Indices[i + 1]);
                Aabb bounds = MeshStats.Bounds(mesh);
                MeshCombine.Translate(ref copy, new float3(2f * (bounds.Max.x - bounds.Min.x), 0f, 0f));
                both = MeshCombine.Merge(mesh, copy, Allocator.Persistent);
                double volume = 2.0 * System.Math.Abs(MeshStats.SignedVolume(mesh));
                double smallest = double.MaxValue;
                for (uint seed = 1; seed <= 6; seed++)
                {
                    var settings = FractureInvariantTests.SettingsFor(both, 6, seed);
                    operation.Run(both, settings);
                    FractureResult result = operation.CompleteInPlace();
                    Assert.That(result.Notes & FractureNotes.InputReoriented, Is.EqualTo(FractureNotes.InputReoriented), "seed " + seed);
                    for (int i = 0; i < result.Count; i++)
                        smallest = System.Math.Min(smallest, System.Math.Abs(Volume(result.Meshes, result.Meshes.Entries[i])) / volume);
                }
                Assert.That(smallest, Is.GreaterThanOrEqualTo(FractureSettings.MinPieceVolumeFraction), "the smallest piece, of both parts' volume");
            }
            finally
            {
                operation.Dispose();
                if (both.IsCreated)
                    both.Dispose();
                copy.Dispose();
                mesh.Dispose();
            }
        }

        static double Volume(in MeshBatch batch, MeshBatchEntry e)
        {
            double sum = 0;
            for (int i = e.IndexStart; i + 2 < e.IndexStart + e.IndexCount; i += 3)
            {
                var a = batch.Positions[e.VertexStart + batch.Indices[i]];
                var b = batch.Positions[e.VertexStart + batch.Indices[i + 1]];
                var c = batch.Positions[e.VertexStart + batch.Indices[i + 2]];
                sum += a.x * ((double)b.y * c.z - (double)b.z * c.y) + a.y * ((double)b.z * c.x - (double)b.x * c.z) +
                       a.z * ((double)b.x * c.y - (double)b.y * c.x);
            }
            return sum / 6.0;
        }
    }
}
