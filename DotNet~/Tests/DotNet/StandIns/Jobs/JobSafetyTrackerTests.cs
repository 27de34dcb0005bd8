using System;
using System.Threading;
using NUnit.Framework;
using NUnit.Framework.Constraints;
using RealtimeDestruction.Tests.Support;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;

namespace RealtimeDestruction.Tests.StandIns.Jobs
{
    // The job debugger's readers and writers, as Unity's safety system has them: a job that would race an unsynced job
    // on a container is refused when scheduled, the main thread may not touch a container an unsynced job needs, and
    // JobHandle.Complete (of the job or of one depending on it) gives the containers back, whether or not the job has
    // already run.
    [Timeout(120000)]
    public class JobSafetyTrackerTests : LeakCheckedFixture
    {
        struct WriteJob : IJob
        {
            public NativeArray<int> Values;

            public void Execute() => Values[0] += 1;
        }

        struct ReadJob : IJob
        {
            [ReadOnly] public NativeArray<int> Values;
            [WriteOnly] public NativeArray<int> Result;

            public void Execute() => Result[0] = Values[0];
        }

        struct TwoFieldsJob : IJob
        {
            [ReadOnly] public NativeArray<int> A;
            public NativeArray<int> B;

            public void Execute() => B[0] = A[0];
        }

        struct TwoReadOnlyFieldsJob : IJob
        {
            [ReadOnly] public NativeArray<int> A;
            [ReadOnly] public NativeArray<int> B;

            public void Execute()
            {
                if (A[0] != B[0])
                    throw new InvalidOperationException("the same array read twice differs");
            }
        }

        struct UntrackedWriteJob : IJob
        {
            [NativeDisableContainerSafetyRestriction] public NativeArray<int> Values;
            public int Index;

            public void Execute() => Values[Index] = Index + 1;
        }

        static IResolveConstraint RefusedAsARace =>
            Throws.InstanceOf<InvalidOperationException>().With.Message.Contains("as a dependency of the newly scheduled job");

        static IResolveConstraint RefusedUntilComplete =>
            Throws.InstanceOf<InvalidOperationException>().With.Message.Contains("You must call JobHandle.Complete()");

        static NativeArray<int> NewArray() => new NativeArray<int>(2, Allocator.Persistent);

        [Test]
        public void TwoWriters_WithoutADependency_AreRefused_WithOneTheyRun()
        {
            var values = NewArray();
            var first = new WriteJob { Values = values }.Schedule();
            Assert.That(() => new WriteJob { Values = values }.Schedule(), RefusedAsARace);
            var second = new WriteJob { Values = values }.Schedule(first);
            second.Complete();
            Assert.That(values[0], Is.EqualTo(2));
            values.Dispose();
        }

        [Test]
        public void AReaderAfterAWriter_AndAWriterAfterAReader_NeedTheDependency()
        {
            var values = NewArray();
            var result = NewArray();
            var other = NewArray();
            var write = new WriteJob { Values = values }.Schedule();
            Assert.That(() => new ReadJob { Values = values, Result = result }.Schedule(), RefusedAsARace);
            var read = new ReadJob { Values = values, Result = result }.Schedule(write);
            var secondRead = new ReadJob { Values = values, Result = other }.Schedule(write);
            Assert.That(() => new WriteJob { Values = values }.Schedule(write), RefusedAsARace);
            var after = new WriteJob { Values = values }.Schedule(JobHandle.CombineDependencies(read, secondRead));
            after.Complete();
            Assert.That(result[0], Is.EqualTo(1));
            Assert.That(other[0], Is.EqualTo(1));
            Assert.That(values[0], Is.EqualTo(2));
            values.Dispose();
            result.Dispose();
            other.Dispose();
        }

        [Test]
        public void AJobThatAlreadyRan_StillNeedsComplete_BeforeAnotherJobOrTheMainThreadTouchesItsData()
        {
            var values = NewArray();
            var first = new WriteJob { Values = values }.Schedule();
            while (!first.IsCompleted)
                Thread.Sleep(1);
            Assert.That(() => new WriteJob { Values = values }.Schedule(), RefusedAsARace);
            Assert.That(() => values[0], RefusedUntilComplete);
            Assert.That(() => values[0] = 3, RefusedUntilComplete);
            first.Complete();
            Assert.That(values[0], Is.EqualTo(1));
            new WriteJob { Values = values }.Schedule().Complete();
            Assert.That(values[0], Is.EqualTo(2));
            values.Dispose();
        }

        [Test]
        public void TheMainThread_MayReadWhatJobsOnlyRead_ButNotWriteIt()
        {
            var values = NewArray();
            var result = NewArray();
            values[0] = 5;
            var read = new ReadJob { Values = values, Result = result }.Schedule();
            Assert.That(values[0], Is.EqualTo(5));
            Assert.That(() => values[0] = 6, RefusedUntilComplete);
            Assert.That(() => result[0], RefusedUntilComplete);
            read.Complete();
            values[0] = 6;
            Assert.That(result[0], Is.EqualTo(5));
            values.Dispose();
            result.Dispose();
        }

        [Test]
        public void Dispose_NeedsEveryUserCompleted_OrAsItsDependency()
        {
            var values = NewArray();
            var write = new WriteJob { Values = values }.Schedule();
            Assert.That(() => values.Dispose(), RefusedUntilComplete);
            Assert.That(() => values.Dispose(default(JobHandle)),
                Throws.InstanceOf<InvalidOperationException>().With.Message.Contains("new job Unity.Collections.NativeArrayDisposeJob"));
            values.Dispose(write).Complete();
            write.Complete();
        }

        [Test]
        public void CompletingADependentJob_SyncsItsDependencies_ThroughCombinedHandles()
        {
            var a = NewArray();
            var b = NewArray();
            var result = NewArray();
            var writeA = new WriteJob { Values = a }.Schedule();
            var writeB = new WriteJob { Values = b }.Schedule();
            var both = JobHandle.CombineDependencies(writeA, writeB);
            var read = new ReadJob { Values = a, Result = result }.Schedule(both);
            read.Complete();
            a[1] = 1;
            b[1] = 1;
            Assert.That(a[0] + b[0] + result[0], Is.EqualTo(3));
            a.Dispose();
            b.Dispose();
            result.Dispose();
        }

        [Test]
        public void Run_OfAJobThatWouldRaceAScheduledOne_IsRefused()
        {
            var values = NewArray();
            var write = new WriteJob { Values = values }.Schedule();
            var job = new WriteJob { Values = values };
            Assert.That(() => job.Run(), RefusedAsARace);
            write.Complete();
            job.Run();
            Assert.That(values[0], Is.EqualTo(2));
            values.Dispose();
        }

        [Test]
        public void OneContainer_InTwoFieldsOfAJob_OneWritable_IsAliasing([Values] bool run)
        {
            var values = NewArray();
            var job = new TwoFieldsJob { A = values, B = values };
            var aliasing = Throws.InstanceOf<InvalidOperationException>().With.Message.Contains("(aliasing)");
            if (run)
                Assert.That(() => job.Run(), aliasing);
            else
                Assert.That(() => job.Schedule(), aliasing);
            new TwoReadOnlyFieldsJob { A = values, B = values }.Schedule().Complete();
            values.Dispose();
        }

        struct CountJob : IJobParallelForDefer
        {
            [NativeDisableContainerSafetyRestriction] public NativeArray<int> Visits;

            public void Execute(int index) => Visits[index] += 1;
        }

        struct AddJob : IJob
        {
            public NativeList<int> List;

            public void Execute() => List.Add(1);
        }

        struct RunInsideJob : IJob
        {
            public NativeArray<int> Values;

            public void Execute() => new WriteJob { Values = Values }.Run();
        }

        [Test]
        public void ADeferredJob_ReadsItsList()
        {
            var list = new NativeList<int>(4, Allocator.Persistent);
            var visits = NewArray();
            list.Add(0);
            var count = new CountJob { Visits = visits }.Schedule(list, 1);
            Assert.That(() => new AddJob { List = list }.Schedule(), RefusedAsARace);
            Assert.That(() => list.Add(2), RefusedUntilComplete);
            new AddJob { List = list }.Schedule(count).Complete();
            Assert.That(visits[0], Is.EqualTo(1));
            Assert.That(list.Length, Is.EqualTo(2));
            list.Dispose();
            visits.Dispose();
        }

        [Test]
        public void RunInsideAJob_WorksOnTheJobsOwnContainers()
        {
            var values = NewArray();
            new RunInsideJob { Values = values }.Schedule().Complete();
            Assert.That(values[0], Is.EqualTo(1));
            values.Dispose();
        }

        [Test]
        public void FieldsWithSafetyDisabled_AreNotTracked()
        {
            var values = NewArray();
            var first = new UntrackedWriteJob { Values = values, Index = 0 }.Schedule();
            var second = new UntrackedWriteJob { Values = values, Index = 1 }.Schedule();
            JobHandle.CombineDependencies(first, second).Complete();
            Assert.That(values[0] + values[1], Is.EqualTo(3));
            values.Dispose();
        }
    }
}
