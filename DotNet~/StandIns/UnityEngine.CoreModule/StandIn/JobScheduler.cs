// Stand-in only: the job system runtime behind JobHandle and the IJob* extension methods (in Unity it is native code).
// Jobs run on a small pool of worker threads once all their dependencies completed; a thread waiting in
// JobHandle.Complete executes queued work itself, so Complete never deadlocks (not even with zero workers or when
// called from inside a job). Exceptions thrown by a job are stored on its node, passed on to the jobs that depend
// on it, and rethrown by JobHandle.Complete.
using System;
using System.Collections.Generic;
using System.Runtime.ExceptionServices;
using System.Threading;
using Unity.Jobs;
using Unity.Jobs.LowLevel.Unsafe;

namespace UnityStandIns
{
    /// <summary>What one scheduled job does once its dependencies completed.</summary>
    internal abstract class JobWork
    {
        /// <summary>The job struct's type (null for a combined handle), for the safety system's messages.</summary>
        internal Type JobType;

        /// <summary>The safety handles of the job's copy and the access it keeps (JobAccessRestriction).</summary>
        internal List<HandleAccess> Accesses;

        /// <summary>Restricts the job's copy as Unity's scheduler does and lists its handles.</summary>
        protected void Restrict<T>(ref T data) where T : struct
        {
            JobType = typeof(T);
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            if (JobAccessRestriction.HasHandles<T>())
                Accesses = new List<HandleAccess>();
#endif
            JobAccessRestriction.Apply(ref data, Accesses);
        }

        /// <summary>Called once when the job becomes ready; returns how many runners to start (0: nothing to do).</summary>
        internal abstract int Begin(int workerCount);

        /// <summary>Executed by each runner (possibly concurrently).</summary>
        internal abstract void Run();
    }

    /// <summary>A job whose Execute runs once.</summary>
    internal abstract class SingleJobWork : JobWork
    {
        internal override int Begin(int workerCount) => 1;
    }

    /// <summary>A parallel-for job: [0, length) split into batches that runners take in order.</summary>
    internal abstract class ParallelForJobWork : JobWork
    {
        readonly int m_BatchSize;
        readonly bool m_SingleRunner;
        int m_Length;
        int m_BatchCount;
        int m_NextBatch;

        protected ParallelForJobWork(int innerloopBatchCount, bool singleRunner)
        {
            m_BatchSize = Math.Max(1, innerloopBatchCount);
            m_SingleRunner = singleRunner;
        }

        /// <summary>The iteration count, read when the job starts (IJobParallelForDefer reads its list here).</summary>
        protected abstract int GetLength();

        /// <summary>Runs Execute(i) for every i in [begin, end).</summary>
        protected abstract void ExecuteRange(int begin, int end);

        internal override int Begin(int workerCount)
        {
            m_Length = GetLength();
            if (m_Length < 0)
                throw new ArgumentOutOfRangeException("arrayLength", $"arrayLength {m_Length} must be >= 0");
            m_BatchCount = (int)(((long)m_Length + m_BatchSize - 1) / m_BatchSize);
            m_NextBatch = 0;
            if (m_BatchCount == 0)
                return 0;
            return m_SingleRunner ? 1 : Math.Max(1, Math.Min(m_BatchCount, workerCount));
        }

        internal override void Run()
        {
            while (true)
            {
                int batch = Interlocked.Increment(ref m_NextBatch) - 1;
                if (batch >= m_BatchCount)
                    return;
                int begin = batch * m_BatchSize;
                int end = (int)Math.Min((long)begin + m_BatchSize, m_Length);
                ExecuteRange(begin, end);
            }
        }
    }

    /// <summary>The first exception of a job, shared with every job that (transitively) depends on it.</summary>
    internal sealed class JobFault
    {
        internal readonly ExceptionDispatchInfo Info;
        internal volatile bool Observed;

        internal JobFault(Exception exception)
        {
            Info = ExceptionDispatchInfo.Capture(exception);
        }
    }

    internal sealed class JobNode
    {
        internal readonly ulong Id;
        // Dropped when the job finished: the safety system may keep the node longer (until it is synced), not its data.
        JobWork m_Work;
        readonly Type m_JobType;
        readonly List<HandleAccess> m_Accesses;
        int m_Pending = 1; // one token held by the scheduler until all dependencies are registered
        int m_RunnersLeft;
        List<JobNode> m_Continuations = new List<JobNode>();
        volatile bool m_Completed;
        JobFault m_Fault;

        // The safety system's view (main thread only, under JobScheduler's node lock): the unsynced jobs this one
        // depends on directly, and whether JobHandle.Complete has synced it (see JobSafetyTracker).
        internal List<JobNode> Dependencies;
        internal bool Synced;

        internal JobNode(ulong id, JobWork work)
        {
            Id = id;
            m_Work = work;
            m_JobType = work?.JobType;
            m_Accesses = work?.Accesses;
        }

        internal string Name => m_JobType?.ToString() ?? "JobHandle.CombineDependencies";

        internal List<HandleAccess> Accesses => m_Accesses;

        // How many containers' records name this job as their writer or a reader (JobSafetyTracker, under its lock).
        internal int RecordCount;

        // True while the job is recorded as a container's reader or writer.
        internal bool IsTracked => !Synced && Volatile.Read(ref RecordCount) > 0;

        internal bool IsCompleted => m_Completed;
        internal JobFault Fault => Volatile.Read(ref m_Fault);

        internal void SetFault(JobFault fault)
        {
            Interlocked.CompareExchange(ref m_Fault, fault, null);
        }

        /// <summary>Registers this node as a continuation of <paramref name="dependency"/>; false if it already completed.</summary>
        internal bool AddContinuation(JobNode dependency)
        {
            lock (dependency)
            {
                if (dependency.m_Continuations == null)
                    return false;
                Interlocked.Increment(ref m_Pending);
                dependency.m_Continuations.Add(this);
                return true;
            }
        }

        internal void ReleaseDependency()
        {
            if (Interlocked.Decrement(ref m_Pending) == 0)
                Start();
        }

        void Start()
        {
            int runners = 0;
            if (m_Work != null)
            {
                // The scheduler's own look at the job (a deferred list's length) is job-side access, whichever thread
                // released the last dependency.
                bool wasExecuting = JobsUtility.s_IsExecutingJob;
                JobsUtility.s_IsExecutingJob = true;
                try
                {
                    runners = m_Work.Begin(JobScheduler.ActiveWorkerCount);
                }
                catch (Exception e)
                {
                    SetFault(new JobFault(e));
                    runners = 0;
                }
                finally
                {
                    JobsUtility.s_IsExecutingJob = wasExecuting;
                }
            }
            if (runners == 0)
            {
                Finish();
                return;
            }
            m_RunnersLeft = runners;
            for (int i = 0; i < runners; i++)
                JobScheduler.Enqueue(this);
        }

        /// <summary>Executes one runner of this job on the calling thread.</summary>
        internal void RunRunner()
        {
            bool wasExecuting = JobsUtility.s_IsExecutingJob;
            JobsUtility.s_IsExecutingJob = true;
            try
            {
                m_Work.Run();
            }
            catch (Exception e)
            {
                SetFault(new JobFault(e));
            }
            finally
            {
                JobsUtility.s_IsExecutingJob = wasExecuting;
            }
            if (Interlocked.Decrement(ref m_RunnersLeft) == 0)
                Finish();
        }

        void Finish()
        {
            List<JobNode> continuations;
            lock (this)
            {
                continuations = m_Continuations;
                m_Continuations = null;
                m_Completed = true;
                m_Work = null;
            }
            JobScheduler.OnCompleted(this);
            JobScheduler.WakeWaiters();
            var fault = Fault;
            foreach (var next in continuations)
            {
                if (fault != null)
                    next.SetFault(fault);
                next.ReleaseDependency();
            }
        }
    }

    internal static class JobScheduler
    {
        static readonly object s_Lock = new object();
        static readonly Queue<JobNode> s_Queue = new Queue<JobNode>();
        static readonly List<Thread> s_Workers = new List<Thread>();
        static readonly Dictionary<ulong, JobNode> s_Nodes = new Dictionary<ulong, JobNode>();
        // Jobs the safety system still needs (tracked, or depending on a tracked one), by id; under s_Nodes' lock.
        static readonly Dictionary<ulong, JobNode> s_Unsynced = new Dictionary<ulong, JobNode>();
        static int s_SweepAt = 1024;
        static ulong s_NextId;
        static int s_ActiveWorkers = JobsUtility.DefaultWorkerCount;
        static int s_Incomplete;
        static int s_Waiters; // threads sleeping in WaitFor, guarded by s_Lock

        internal static int ActiveWorkerCount => Volatile.Read(ref s_ActiveWorkers);

        internal static int IncompleteJobCount => Volatile.Read(ref s_Incomplete);

        internal static void SetActiveWorkerCount(int count)
        {
            lock (s_Lock)
            {
                s_ActiveWorkers = count;
                Monitor.PulseAll(s_Lock);
            }
        }

        internal static JobHandle Schedule(JobWork work, JobHandle dependsOn)
        {
            JobNode node;
            lock (s_Nodes)
            {
                var dependency = FindUnsynced(dependsOn);
                // Unity schedules jobs from the main thread only; a job the stand-in lets a job schedule works on its
                // scheduler's containers and is not tracked.
                if (JobsUtility.IsExecutingJob)
                    work.Accesses = null;
                if (work.Accesses != null && work.Accesses.Count > 0)
                    JobSafetyTracker.CheckSchedule(work.JobType, work.Accesses, dependency);
                node = CreateNode(work);
                if (dependency != null)
                    node.Dependencies = new List<JobNode> { dependency };
                if (work.Accesses != null && work.Accesses.Count > 0)
                    JobSafetyTracker.Register(node, work.Accesses);
            }
            AddDependency(node, dependsOn);
            node.ReleaseDependency();
            return new JobHandle { jobGroup = node.Id };
        }

        internal static JobHandle Combine(JobHandle[] dependencies, int count)
        {
            JobNode node;
            lock (s_Nodes)
            {
                node = CreateNode(null);
                for (int i = 0; i < count; i++)
                {
                    var dependency = FindUnsynced(dependencies[i]);
                    if (dependency == null)
                        continue;
                    node.Dependencies ??= new List<JobNode>();
                    node.Dependencies.Add(dependency);
                }
            }
            for (int i = 0; i < count; i++)
                AddDependency(node, dependencies[i]);
            node.ReleaseDependency();
            return new JobHandle { jobGroup = node.Id };
        }

        /// <summary>Run: throws when the job would race an unsynced scheduled job (it depends on none).</summary>
        internal static void CheckRun(Type jobType, List<HandleAccess> accesses)
        {
            if (accesses.Count == 0)
                return;
            lock (s_Nodes)
                JobSafetyTracker.CheckSchedule(jobType, accesses, null);
        }

        /// <summary>
        /// Dispose(JobHandle): the check Unity makes when it schedules the dispose job (disposeJob, which writes the
        /// container through its field) after dependsOn; the stand-in releases the handle before scheduling it.
        /// </summary>
        internal static void CheckDisposeJob(in Unity.Collections.LowLevel.Unsafe.AtomicSafetyHandle handle, Type disposeJob,
            string field, JobHandle dependsOn)
        {
            var accesses = new List<HandleAccess>
            {
                new HandleAccess
                {
                    Node = handle.versionNode, Reads = true, Writes = true, Field = disposeJob.Name + "." + field,
                    StaticSafetyId = handle.staticSafetyId,
                },
            };
            lock (s_Nodes)
                JobSafetyTracker.CheckSchedule(disposeJob, accesses, FindUnsynced(dependsOn));
        }

        /// <summary>The job behind a handle while the safety system still needs it (null otherwise).</summary>
        internal static JobNode FindUnsynced(JobHandle handle)
        {
            if (handle.jobGroup == 0)
                return null;
            lock (s_Nodes)
                return s_Unsynced.TryGetValue(handle.jobGroup, out var node) ? node : null;
        }

        // Under s_Nodes' lock.
        static JobNode CreateNode(JobWork work)
        {
            var node = new JobNode(++s_NextId, work);
            s_Nodes.Add(node.Id, node);
            if (s_Unsynced.Count >= s_SweepAt)
                Sweep();
            s_Unsynced.Add(node.Id, node);
            Interlocked.Increment(ref s_Incomplete);
            return node;
        }

        // Drops the jobs the safety system no longer needs: neither tracked nor depending on a tracked job (a job's
        // dependencies are fixed when it is scheduled and only ever get synced, so such a job never matters again).
        // Ids grow with scheduling, so dependencies come before their dependents. Under s_Nodes' lock.
        static void Sweep()
        {
            var ids = new List<ulong>(s_Unsynced.Keys);
            ids.Sort();
            var needed = new HashSet<JobNode>();
            foreach (var id in ids)
            {
                var node = s_Unsynced[id];
                if (node.Dependencies != null)
                {
                    node.Dependencies.RemoveAll(d => !needed.Contains(d));
                    if (node.Dependencies.Count == 0)
                        node.Dependencies = null;
                }
                if (node.IsTracked || node.Dependencies != null)
                    needed.Add(node);
                else
                    s_Unsynced.Remove(id);
            }
            s_SweepAt = Math.Max(1024, 2 * s_Unsynced.Count);
        }

        // JobHandle.Complete gives the main thread back every container the job and its dependencies used.
        static void Sync(JobHandle handle)
        {
            lock (s_Nodes)
            {
                if (!s_Unsynced.TryGetValue(handle.jobGroup, out var first))
                    return;
                var stack = new Stack<JobNode>();
                stack.Push(first);
                while (stack.Count > 0)
                {
                    var node = stack.Pop();
                    if (node.Synced)
                        continue;
                    node.Synced = true;
                    s_Unsynced.Remove(node.Id);
                    if (node.Accesses != null && node.Accesses.Count > 0)
                        JobSafetyTracker.Sync(node, node.Accesses);
                    if (node.Dependencies != null)
                    {
                        foreach (var dependency in node.Dependencies)
                            stack.Push(dependency);
                        node.Dependencies = null;
                    }
                }
            }
        }

        static void AddDependency(JobNode node, JobHandle dependency)
        {
            var dep = Find(dependency);
            if (dep == null)
                return;
            if (!node.AddContinuation(dep) && dep.Fault != null)
                node.SetFault(dep.Fault);
        }

        static JobNode Find(JobHandle handle)
        {
            if (handle.jobGroup == 0)
                return null;
            lock (s_Nodes)
                return s_Nodes.TryGetValue(handle.jobGroup, out var node) ? node : null;
        }

        internal static void OnCompleted(JobNode node)
        {
            if (node.Fault == null)
            {
                lock (s_Nodes)
                    s_Nodes.Remove(node.Id);
            }
            Interlocked.Decrement(ref s_Incomplete);
        }

        internal static bool IsCompleted(JobHandle handle)
        {
            var node = Find(handle);
            return node == null || node.IsCompleted;
        }

        /// <summary>Waits for the job (helping with queued work meanwhile), then rethrows its exception, if any.</summary>
        internal static void Complete(JobHandle handle)
        {
            var node = Find(handle);
            if (node != null)
                WaitFor(node);
            Sync(handle);
            if (node == null)
                return;
            var fault = node.Fault;
            if (fault != null)
            {
                lock (s_Nodes)
                    s_Nodes.Remove(node.Id);
                fault.Observed = true;
                fault.Info.Throw();
            }
        }

        // A thread in Complete runs queued work until its job is done, and sleeps only while there is none: it
        // wakes as soon as a job is queued or any job finishes (WakeWaiters), as Unity's main thread picks up work
        // the moment it becomes ready, not on a polling period.
        static void WaitFor(JobNode node)
        {
            while (!node.IsCompleted)
            {
                JobNode work;
                lock (s_Lock)
                {
                    while (s_Queue.Count == 0 && !node.IsCompleted)
                    {
                        s_Waiters++;
                        try
                        {
                            Monitor.Wait(s_Lock);
                        }
                        finally
                        {
                            s_Waiters--;
                        }
                    }
                    if (s_Queue.Count == 0)
                        return;
                    work = s_Queue.Dequeue();
                }
                work.RunRunner();
            }
        }

        /// <summary>Wakes the threads waiting in Complete (called when a job finishes) so they recheck their job.</summary>
        internal static void WakeWaiters()
        {
            lock (s_Lock)
            {
                if (s_Waiters > 0)
                    Monitor.PulseAll(s_Lock);
            }
        }

        internal static void Enqueue(JobNode node)
        {
            lock (s_Lock)
            {
                EnsureWorkers();
                s_Queue.Enqueue(node);
                // Pulse would wake one thread, which may be a waiter in Complete rather than a worker: with waiters,
                // or with workers beyond the active count that only go back to sleep, every one is woken.
                if (s_Workers.Count > s_ActiveWorkers || s_Waiters > 0)
                    Monitor.PulseAll(s_Lock);
                else
                    Monitor.Pulse(s_Lock);
            }
        }

        static bool TryDequeue(out JobNode node)
        {
            lock (s_Lock)
            {
                if (s_Queue.Count > 0)
                {
                    node = s_Queue.Dequeue();
                    return true;
                }
            }
            node = null;
            return false;
        }

        static void EnsureWorkers()
        {
            while (s_Workers.Count < s_ActiveWorkers)
            {
                int index = s_Workers.Count;
                var thread = new Thread(() => WorkerLoop(index))
                {
                    IsBackground = true,
                    Name = $"Job.Worker {index}",
                };
                s_Workers.Add(thread);
                thread.Start();
            }
        }

        static void WorkerLoop(int index)
        {
            while (true)
            {
                JobNode node;
                lock (s_Lock)
                {
                    while (s_Queue.Count == 0 || index >= s_ActiveWorkers)
                        Monitor.Wait(s_Lock);
                    node = s_Queue.Dequeue();
                }
                node.RunRunner();
            }
        }

        /// <summary>Runs/waits until no scheduled job is incomplete; false on timeout.</summary>
        internal static bool WaitForIdle(int timeoutMilliseconds)
        {
            var deadline = DateTime.UtcNow.AddMilliseconds(timeoutMilliseconds);
            while (Volatile.Read(ref s_Incomplete) > 0)
            {
                if (TryDequeue(out var work))
                {
                    work.RunRunner();
                    continue;
                }
                if (DateTime.UtcNow > deadline)
                    return false;
                Thread.Sleep(1);
            }
            return true;
        }

        /// <summary>Exceptions of completed jobs that no JobHandle.Complete rethrew; forgets those jobs.</summary>
        internal static List<Exception> TakeUnobservedExceptions()
        {
            var result = new List<Exception>();
            var seen = new HashSet<JobFault>();
            lock (s_Nodes)
            {
                var done = new List<ulong>();
                foreach (var pair in s_Nodes)
                {
                    var node = pair.Value;
                    if (!node.IsCompleted || node.Fault == null)
                        continue;
                    done.Add(pair.Key);
                    if (!node.Fault.Observed && seen.Add(node.Fault))
                        result.Add(node.Fault.Info.SourceException);
                }
                foreach (var id in done)
                    s_Nodes.Remove(id);
            }
            foreach (var fault in seen)
                fault.Observed = true;
            return result;
        }
    }
}
