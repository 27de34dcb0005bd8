using System;
using System.Threading;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;

namespace RealtimeDestruction.Tests.StandIns.Jobs
{
    // Job structs shared by the job-system stand-in tests. Only unmanaged data, as Unity requires.

    struct FillJob : IJob
    {
        public NativeArray<int> Values;
        public int Start;
        public int SleepMilliseconds;

        public void Execute()
        {
            if (SleepMilliseconds > 0)
                Thread.Sleep(SleepMilliseconds);
            for (int i = 0; i < Values.Length; i++)
                Values[i] = Start + i;
        }
    }

    struct SumJob : IJob
    {
        [ReadOnly] public NativeArray<int> Values;
        public NativeReference<long> Sum;

        public void Execute()
        {
            long sum = 0;
            for (int i = 0; i < Values.Length; i++)
                sum += Values[i];
            Sum.Value = sum;
        }
    }

    /// <summary>Step i of a chain: checks it runs after step i-1 and records itself.</summary>
    struct ChainStepJob : IJob
    {
        public NativeArray<int> Log;   // Log[0] = steps so far, Log[1 + k] = step executed k-th
        public int Step;
        public int SleepMilliseconds;

        public void Execute()
        {
            if (SleepMilliseconds > 0)
                Thread.Sleep(SleepMilliseconds);
            int done = Log[0];
            Log[1 + done] = Step;
            Log[0] = done + 1;
        }
    }

    unsafe struct CountVisitsJob : IJobParallelFor
    {
        [NativeDisableParallelForRestriction] public NativeArray<int> Visits;
        [NativeDisableParallelForRestriction] public NativeArray<int> ThreadIds;
        public int SpinIterations;

        public void Execute(int index)
        {
            Interlocked.Increment(ref ((int*)Visits.GetUnsafePtr())[index]);
            ThreadIds[index] = Thread.CurrentThread.ManagedThreadId;
            if (SpinIterations > 0)
                Thread.SpinWait(SpinIterations);
        }
    }

    unsafe struct CountVisitsForJob : IJobFor
    {
        [NativeDisableParallelForRestriction] public NativeArray<int> Visits;
        [NativeDisableParallelForRestriction] public NativeArray<int> ThreadIds;

        public void Execute(int index)
        {
            Interlocked.Increment(ref ((int*)Visits.GetUnsafePtr())[index]);
            ThreadIds[index] = Thread.CurrentThread.ManagedThreadId;
            Thread.SpinWait(2000);
        }
    }

    unsafe struct CountVisitsDeferJob : IJobParallelForDefer
    {
        [NativeDisableParallelForRestriction] public NativeArray<int> Visits;

        public void Execute(int index)
        {
            Interlocked.Increment(ref ((int*)Visits.GetUnsafePtr())[index]);
        }
    }

    struct FillListJob : IJob
    {
        public NativeList<int> List;
        public int Count;

        public void Execute()
        {
            for (int i = 0; i < Count; i++)
                List.Add(i);
        }
    }

    struct SquareJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float> Input;
        [WriteOnly] public NativeArray<float> Output;

        public void Execute(int index)
        {
            float x = Input[index];
            Output[index] = x * x + 0.5f * x;
        }
    }

    struct PrefixForJob : IJobFor
    {
        public NativeArray<int> Values;

        public void Execute(int index)
        {
            // Sequential dependency between iterations: only correct when Schedule runs them in order.
            Values[index] = index == 0 ? 1 : Values[index - 1] * 3 % 1000003;
        }
    }

    struct ThrowingJob : IJob
    {
        public int Code;

        public void Execute()
        {
            throw new InvalidOperationException("job failed with code " + Code);
        }
    }

    unsafe struct WaitForFlagJob : IJob
    {
        [NativeDisableUnsafePtrRestriction] public int* Flag;

        public void Execute()
        {
            var spin = new SpinWait();
            while (Volatile.Read(ref *Flag) == 0)
                spin.SpinOnce();
        }
    }

    /// <summary>Schedules another job from inside a job and completes it there.</summary>
    struct NestedCompleteJob : IJob
    {
        public NativeArray<int> Values;

        public void Execute()
        {
            var inner = new FillJob { Values = Values, Start = 100 }.Schedule();
            inner.Complete();
            Values[0] += 1;
        }
    }

    struct AllocatePersistentInJob : IJob
    {
        public void Execute()
        {
            var array = new NativeArray<int>(4, Allocator.Persistent);
            array.Dispose();
        }
    }

    struct AllocateTempInJob : IJob
    {
        public NativeReference<int> Result;

        public void Execute()
        {
            var array = new NativeArray<int>(4, Allocator.Temp);
            array[3] = 9;
            Result.Value = array[3];
            array.Dispose();
        }
    }

    unsafe struct ParallelWriterJob : IJobParallelFor
    {
        public NativeList<int>.ParallelWriter Writer;

        public void Execute(int index)
        {
            Writer.AddNoResize(index);
        }
    }
}
