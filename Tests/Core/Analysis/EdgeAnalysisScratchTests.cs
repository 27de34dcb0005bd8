// Tests of EdgeAnalysisScratch: the reusable buffers of the exact edge analysis give the fresh analysis' report, and
// Dispose frees every one of them (and is safe on a scratch never created or already disposed).
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;

namespace RealtimeDestruction.Tests.Core.Analysis
{
    public class EdgeAnalysisScratchTests
    {
        [Test]
        public void ReusedScratch_GivesTheFreshReport_ForMeshesOfGrowingSize()
        {
            var scratch = new EdgeAnalysisScratch(Allocator.Persistent);
            try
            {
                for (int subdivisions = 0; subdivisions <= 2; subdivisions++)
                {
                    MeshBuffers sphere = IcosphereShape.Create(1f, subdivisions, Allocator.Persistent);
                    try
                    {
                        EdgeReport fresh = MeshStats.AnalyzeEdges(sphere, 0f, Allocator.Persistent);
                        EdgeReport reused = MeshStats.AnalyzeEdgesExact(sphere, ref scratch);
                        Assert.That(reused.IsClosedAndOriented, Is.True);
                        Assert.That(reused.TriangleCount, Is.EqualTo(fresh.TriangleCount));
                        Assert.That(reused.WeldedVertexCount, Is.EqualTo(fresh.WeldedVertexCount));
                        Assert.That(reused.EdgeCount, Is.EqualTo(fresh.EdgeCount));
                        Assert.That(reused.UsedVertexCount, Is.EqualTo(fresh.UsedVertexCount));
                        Assert.That(reused.Components, Is.EqualTo(1));
                        Assert.That(reused.Genus, Is.EqualTo(0));
                        Assert.That(MeshStats.IsClosedAndOrientedExact(sphere, ref scratch), Is.True);
                    }
                    finally
                    {
                        sphere.Dispose();
                    }
                }
            }
            finally
            {
                scratch.Dispose();
            }
        }

        [Test]
        public void Dispose_FreesEveryBuffer()
        {
            var scratch = new EdgeAnalysisScratch(Allocator.Persistent);
            MeshBuffers sphere = IcosphereShape.Create(1f, 1, Allocator.Persistent);
            try
            {
                MeshStats.AnalyzeEdgesExact(sphere, ref scratch);
            }
            finally
            {
                sphere.Dispose();
            }
            Assert.That(scratch.IsCreated, Is.True);
            scratch.Dispose();

            Assert.That(scratch.IsCreated, Is.False);
            Assert.That(scratch.WeldTable.IsCreated, Is.False, nameof(scratch.WeldTable));
            Assert.That(scratch.Ids.IsCreated, Is.False, nameof(scratch.Ids));
            Assert.That(scratch.Start.IsCreated, Is.False, nameof(scratch.Start));
            Assert.That(scratch.Entries.IsCreated, Is.False, nameof(scratch.Entries));
            Assert.That(scratch.Stamp.IsCreated, Is.False, nameof(scratch.Stamp));
            Assert.That(scratch.Uses.IsCreated, Is.False, nameof(scratch.Uses));
            Assert.That(scratch.Components.IsCreated, Is.False, nameof(scratch.Components));
        }

        [Test]
        public void Dispose_OfADefaultOrDisposedScratch_DoesNothing()
        {
            var never = default(EdgeAnalysisScratch);
            Assert.That(() => never.Dispose(), Throws.Nothing);
            Assert.That(never.IsCreated, Is.False);

            var twice = new EdgeAnalysisScratch(Allocator.Persistent);
            twice.Dispose();
            Assert.That(() => twice.Dispose(), Throws.Nothing);
        }
    }
}
