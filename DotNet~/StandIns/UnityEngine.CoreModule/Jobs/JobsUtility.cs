// Mirrors: UnityCsReference 2022.3 Runtime/Jobs/ScriptBindings/Jobs.bindings.cs (JobsUtility: JobWorkerCount,
// JobWorkerMaximumCount; IsExecutingJob is kept internal because the package does not use it).
using System;
using UnityStandIns;

namespace Unity.Jobs.LowLevel.Unsafe
{
    /// <summary>Job-system settings.</summary>
    public static class JobsUtility
    {
        [ThreadStatic]
        internal static bool s_IsExecutingJob;

        // Default worker count, as in Unity: one thread per logical core minus the main thread, at least 1.
        internal static readonly int DefaultWorkerCount = Math.Max(1, Environment.ProcessorCount - 1);

        /// <summary>True on a thread that is currently executing job code (Schedule'd or Run).</summary>
        internal static bool IsExecutingJob => s_IsExecutingJob;

        /// <summary>
        /// The most worker threads the job system can use. Deviation: Unity derives it from the hardware only;
        /// the stand-in allows at least 4 so multi-worker behaviour is exercised on small CI machines too.
        /// </summary>
        public static int JobWorkerMaximumCount => Math.Max(4, Environment.ProcessorCount - 1);

        /// <summary>Number of worker threads jobs are spread over (0: jobs only run inside JobHandle.Complete).</summary>
        public static int JobWorkerCount
        {
            get { return JobScheduler.ActiveWorkerCount; }
            set
            {
                int maximum = JobWorkerMaximumCount;
                if (value < 0 || value > maximum)
                    throw new ArgumentOutOfRangeException("JobWorkerCount", $"Invalid JobWorkerCount {value} must be in the range 0 -> {maximum}");
                JobScheduler.SetActiveWorkerCount(value);
            }
        }
    }
}
