// The Voronoi fracture on the stand-in job system: nothing leaked, nothing allocated once warm, any worker count.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Support;
using Unity.Collections;
using Unity.Jobs.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.DotNet.Fracture
{
    [LeakChecked]
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class VoronoiSchedulingTests
    {
        static FractureSettings Settings(in MeshBuffers mesh, int cells)
        {
            var bounds = MeshStats.Bounds(mesh);
            var settings = FractureSettings.Default;
            settings.Pattern = FracturePattern.Voronoi;
            settings.CellCount = cells;
            settings.Seed = 21u;
            settings.ImpactPoint = new float3(bounds.Center.x, bounds.Max.y, bounds.Center.z);
            return settings;
        }

        [Test]
        public void AnyWorkerCount_GivesTheSamePieces([Values(1, 2, 4)] int workers)
        {
            var sphere = IcosphereShape.Create(1f, 3, Allocator.Persistent);
            int before = JobsUtility.JobWorkerCount;
            JobsUtility.JobWorkerCount = 1;
            var reference = RealtimeDestruction.Core.Fracture.Schedule(sphere, Settings(sphere, 48));
            var expected = reference.Complete(Allocator.Persistent);
            UnityStandIns.JobSystemStandIn.SetWorkerCountBeyondHardware(workers); // several workers on a 2-core machine too
            var operation = RealtimeDestruction.Core.Fracture.Schedule(sphere, Settings(sphere, 48));
            var actual = operation.Complete(Allocator.Persistent);
            JobsUtility.JobWorkerCount = before;
            try
            {
                Assert.That(expected.Count, Is.GreaterThan(40));
                Assert.That(actual.Count, Is.EqualTo(expected.Count));
                Assert.That(actual.Meshes.Positions.Length, Is.EqualTo(expected.Meshes.Positions.Length));
                for (int i = 0; i < expected.Meshes.Positions.Length; i++)
                    Assert.That(math.asuint(actual.Meshes.Positions[i]), Is.EqualTo(math.asuint(expected.Meshes.Positions[i])));
            }
            finally
            {
                expected.Dispose();
                actual.Dispose();
                reference.Dispose();
                operation.Dispose();
                sphere.Dispose();
            }
        }

        // Read in place, a warm operation's Voronoi fracture allocates no native memory at all.
        [Test]
        public void ReusedOperation_ReadInPlace_AllocatesNoNativeMemoryOnceWarm()
        {
            var sphere = IcosphereShape.Create(1f, 3, Allocator.Persistent);
            var operation = new FractureOperation();
            for (int i = 0; i < 2; i++)
                operation.Schedule(sphere, Settings(sphere, 32)).CompleteInPlace();
            UnityStandIns.NativeLeakTracker.CaptureStackTraces = true;
            int mark = UnityStandIns.NativeLeakTracker.Mark();
            operation.Schedule(sphere, Settings(sphere, 32));
            int pieces = operation.CompleteInPlace().Count;
            int made = UnityStandIns.NativeLeakTracker.Mark() - mark;
            string what = string.Join("\n", UnityStandIns.NativeLeakTracker.LiveSince(mark));
            operation.Dispose();
            sphere.Dispose();
            Assert.That(pieces, Is.GreaterThan(16));
            Assert.That(made, Is.EqualTo(0), "native allocations during a warm fracture:\n" + what);
        }

        [Test]
        public void ReusedOperation_Run_AllocatesNoManagedMemoryOnceWarm()
        {
            var sphere = IcosphereShape.Create(1f, 3, Allocator.Persistent);
            var operation = new FractureOperation();
            var settings = Settings(sphere, 32);
            for (int i = 0; i < 3; i++)
                operation.Run(sphere, settings).CompleteInPlace();
            WarmFractureAllocations.LeastOfThree(operation, sphere, settings, out long allocated, out _, out int pieces);
            operation.Dispose();
            sphere.Dispose();
            Assert.That(pieces, Is.GreaterThan(16));
            Assert.That(allocated, Is.EqualTo(0), "managed bytes allocated by a warm synchronous fracture");
        }

        // One operation alternating the patterns, meshes of other layouts and sizes in between: the same pieces as a
        // fresh operation each time, and nothing leaked.
        [Test]
        public void OneOperation_AlternatingPatterns_GivesWhatAFreshOneGives()
        {
            var sphere = IcosphereShape.Create(1f, 3, Allocator.Persistent);
            var box = BoxShape.CreateWithAlternatingSubMeshes(new float3(1f, 2f, 1f), Allocator.Persistent);
            var operation = new FractureOperation();
            try
            {
                for (int round = 0; round < 2; round++)
                {
                    foreach (var mesh in new[] { sphere, box })
                    {
                        var voronoi = Settings(mesh, 20 + 10 * round);
                        var planes = voronoi;
                        planes.Pattern = FracturePattern.Planes;
                        foreach (var settings in new[] { voronoi, planes })
                        {
                            var fresh = RealtimeDestruction.Core.Fracture.Run(mesh, settings, Allocator.Persistent);
                            var reused = operation.Run(mesh, settings).CompleteInPlace();
                            try
                            {
                                RealtimeDestruction.Tests.Core.Fracture.FractureBehaviourTests.AssertIdentical(fresh, reused);
                            }
                            finally
                            {
                                fresh.Dispose();
                            }
                        }
                    }
                }
            }
            finally
            {
                operation.Dispose();
                sphere.Dispose();
                box.Dispose();
            }
        }

        [Test]
        public void DisposingWithoutCompleting_WaitsAndFreesEverything()
        {
            var sphere = IcosphereShape.Create(1f, 3, Allocator.Persistent);
            var operation = RealtimeDestruction.Core.Fracture.Schedule(sphere, Settings(sphere, 64));
            operation.Dispose();
            sphere.Dispose();
        }
    }
}
