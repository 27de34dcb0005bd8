// Mirrors: UnityCsReference 2022.3 Runtime/Jobs/Managed/IJobParallelFor.cs (IJobParallelFor,
// IJobParallelForExtensions.Schedule/Run). Schedule splits [0, arrayLength) into batches of innerloopBatchCount
// spread over the worker threads. Deviation: Unity also restricts each batch's writes to its own index range
// (NativeArray m_MinIndex/m_MaxIndex patching); the stand-in does not.
using Unity.Jobs.LowLevel.Unsafe;
using UnityStandIns;

namespace Unity.Jobs
{
    /// <summary>A job that runs Execute(index) for each index, in parallel batches.</summary>
    public interface IJobParallelFor
    {
        void Execute(int index);
    }

    public static class IJobParallelForExtensions
    {
        sealed class Work<T> : ParallelForJobWork where T : struct, IJobParallelFor
        {
            T m_Data;
            readonly int m_ArrayLength;

            internal Work(T data, int arrayLength, int innerloopBatchCount)
                : base(innerloopBatchCount, false)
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

        public static JobHandle Schedule<T>(this T jobData, int arrayLength, int innerloopBatchCount, JobHandle dependsOn = new JobHandle()) where T : struct, IJobParallelFor
        {
            ForJobChecks.CheckArrayLength(arrayLength);
            return JobScheduler.Schedule(new Work<T>(jobData, arrayLength, innerloopBatchCount), dependsOn);
        }

        public static void Run<T>(this T jobData, int arrayLength) where T : struct, IJobParallelFor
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
}
