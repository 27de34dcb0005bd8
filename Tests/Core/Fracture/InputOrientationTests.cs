// Winding of the fracture's input: inside-out closed meshes are fractured outward, inconsistent ones count as open.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class InputOrientationTests
    {
        // Reverses the winding of triangle t (or of every triangle when t < 0).
        static void Flip(ref MeshBuffers mesh, int t)
        {
            for (int i = 0; i + 2 < mesh.IndexCount; i += 3)
            {
                if (t >= 0 && i != 3 * t)
                    continue;
                int b = mesh.Indices[i + 1];
                mesh.Indices[i + 1] = mesh.Indices[i + 2];
                mesh.Indices[i + 2] = b;
            }
        }

        [Test]
        public void InsideOutClosedMesh_IsFracturedAsItsOutwardSelf_AndSaysSo([Values(0, 3, 5)] int generations)
        {
            var sphere = IcosphereShape.Create(1f, 3, Allocator.Persistent);
            var outward = IcosphereShape.Create(1f, 3, Allocator.Persistent);
            Flip(ref sphere, -1);
            double volume = MeshStats.SignedVolume(sphere);
            Assert.That(volume, Is.LessThan(0.0), "the input is inside out");
            var settings = FractureInvariantTests.SettingsFor(sphere, generations, 3u);
            var result = RealtimeDestruction.Core.Fracture.Run(sphere, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Notes, Is.EqualTo(FractureNotes.InputReoriented));
                // The same checks as for an outward input: every piece closed, oriented, of positive volume and
                // exact mass, the volumes adding up to the outward sphere's.
                FractureInvariantTests.CheckPieces(outward, settings, result, "inside-out sphere, " + generations + " generations");
            }
            finally
            {
                result.Dispose();
                sphere.Dispose();
                outward.Dispose();
            }
        }

        [Test]
        public void InconsistentlyWoundClosedMesh_IsReportedOpen_WithEstimatedMasses()
        {
            var sphere = IcosphereShape.Create(1f, 3, Allocator.Persistent);
            Flip(ref sphere, 17);
            var settings = FractureInvariantTests.SettingsFor(sphere, 2, 1u);
            var result = RealtimeDestruction.Core.Fracture.Run(sphere, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Status, Is.EqualTo(CutStatus.Valid));
                Assert.That((result.Notes & FractureNotes.InputOpen) != 0, Is.True, "reported as open");
                Assert.That((result.Notes & FractureNotes.InputReoriented) == 0, Is.True, "not reoriented: its sign means nothing");
                for (int i = 0; i < result.Count; i++)
                    Assert.That(result.Pieces[i].Mass.IsFallback, Is.True, "piece " + i + ": an estimate, not a volume of a solid");
            }
            finally
            {
                result.Dispose();
                sphere.Dispose();
            }
        }

        [Test]
        public void OutwardClosedMesh_HasNoNotes()
        {
            var sphere = IcosphereShape.Create(1f, 2, Allocator.Persistent);
            var settings = FractureInvariantTests.SettingsFor(sphere, 3, 1u);
            var result = RealtimeDestruction.Core.Fracture.Run(sphere, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Notes, Is.EqualTo(FractureNotes.None));
            }
            finally
            {
                result.Dispose();
                sphere.Dispose();
            }
        }

        [Test]
        public void InsideOutPartBesideAnOutwardOne_OnlyThatPartIsReversed()
        {
            var a = IcosphereShape.Create(1f, 2, Allocator.Persistent);
            var b = IcosphereShape.Create(1f, 2, Allocator.Persistent);
            Flip(ref b, -1);
            MeshCombine.Translate(ref b, new float3(5f, 0f, 0f));
            var both = MeshCombine.Merge(a, b, Allocator.Persistent);
            var settings = FractureInvariantTests.SettingsFor(both, 0, 1u);
            var result = RealtimeDestruction.Core.Fracture.Run(both, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Count, Is.EqualTo(2));
                Assert.That(result.Notes, Is.EqualTo(FractureNotes.InputReoriented));
                for (int i = 0; i < 2; i++)
                {
                    Assert.That(result.Pieces[i].Mass.IsFallback, Is.False);
                    Assert.That(result.Pieces[i].Mass.Volume, Is.EqualTo(MeshStats.SignedVolume(a)).Within(1e-4),
                        "piece " + i + " has the positive volume of a sphere");
                }
            }
            finally
            {
                result.Dispose();
                both.Dispose();
                a.Dispose();
                b.Dispose();
            }
        }
    }
}
