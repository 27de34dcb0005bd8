using System;
using NUnit.Framework;
using RealtimeDestruction.Tests.Support;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;

namespace RealtimeDestruction.Tests.StandIns.Jobs
{
    // The scheduler's restriction of a job's copy, as Unity's job system applies it: a container under a [ReadOnly]
    // field (also nested in plain struct fields) can not be written by the job, one under [WriteOnly] can not be
    // read, and the caller's own containers keep their access.
    [Timeout(120000)]
    public class JobAccessRestrictionTests : LeakCheckedFixture
    {
        struct Buffers
        {
            public NativeArray<int> Array;
            public NativeList<int> List;
        }

        struct Nested
        {
            public Buffers Inner;
        }

        public enum Access
        {
            ReadArray,
            WriteArray,
            ArrayPointer,
            ArrayReadOnlyPointer,
            ReadList,
            AddToList,
            ListPointer,
            ListReadOnlyPointer,
            WriteListElement,
            WriteThroughListView,
        }

        static int Perform(ref Buffers buffers, Access action)
        {
            switch (action)
            {
                case Access.ReadArray: return buffers.Array[0];
                case Access.WriteArray: buffers.Array[0] = 7; return 0;
                case Access.ArrayPointer: unsafe { return buffers.Array.GetUnsafePtr() != null ? 1 : 0; }
                case Access.ArrayReadOnlyPointer: unsafe { return buffers.Array.GetUnsafeReadOnlyPtr() != null ? 1 : 0; }
                case Access.ReadList: return buffers.List[0] + buffers.List.Length;
                case Access.AddToList: buffers.List.Add(3); return 0;
                case Access.ListPointer: unsafe { return buffers.List.GetUnsafePtr() != null ? 1 : 0; }
                case Access.ListReadOnlyPointer: unsafe { return buffers.List.GetUnsafeReadOnlyPtr() != null ? 1 : 0; }
                case Access.WriteListElement: buffers.List.ElementAt(0) = 9; return 0;
                default:
                    var view = buffers.List.AsArray();
                    view[0] = 5;
                    return 0;
            }
        }

        static bool Writes(Access action) =>
            action == Access.WriteArray || action == Access.ArrayPointer || action == Access.AddToList ||
            action == Access.ListPointer || action == Access.WriteListElement || action == Access.WriteThroughListView;

        struct ReadOnlyFieldsJob : IJob
        {
            [ReadOnly] public NativeArray<int> Array;
            [ReadOnly] public NativeList<int> List;
            public Access Action;

            public void Execute()
            {
                var buffers = new Buffers { Array = Array, List = List };
                Perform(ref buffers, Action);
            }
        }

        struct ReadOnlyNestedJob : IJob
        {
            [ReadOnly] public Nested Data;
            public Access Action;

            public void Execute() => Perform(ref Data.Inner, Action);
        }

        struct WritableNestedJob : IJob
        {
            public Nested Data;
            public Access Action;

            public void Execute() => Perform(ref Data.Inner, Action);
        }

        struct UnrestrictedJob : IJob
        {
            [ReadOnly] [NativeDisableContainerSafetyRestriction] public NativeArray<int> Array;

            public void Execute() => Array[0] = 11;
        }

        struct WriteOnlyJob : IJob
        {
            [WriteOnly] public NativeArray<int> Array;
            public bool Read;

            public void Execute()
            {
                if (Read)
                    Array[1] = Array[0];
                else
                    Array[1] = 4;
            }
        }

        struct DefaultContainerJob : IJob
        {
            [ReadOnly] public NativeArray<int> Missing;
            [WriteOnly] public NativeArray<int> IsCreated;

            public void Execute() => IsCreated[0] = Missing.IsCreated ? 1 : 0;
        }

        struct ReadOnlyForJob : IJobFor
        {
            [ReadOnly] public NativeArray<int> Array;

            public void Execute(int index) => Array[index] = index;
        }

        struct ReadOnlyParallelForJob : IJobParallelFor
        {
            [ReadOnly] public Buffers Data;

            public void Execute(int index) => Data.Array[index] = index;
        }

        struct ReadOnlyDeferJob : IJobParallelForDefer
        {
            [ReadOnly] public NativeArray<int> Array;

            public void Execute(int index) => Array[index] = index;
        }

        static Buffers NewBuffers()
        {
            var buffers = new Buffers
            {
                Array = new NativeArray<int>(4, Allocator.Persistent),
                List = new NativeList<int>(4, Allocator.Persistent),
            };
            buffers.Array[0] = 2;
            buffers.List.Add(1);
            return buffers;
        }

        static void Dispose(Buffers buffers)
        {
            buffers.Array.Dispose();
            buffers.List.Dispose();
        }

        static NUnit.Framework.Constraints.IResolveConstraint Refused =>
            Throws.InstanceOf<InvalidOperationException>().With.Message.Contains("[ReadOnly]");

        static void AssertOutcome(TestDelegate run, Access action)
        {
            if (Writes(action))
                Assert.That(run, Refused, action.ToString());
            else
                Assert.That(run, Throws.Nothing, action.ToString());
        }

        static void Execute<T>(T job, bool schedule) where T : struct, IJob
        {
            if (schedule)
                job.Schedule().Complete();
            else
                job.Run();
        }

        [Test]
        public void ReadOnlyFields_AllowReadsAndRefuseWrites_InRunAndSchedule([Values] Access action, [Values] bool schedule)
        {
            var buffers = NewBuffers();
            var job = new ReadOnlyFieldsJob { Array = buffers.Array, List = buffers.List, Action = action };
            AssertOutcome(() => Execute(job, schedule), action);
            Dispose(buffers);
        }

        [Test]
        public void ReadOnlyStruct_RestrictsTheContainersNestedInIt([Values] Access action, [Values] bool schedule)
        {
            var buffers = NewBuffers();
            var job = new ReadOnlyNestedJob { Data = new Nested { Inner = buffers }, Action = action };
            AssertOutcome(() => Execute(job, schedule), action);
            Dispose(buffers);
        }

        [Test]
        public void UnmarkedStruct_KeepsEveryAccess([Values] Access action)
        {
            var buffers = NewBuffers();
            var job = new WritableNestedJob { Data = new Nested { Inner = buffers }, Action = action };
            Assert.That(() => job.Schedule().Complete(), Throws.Nothing, action.ToString());
            Dispose(buffers);
        }

        [Test]
        public void TheCallersCopy_KeepsWriteAccess_AfterAReadOnlyJobRan()
        {
            var buffers = NewBuffers();
            var job = new ReadOnlyNestedJob { Data = new Nested { Inner = buffers }, Action = Access.ReadList };
            job.Run();
            job.Schedule().Complete();
            job.Data.Inner.Array[0] = 8;
            job.Data.Inner.List.Add(4);
            Assert.That(buffers.Array[0], Is.EqualTo(8));
            Assert.That(buffers.List.Length, Is.EqualTo(2));
            Dispose(buffers);
        }

        [Test]
        public void DisabledSafety_LeavesAReadOnlyFieldWritable()
        {
            var array = new NativeArray<int>(1, Allocator.Persistent);
            new UnrestrictedJob { Array = array }.Schedule().Complete();
            Assert.That(array[0], Is.EqualTo(11));
            array.Dispose();
        }

        [Test]
        public void WriteOnlyField_AllowsWritesAndRefusesReads([Values] bool read)
        {
            var array = new NativeArray<int>(2, Allocator.Persistent);
            var job = new WriteOnlyJob { Array = array, Read = read };
            if (read)
                Assert.That(() => job.Schedule().Complete(),
                    Throws.InstanceOf<InvalidOperationException>().With.Message.Contains("[WriteOnly]"));
            else
            {
                job.Run();
                Assert.That(array[1], Is.EqualTo(4));
            }
            array.Dispose();
        }

        [Test]
        public void DefaultContainer_UnderAnAccessAttribute_StaysNotCreated()
        {
            var result = new NativeArray<int>(1, Allocator.Persistent);
            result[0] = -1;
            new DefaultContainerJob { IsCreated = result }.Schedule().Complete();
            Assert.That(result[0], Is.EqualTo(0));
            result.Dispose();
        }

        [Test]
        public void ForAndParallelForJobs_AreRestrictedToo()
        {
            var buffers = NewBuffers();
            var forJob = new ReadOnlyForJob { Array = buffers.Array };
            Assert.That(() => forJob.Run(4), Refused);
            Assert.That(() => forJob.Schedule(4, default).Complete(), Refused);
            Assert.That(() => forJob.ScheduleParallel(4, 1, default).Complete(), Refused);
            var parallel = new ReadOnlyParallelForJob { Data = buffers };
            Assert.That(() => parallel.Run(4), Refused);
            Assert.That(() => parallel.Schedule(4, 1).Complete(), Refused);
            var defer = new ReadOnlyDeferJob { Array = buffers.Array };
            Assert.That(() => defer.Schedule(buffers.List, 1).Complete(), Refused);
            Assert.That(buffers.Array[0], Is.EqualTo(2));
            Dispose(buffers);
        }
    }
}
