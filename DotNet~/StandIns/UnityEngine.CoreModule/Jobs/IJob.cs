// Mirrors: UnityCsReference 2022.3 Runtime/Jobs/Managed/IJob.cs (IJob, IJobExtensions.Schedule/Run).
// The job struct is copied when scheduled (as in Unity) and executed on a worker thread of the stand-in scheduler.
using Unity.Jobs.LowLevel.Unsafe;
using UnityStandIns;

namespace Unity.Jobs
{
    /// <summary>A job that runs Execute once.</summary>
    public interface IJob
    {
        void Execute();
    }

    public static class IJobExtensions
    {
        sealed class Work<T> : SingleJobWork where T : struct, IJob
        {
            T m_Data;

            internal Work(T data)
            {
                m_Data = data;
                Restrict(ref m_Data);
            }

            internal override void Run() => m_Data.Execute();
        }

        public static JobHandle Schedule<T>(this T jobData, JobHandle dependsOn = new JobHandle()) where T : struct, IJob
        {
            return JobScheduler.Schedule(new Work<T>(jobData), dependsOn);
        }

        public static void Run<T>(this T jobData) where T : struct, IJob
        {
            JobAccessRestriction.ApplyForRun(ref jobData);
            bool wasExecuting = JobsUtility.s_IsExecutingJob;
            JobsUtility.s_IsExecutingJob = true;
            try
            {
                jobData.Execute();
            }
            finally
            {
                JobsUtility.s_IsExecutingJob = wasExecuting;
            }
        }
    }
}
