// Stand-in only: the job debugger's readers and writers (native code in Unity). Each scheduled job is recorded as
// the writer or a reader of every container its fields hold (JobAccessRestriction lists them with the access the job
// keeps) until the job is synced: JobHandle.Complete on its handle or on one that depends on it, whether or not it has
// already run. Meanwhile, as in Unity:
// - scheduling (or running) a job that writes a container an unsynced job reads or writes, or reads one an unsynced
//   job writes, throws InvalidOperationException unless that job is a dependency of the new one;
// - one job holding the same container twice, once writable, throws (aliasing);
// - reading on the main thread a container an unsynced job writes, or writing or disposing one an unsynced job
//   reads or writes, throws InvalidOperationException naming the job to complete; Dispose(JobHandle) is checked as the
//   scheduling of its dispose job, which writes the container (JobScheduler.CheckDisposeJob).
// Fields marked [NativeDisableContainerSafetyRestriction] are not tracked, as in Unity. Deviation: a job scheduled or
// run from inside a job (Unity schedules from the main thread; what its debugger does there is not documented) is not
// tracked. The check is decided by
// the order of calls alone, never by whether a job happened to run already, so it is deterministic. Compiled only
// with ENABLE_UNITY_COLLECTIONS_CHECKS (the containers' checks that call it are [Conditional]).
using System;
using System.Collections.Generic;
using System.Threading;
using Unity.Collections.LowLevel.Unsafe;

namespace UnityStandIns
{
    internal static class JobSafetyTracker
    {
        sealed class User
        {
            internal JobNode Job;
            internal string Field;
        }

        sealed class Record
        {
            internal User Writer;
            internal readonly List<User> Readers = new List<User>();

            internal bool IsEmpty => Writer == null && Readers.Count == 0;
        }

        static readonly object s_Lock = new object();
        static readonly Dictionary<IntPtr, Record> s_Records = new Dictionary<IntPtr, Record>();

        /// <summary>Throws when a job with these accesses, after dependency (null: none), would race an unsynced job.</summary>
        internal static void CheckSchedule(Type jobType, List<HandleAccess> accesses, JobNode dependency)
        {
            for (int i = 0; i < accesses.Count; i++)
            {
                for (int j = i + 1; j < accesses.Count; j++)
                {
                    var a = accesses[i];
                    var b = accesses[j];
                    if (a.Node != b.Node || (!a.Writes && !b.Writes))
                        continue;
                    var writable = a.Writes ? a : b;
                    var other = a.Writes ? b : a;
                    string type = AtomicSafetyHandle.TypeName(writable.StaticSafetyId);
                    throw new InvalidOperationException($"The writeable {type} {writable.Field} is the same {type} as {other.Field}, two containers may not be the same (aliasing).");
                }
            }
            lock (s_Lock)
            {
                if (s_Records.Count == 0)
                    return;
                HashSet<JobNode> ancestors = null;
                foreach (var access in accesses)
                {
                    if (!s_Records.TryGetValue(access.Node, out var record))
                        continue;
                    ancestors ??= Ancestors(dependency);
                    string type = AtomicSafetyHandle.TypeName(access.StaticSafetyId);
                    string verb = access.Writes ? "writes to" : "reads from";
                    if (record.Writer != null && !ancestors.Contains(record.Writer.Job))
                        throw Conflict(record.Writer, "writes to", type, jobType.ToString(), verb, access.Field);
                    if (!access.Writes)
                        continue;
                    foreach (var reader in record.Readers)
                    {
                        if (!ancestors.Contains(reader.Job))
                            throw Conflict(reader, "reads from", type, jobType.ToString(), verb, access.Field);
                    }
                }
            }
        }

        /// <summary>Records a scheduled job as the writer or a reader of each container it holds.</summary>
        internal static void Register(JobNode job, List<HandleAccess> accesses)
        {
            lock (s_Lock)
            {
                foreach (var access in accesses)
                {
                    if (!s_Records.TryGetValue(access.Node, out var record))
                    {
                        record = new Record();
                        s_Records.Add(access.Node, record);
                    }
                    var user = new User { Job = job, Field = access.Field };
                    // The new job depends on every unsynced user (CheckSchedule), so it stands for them from now on.
                    if (access.Writes)
                    {
                        Drop(record.Writer);
                        foreach (var reader in record.Readers)
                            Drop(reader);
                        record.Writer = user;
                        record.Readers.Clear();
                    }
                    else
                        record.Readers.Add(user);
                    Interlocked.Increment(ref job.RecordCount);
                    SetTracked(access.Node, true);
                }
            }
        }

        /// <summary>Forgets a synced job's accesses.</summary>
        internal static void Sync(JobNode job, List<HandleAccess> accesses)
        {
            lock (s_Lock)
            {
                foreach (var access in accesses)
                {
                    if (!s_Records.TryGetValue(access.Node, out var record))
                        continue;
                    if (record.Writer != null && record.Writer.Job == job)
                    {
                        Drop(record.Writer);
                        record.Writer = null;
                    }
                    for (int i = record.Readers.Count - 1; i >= 0; i--)
                    {
                        if (record.Readers[i].Job != job)
                            continue;
                        Drop(record.Readers[i]);
                        record.Readers.RemoveAt(i);
                    }
                    if (record.IsEmpty)
                    {
                        s_Records.Remove(access.Node);
                        SetTracked(access.Node, false);
                    }
                }
            }
        }

        /// <summary>
        /// The main thread's access to a container some unsynced job uses (the version node's tracked flag is set):
        /// throws when a job writes it, or for a write or a deallocation, when a job reads it.
        /// </summary>
        internal static void CheckMainThread(in AtomicSafetyHandle handle, int access)
        {
            User user = null;
            string userVerb = null;
            lock (s_Lock)
            {
                if (!s_Records.TryGetValue(handle.versionNode, out var record))
                    return;
                if (record.Writer != null)
                {
                    user = record.Writer;
                    userVerb = "writes to";
                }
                else if (access != AtomicSafetyHandle.Read && record.Readers.Count > 0)
                {
                    user = record.Readers[0];
                    userVerb = "reads from";
                }
            }
            if (user == null)
                return;
            string type = AtomicSafetyHandle.TypeName(handle.staticSafetyId);
            string action = access == AtomicSafetyHandle.Read ? "read from" : access == AtomicSafetyHandle.Write ? "write to" : "deallocate";
            throw new InvalidOperationException($"The previously scheduled job {user.Job.Name} {userVerb} the {type} {user.Field}. You must call JobHandle.Complete() on the job {user.Job.Name}, before you can {action} the {type} safely.");
        }

        /// <summary>A released container's records go (its version node may be reused by a new container).</summary>
        internal static void Forget(IntPtr versionNode)
        {
            lock (s_Lock)
            {
                if (!s_Records.TryGetValue(versionNode, out var record))
                    return;
                Drop(record.Writer);
                foreach (var reader in record.Readers)
                    Drop(reader);
                s_Records.Remove(versionNode);
                SetTracked(versionNode, false);
            }
        }

        // A record stops naming a job (under s_Lock).
        static void Drop(User user)
        {
            if (user != null)
                Interlocked.Decrement(ref user.Job.RecordCount);
        }

        static InvalidOperationException Conflict(User user, string userVerb, string type, string jobName, string verb, string field)
        {
            return new InvalidOperationException($"The previously scheduled job {user.Job.Name} {userVerb} the {type} {user.Field}. You are trying to schedule a new job {jobName}, which {verb} the same {type} (via {field}). To guarantee safety, you must include {user.Job.Name} as a dependency of the newly scheduled job.");
        }

        // The job and every unsynced job it depends on, directly or not.
        static HashSet<JobNode> Ancestors(JobNode job)
        {
            var result = new HashSet<JobNode>();
            if (job == null)
                return result;
            var stack = new Stack<JobNode>();
            stack.Push(job);
            while (stack.Count > 0)
            {
                var node = stack.Pop();
                if (!result.Add(node))
                    continue;
                var dependencies = node.Dependencies;
                if (dependencies == null)
                    continue;
                foreach (var dependency in dependencies)
                    stack.Push(dependency);
            }
            return result;
        }

        static unsafe void SetTracked(IntPtr versionNode, bool tracked)
        {
            Volatile.Write(ref ((int*)versionNode)[AtomicSafetyHandle.TrackedSlot], tracked ? 1 : 0);
        }
    }
}
