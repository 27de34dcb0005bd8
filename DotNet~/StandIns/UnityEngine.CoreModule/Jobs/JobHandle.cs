// Mirrors: UnityCsReference 2022.3 Runtime/Jobs/ScriptBindings/JobHandle.bindings.cs
// (JobHandle; the NativeSlice overload of CombineDependencies is omitted: the stand-ins have no NativeSlice).
// Deviations: Complete rethrows the first exception thrown by the job or by any job it depends on (the original
// exception object, rethrown with ExceptionDispatchInfo so its stack trace is kept); Unity logs job exceptions to
// the console instead, which fails a Unity test through LogAssert. ScheduleBatchedJobs is a no-op because the
// stand-in never holds jobs back in a batch.
using System;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using UnityStandIns;

namespace Unity.Jobs
{
    /// <summary>Identifies a scheduled job; default(JobHandle) is a completed job.</summary>
    public struct JobHandle : IEquatable<JobHandle>
    {
        internal ulong jobGroup;

        /// <summary>Waits for the job (and its dependencies); rethrows the job's exception, if any.</summary>
        public void Complete()
        {
            if (jobGroup == 0)
                return;
            JobScheduler.Complete(this);
        }

        public static void CompleteAll(ref JobHandle job0, ref JobHandle job1)
        {
            var a = job0;
            var b = job1;
            job0 = new JobHandle();
            job1 = new JobHandle();
            try
            {
                a.Complete();
            }
            finally
            {
                b.Complete();
            }
        }

        public static void CompleteAll(ref JobHandle job0, ref JobHandle job1, ref JobHandle job2)
        {
            var a = job0;
            var rest = job1;
            var last = job2;
            job0 = new JobHandle();
            job1 = new JobHandle();
            job2 = new JobHandle();
            try
            {
                a.Complete();
            }
            finally
            {
                CompleteAll(ref rest, ref last);
            }
        }

        public static void CompleteAll(NativeArray<JobHandle> jobs)
        {
            CombineDependencies(jobs).Complete();
        }

        public bool IsCompleted => JobScheduler.IsCompleted(this);

        public static void ScheduleBatchedJobs()
        {
        }

        public static JobHandle CombineDependencies(JobHandle job0, JobHandle job1)
        {
            return JobScheduler.Combine(new[] { job0, job1 }, 2);
        }

        public static JobHandle CombineDependencies(JobHandle job0, JobHandle job1, JobHandle job2)
        {
            return JobScheduler.Combine(new[] { job0, job1, job2 }, 3);
        }

        public static unsafe JobHandle CombineDependencies(NativeArray<JobHandle> jobs)
        {
            var ptr = (JobHandle*)jobs.GetUnsafeReadOnlyPtr();
            var copy = new JobHandle[jobs.Length];
            for (int i = 0; i < copy.Length; i++)
                copy[i] = ptr[i];
            return JobScheduler.Combine(copy, copy.Length);
        }

        public bool Equals(JobHandle other) => jobGroup == other.jobGroup;

        public override bool Equals(object obj) => obj is JobHandle other && this == other;

        public static bool operator ==(JobHandle a, JobHandle b) => a.jobGroup == b.jobGroup;

        public static bool operator !=(JobHandle a, JobHandle b) => !(a == b);

        public override int GetHashCode() => jobGroup.GetHashCode();
    }
}
