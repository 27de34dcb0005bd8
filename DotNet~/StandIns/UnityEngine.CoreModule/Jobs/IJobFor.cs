// Mirrors: UnityCsReference 2022.3 Runtime/Jobs/Managed/IJobFor.cs (IJobFor, IJobForExtensions.Schedule,
// ScheduleParallel, Run). Schedule runs every index in order on one worker; ScheduleParallel splits [0, arrayLength)
// into batches of innerloopBatchCount that the workers take in turn.
using Unity.Jobs.LowLevel.Unsafe;
using UnityStandIns;

namespace Unity.Jobs
{
    /// <summary>A job that runs Execute(index) for each index of a range.</summary>
    public interface IJobFor
    {
        void Execute(int index);
    }

    public static class IJobForExtensions
    {
        sealed class Work<T> : ParallelForJobWork where T : struct, IJobFor
        {
            T m_Data;
            readonly int m_ArrayLength;

            internal Work(T data, int arrayLength, int innerloopBatchCount, bool singleRunner)
                : base(innerloopBatchCount, singleRunner)
            {
                m_Data = data;
                Restrict(ref m_Data);
                m_ArrayLength = arrayLength;
            }

            protected override int GetLength() => m_ArrayLength;

            protected override void ExecuteRange(int begin, int end)
            {
                for (int i = begin; i < end; ++i)
                    m_Data.Execute(i);
            }
        }

        public static JobHandle Schedule<T>(this T jobData, int arrayLength, JobHandle dependency) where T : struct, IJobFor
        {
            ForJobChecks.CheckArrayLength(arrayLength);
            return JobScheduler.Schedule(new Work<T>(jobData, arrayLength, int.MaxValue, true), dependency);
        }

        public static JobHandle ScheduleParallel<T>(this T jobData, int arrayLength, int innerloopBatchCount, JobHandle dependency) where T : struct, IJobFor
        {
            ForJobChecks.CheckArrayLength(arrayLength);
            return JobScheduler.Schedule(new Work<T>(jobData, arrayLength, innerloopBatchCount, false), dependency);
        }

        public static void Run<T>(this T jobData, int arrayLength) where T : struct, IJobFor
        {
            JobAccessRestriction.ApplyForRun(ref jobData);
            ForJobChecks.CheckArrayLength(arrayLength);
            bool wasExecuting = JobsUtility.s_IsExecutingJob;
            JobsUtility.s_IsExecutingJob = true;
            try
            {
                for (int i = 0; i < arrayLength; ++i)
                    jobData.Execute(i);
            }
            finally
            {
                JobsUtility.s_IsExecutingJob = wasExecuting;
            }
        }
    }

    internal static class ForJobChecks
    {
        internal static void CheckArrayLength(int arrayLength)
        {
            if (arrayLength < 0)
                throw new System.ArgumentOutOfRangeException(nameof(arrayLength), $"arrayLength {arrayLength} must be >= 0");
        }
    }
}
