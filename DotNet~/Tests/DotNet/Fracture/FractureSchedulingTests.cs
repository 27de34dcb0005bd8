// The fracture on the stand-in job system: same pieces on any worker count, and nothing leaked.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Support;
using Unity.Collections;
using Unity.Jobs.LowLevel.Unsafe;
using Unity.Mathematics;
using UnityStandIns;

namespace RealtimeDestruction.Tests.DotNet.Fracture
{
    [LeakChecked]
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class FractureSchedulingTests
    {
        static FractureSettings Settings(in MeshBuffers mesh)
        {
            var bounds = MeshStats.Bounds(mesh);
            var settings = FractureSettings.Default;
            settings.Generations = 5;
            settings.Seed = 21u;
            settings.ImpactPoint = new float3(bounds.Center.x, bounds.Max.y, bounds.Center.z);
            return settings;
        }

        [Test]
        public void AnyWorkerCount_GivesTheSamePieces([Values(1, 2, 4)] int workers)
        {
            var sphere = UvSphereShape.Create(1f, 32, 16, Allocator.Persistent);
            int before = JobsUtility.JobWorkerCount;
            JobsUtility.JobWorkerCount = 1;
            var reference = RealtimeDestruction.Core.Fracture.Schedule(sphere, Settings(sphere));
            var expected = reference.Complete(Allocator.Persistent);
            JobSystemStandIn.SetWorkerCountBeyondHardware(workers); // several workers on a 2-core machine too
            var operation = RealtimeDestruction.Core.Fracture.Schedule(sphere, Settings(sphere));
            var actual = operation.Complete(Allocator.Persistent);
            JobsUtility.JobWorkerCount = before;
            try
            {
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

        [Test]
        public void Schedule_DoesNotBlock_CompletesWhenPolled()
        {
            var sphere = UvSphereShape.Create(1f, 48, 24, Allocator.Persistent);
            var operation = new FractureOperation().Schedule(sphere, Settings(sphere));
            int polls = 0;
            while (!operation.IsCompleted && polls < 100000)
            {
                polls++;
                System.Threading.Thread.Sleep(1);
            }
            Assert.That(operation.IsCompleted, Is.True);
            var result = operation.Complete(Allocator.Persistent);
            Assert.That(result.Count, Is.GreaterThan(1));
            result.Dispose();
            operation.Dispose();
            sphere.Dispose();
        }

        [Test]
        public void ReusedOperation_AllocatesNoNewNativeMemoryOnceWarm()
        {
            var sphere = UvSphereShape.Create(1f, 24, 12, Allocator.Persistent);
            var operation = new FractureOperation();
            // Warm up twice: buffers grow to the largest piece sizes seen.
            for (int i = 0; i < 2; i++)
                operation.Run(sphere, Settings(sphere)).Complete(Allocator.Persistent).Dispose();
            UnityStandIns.NativeLeakTracker.CaptureStackTraces = true;
            int mark = UnityStandIns.NativeLeakTracker.Mark();
            operation.Run(sphere, Settings(sphere));
            var result = operation.Complete(Allocator.Persistent);
            int live = UnityStandIns.NativeLeakTracker.LiveCountSince(mark);
            string what = string.Join("\n", UnityStandIns.NativeLeakTracker.LiveSince(mark));
            result.Dispose();
            operation.Dispose();
            sphere.Dispose();
            // The result handed over is new (its lists); nothing else may be.
            Assert.That(live, Is.LessThanOrEqualTo(2 * (5 + 1)), "only (a header and a buffer per list) the handed-over result's buffers are new:\n" + what);
        }

        // Read in place, a warm operation's fracture allocates no native memory at all: not even a result.
        [Test]
        public void ReusedOperation_ReadInPlace_AllocatesNoNativeMemoryOnceWarm()
        {
            var sphere = UvSphereShape.Create(1f, 24, 12, Allocator.Persistent);
            var operation = new FractureOperation();
            for (int i = 0; i < 2; i++)
                operation.Run(sphere, Settings(sphere)).CompleteInPlace();
            UnityStandIns.NativeLeakTracker.CaptureStackTraces = true;
            int mark = UnityStandIns.NativeLeakTracker.Mark();
            operation.Schedule(sphere, Settings(sphere));
            int pieces = operation.CompleteInPlace().Count;
            int made = UnityStandIns.NativeLeakTracker.Mark() - mark; // one sequence number per allocation
            string what = string.Join("\n", UnityStandIns.NativeLeakTracker.LiveSince(mark));
            operation.Dispose();
            sphere.Dispose();
            Assert.That(pieces, Is.GreaterThan(8));
            Assert.That(made, Is.EqualTo(0), "native allocations during a warm fracture:\n" + what);
        }

        // The package's own code allocates no managed memory per fracture once warm: on the synchronous path
        // (no stand-in job records), counted by the GC for this thread.
        [Test]
        public void ReusedOperation_Run_AllocatesNoManagedMemoryOnceWarm()
        {
            var sphere = UvSphereShape.Create(1f, 24, 12, Allocator.Persistent);
            var operation = new FractureOperation();
            var settings = Settings(sphere);
            for (int i = 0; i < 3; i++)
                operation.Run(sphere, settings).CompleteInPlace();
            WarmFractureAllocations.LeastOfThree(operation, sphere, settings, out long allocated, out _, out int pieces);
            operation.Dispose();
            sphere.Dispose();
            Assert.That(pieces, Is.GreaterThan(8));
            Assert.That(allocated, Is.EqualTo(0), "managed bytes allocated by a warm synchronous fracture");
        }

        // The ladder's fracture (README, Scaling) of a large sphere: once warm, the synchronous path allocates nothing,
        // managed or native; no list of the cuts, the caps' ear clipping or the planar merge grows again.
        [Test]
        public void ReusedOperation_Run_OnALargeSphere_AllocatesNothingOnceWarm()
        {
            var sphere = IcosphereShape.Create(1f, 5, Allocator.Persistent);
            var bounds = MeshStats.Bounds(sphere);
            var settings = FractureSettings.Default;
            settings.Generations = 5;
            settings.Seed = 1;
            settings.ImpactPoint = new float3(bounds.Center.x, bounds.Max.y, bounds.Center.z);
            settings.ImpactDirection = new float3(0f, -1f, 0f);
            var operation = new FractureOperation();
            for (int i = 0; i < 3; i++)
                operation.Run(sphere, settings).CompleteInPlace();
            WarmFractureAllocations.LeastOfThree(operation, sphere, settings, out long allocated, out int made, out int pieces);
            operation.Dispose();
            sphere.Dispose();
            Assert.That(pieces, Is.EqualTo(32));
            Assert.That(made, Is.EqualTo(0), "native allocations during a warm fracture");
            Assert.That(allocated, Is.EqualTo(0), "managed bytes allocated by a warm synchronous fracture");
        }

        [Test]
        public void DisposingWithoutCompleting_WaitsAndFreesEverything()
        {
            var sphere = UvSphereShape.Create(1f, 24, 12, Allocator.Persistent);
            var operation = RealtimeDestruction.Core.Fracture.Schedule(sphere, Settings(sphere));
            operation.Dispose();
            sphere.Dispose();
        }
    }
}
