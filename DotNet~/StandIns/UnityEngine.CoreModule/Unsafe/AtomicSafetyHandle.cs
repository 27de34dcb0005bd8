// Mirrors: UnityCsReference 2022.3 Runtime/Export/Jobs/AtomicSafetyHandle.bindings.cs
// (the subset the stand-in containers need to share one safety record between struct copies).
// As in Unity, a handle is {versionNode pointer, version}: the node lives in unmanaged memory shared by every copy
// of a container, and Release bumps the node's version so that all older copies fail their checks.
// Public surface: Create, Release, IsDefaultValue, CheckReadAndThrow, CheckWriteAndThrow, CheckExistsAndThrow
// (enough to give a ConvertExistingDataToNativeArray view its own handle). The other real members the container
// stand-ins need (secondary version, static safety ids, ...) are internal: Unity.Collections reaches them through
// InternalsVisibleTo, and the package itself does not call them.
// Stand-in-only internals with no Unity counterpart (Unity does this natively): TrackedSlot, CheckDisposeAfter,
// TypeName, BeginDeferredRelease/EndDeferredRelease and the checks they call; the public members and the internal
// ones named above mirror the bindings file's signatures.
// Modelled: the "deallocated / invalidated" part of the safety system, a job copy's access as the scheduler
// restricts it (UnityStandIns.JobAccessRestriction: [ReadOnly] and [WriteOnly] job fields), and the job debugger's
// readers and writers (UnityStandIns.JobSafetyTracker: races between unsynced jobs, the main thread touching what an
// unsynced job uses). Deviation: a set Read or Write bit in a handle's version denies that access (Unity's bit
// encoding is native and not documented). A
// Dispose(JobHandle) release is deferred for job threads (see BeginDeferredRelease) so that the jobs it waits for
// keep working, as they do in Unity.
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Runtime.InteropServices;
using System.Threading;

namespace Unity.Collections.LowLevel.Unsafe
{
    /// <summary>Validates access to a native container's buffer (use after dispose, invalidated views).</summary>
    public struct AtomicSafetyHandle
    {
        // Unity's constants: low bits are permission flags, versions advance by VersionIncrement. Here a handle copy
        // with Read or Write set has that access denied (JobAccessRestriction sets them on a job's copy).
        internal const int Read = 1 << 0;
        internal const int Write = 1 << 1;
        internal const int Dispose = 1 << 2;
        internal const int TempVersion = 1 << 3;
        internal const int VersionIncrement = 1 << 4;
        internal const int VersionMask = ~(VersionIncrement - 1);

        // Stand-in flag, kept out of the version bits: this handle checks the node's secondary version.
        internal const int SecondaryFlag = TempVersion;

        // The version node's slot that is 1 while some unsynced job uses the container (JobSafetyTracker), so that
        // the main thread's checks look further only then.
        internal const int TrackedSlot = 4;

        [NativeDisableUnsafePtrRestriction]
        internal IntPtr versionNode;
        internal int version;
        internal int staticSafetyId;

        /// <summary>Creates a new handle that is valid until <see cref="Release"/> is called.</summary>
        public static unsafe AtomicSafetyHandle Create()
        {
            var node = SafetyNodePool.Rent();
            return new AtomicSafetyHandle { versionNode = node, version = Volatile.Read(ref ((int*)node)[0]) & VersionMask };
        }

        /// <summary>Invalidates this handle and every copy of it (and every secondary-version view of it).</summary>
        public static void Release(AtomicSafetyHandle handle)
        {
            CheckNotDefault(handle);
            if ((handle.version & SecondaryFlag) != 0)
                throw new InvalidOperationException("A secondary-version view of a safety handle can not be released; release the owner's handle.");
            if (!IsValid(handle))
                ThrowDeallocated(handle);
            ReleaseChecks(handle);
            unsafe
            {
                var node = (int*)handle.versionNode;
                Interlocked.Add(ref node[0], VersionIncrement);
                Interlocked.Add(ref node[1], VersionIncrement);
            }
            SafetyNodePool.Return(handle.versionNode);
        }

        // A container deallocated on the main thread may not be in use by an unsynced job; its records go either way.
        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void ReleaseChecks(in AtomicSafetyHandle handle)
        {
            CheckMainThreadAccess(handle, Dispose);
            UnityStandIns.JobSafetyTracker.Forget(handle.versionNode);
        }

        /// <summary>True for <c>default(AtomicSafetyHandle)</c> (a container that was never created).</summary>
        public static bool IsDefaultValue(in AtomicSafetyHandle handle)
        {
            return handle.versionNode == IntPtr.Zero && handle.version == 0;
        }

        /// <summary>Switches a copy of a handle to the secondary version (views such as NativeList.AsArray()).</summary>
        internal static void UseSecondaryVersion(ref AtomicSafetyHandle handle)
        {
            CheckNotDefault(handle);
            unsafe
            {
                var node = (int*)handle.versionNode;
                // A view keeps the access its owner's copy has (a [ReadOnly] list's AsArray() is read-only too).
                handle.version = (Volatile.Read(ref node[1]) & VersionMask) | SecondaryFlag | (handle.version & (Read | Write));
            }
        }

        /// <summary>Checks write access, then invalidates all secondary-version views (e.g. after a list resize).</summary>
        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        internal static void CheckWriteAndBumpSecondaryVersion(AtomicSafetyHandle handle)
        {
            CheckWriteAndThrow(handle);
            unsafe
            {
                Interlocked.Add(ref ((int*)handle.versionNode)[1], VersionIncrement);
            }
        }

        /// <summary>
        /// Throws <see cref="ObjectDisposedException"/> when the container was deallocated, and
        /// <see cref="InvalidOperationException"/> when this copy may not read it (a job's [WriteOnly] field).
        /// </summary>
        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        public static void CheckReadAndThrow(AtomicSafetyHandle handle)
        {
            if (!IsValid(handle))
                ThrowDeallocated(handle);
            if ((handle.version & Read) != 0)
                throw new InvalidOperationException($"The {ObjectName(handle)} has been declared as [WriteOnly] in the job, but you are reading from it.");
            CheckMainThreadAccess(handle, Read);
        }

        /// <summary>
        /// Throws <see cref="ObjectDisposedException"/> when the container was deallocated, and
        /// <see cref="InvalidOperationException"/> when this copy may not write it (a job's [ReadOnly] field).
        /// </summary>
        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        public static void CheckWriteAndThrow(AtomicSafetyHandle handle)
        {
            if (!IsValid(handle))
                ThrowDeallocated(handle);
            if ((handle.version & Write) != 0)
                throw new InvalidOperationException($"The {ObjectName(handle)} has been declared as [ReadOnly] in the job, but you are writing to it.");
            CheckMainThreadAccess(handle, Write);
        }

        // Outside jobs, a container some unsynced job uses may be read only if no job writes it, and written or
        // deallocated only if no job uses it (JobSafetyTracker).
        static unsafe void CheckMainThreadAccess(in AtomicSafetyHandle handle, int access)
        {
            if (Unity.Jobs.LowLevel.Unsafe.JobsUtility.IsExecutingJob)
                return;
            if (Volatile.Read(ref ((int*)handle.versionNode)[TrackedSlot]) != 0)
                UnityStandIns.JobSafetyTracker.CheckMainThread(handle, access);
        }

        /// <summary>
        /// Dispose(JobHandle): the container's dispose job (disposeJob, holding the handle in field) may be scheduled
        /// after inputDeps only if every unsynced job using the container is one of its dependencies.
        /// </summary>
        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        internal static void CheckDisposeAfter(AtomicSafetyHandle handle, Unity.Jobs.JobHandle inputDeps, Type disposeJob, string field)
        {
            if (IsValid(handle))
                UnityStandIns.JobScheduler.CheckDisposeJob(handle, disposeJob, field, inputDeps);
        }

        /// <summary>The container type named by a static safety id, for error messages.</summary>
        internal static string TypeName(int staticSafetyId)
        {
            return ObjectName(new AtomicSafetyHandle { staticSafetyId = staticSafetyId });
        }

        /// <summary>Throws <see cref="ObjectDisposedException"/> when the handle was released.</summary>
        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        public static void CheckExistsAndThrow(in AtomicSafetyHandle handle)
        {
            if (!IsValid(handle))
                throw new ObjectDisposedException(ObjectName(handle), "The NativeArray has been disposed, it is not allowed to access it");
        }

        /// <summary>Throws when the handle can not be deallocated (already released).</summary>
        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        internal static void CheckDeallocateAndThrow(AtomicSafetyHandle handle)
        {
            if (!IsValid(handle))
                ThrowDeallocated(handle);
            CheckMainThreadAccess(handle, Dispose);
        }

        /// <summary>Throws when the secondary data pointer (NativeList.AsArray) may not be taken.</summary>
        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        internal static void CheckGetSecondaryDataPointerAndThrow(AtomicSafetyHandle handle)
        {
            if (!IsValid(handle))
                ThrowDeallocated(handle);
        }

        /// <summary>True while the handle (and, for a secondary view, its secondary version) is still current.</summary>
        internal static bool IsHandleValid(in AtomicSafetyHandle handle)
        {
            return IsValid(handle);
        }

        /// <summary>Allocates an id under which the owner type's name is reported in safety errors.</summary>
        internal static int NewStaticSafetyId<T>()
        {
            lock (s_TypeNames)
            {
                s_TypeNames.Add(typeof(T).ToString());
                return s_TypeNames.Count;
            }
        }

        /// <summary>Associates a static safety id (see <see cref="NewStaticSafetyId{T}"/>) with a handle.</summary>
        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        internal static void SetStaticSafetyId(ref AtomicSafetyHandle handle, int staticSafetyId)
        {
            handle.staticSafetyId = staticSafetyId;
        }

        static readonly List<string> s_TypeNames = new List<string>();

        static unsafe bool IsValid(in AtomicSafetyHandle handle)
        {
            if (handle.versionNode == IntPtr.Zero)
                return false;
            var node = (int*)handle.versionNode;
            bool secondary = (handle.version & SecondaryFlag) != 0;
            int current = secondary ? Volatile.Read(ref node[1]) : Volatile.Read(ref node[0]);
            int expected = handle.version & VersionMask;
            if ((current & VersionMask) == expected)
                return true;
            // Dispose(JobHandle) released the handle for the main thread; jobs keep access until the dispose job ran.
            if (Unity.Jobs.LowLevel.Unsafe.JobsUtility.IsExecutingJob)
            {
                int grace = secondary ? Volatile.Read(ref node[3]) : Volatile.Read(ref node[2]);
                return grace != 0 && (grace & VersionMask) == expected;
            }
            return false;
        }

        /// <summary>
        /// Stand-in for Release as done by Dispose(JobHandle): every access outside jobs fails from now on, while
        /// jobs (which in Unity own their own view of the handle) keep access until <see cref="EndDeferredRelease"/>.
        /// </summary>
        internal static unsafe void BeginDeferredRelease(AtomicSafetyHandle handle)
        {
            CheckNotDefault(handle);
            if (!IsValid(handle))
                ThrowDeallocated(handle);
            ForgetJobs(handle.versionNode);
            var node = (int*)handle.versionNode;
            Volatile.Write(ref node[2], (Volatile.Read(ref node[0]) & VersionMask) | 1);
            Volatile.Write(ref node[3], (Volatile.Read(ref node[1]) & VersionMask) | 1);
            Interlocked.Add(ref node[0], VersionIncrement);
            Interlocked.Add(ref node[1], VersionIncrement);
        }

        /// <summary>Ends the grace period of <see cref="BeginDeferredRelease"/> and recycles the node.</summary>
        internal static unsafe void EndDeferredRelease(AtomicSafetyHandle handle)
        {
            ForgetJobs(handle.versionNode);
            var node = (int*)handle.versionNode;
            Volatile.Write(ref node[2], 0);
            Volatile.Write(ref node[3], 0);
            SafetyNodePool.Return(handle.versionNode);
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void ForgetJobs(IntPtr versionNode)
        {
            UnityStandIns.JobSafetyTracker.Forget(versionNode);
        }

        static string ObjectName(in AtomicSafetyHandle handle)
        {
            if (handle.staticSafetyId > 0)
            {
                lock (s_TypeNames)
                {
                    if (handle.staticSafetyId <= s_TypeNames.Count)
                        return s_TypeNames[handle.staticSafetyId - 1];
                }
            }
            return "native container";
        }

        static void CheckNotDefault(in AtomicSafetyHandle handle)
        {
            if (handle.versionNode == IntPtr.Zero)
                throw new InvalidOperationException("The AtomicSafetyHandle is the default value: the container was never created or its safety handle was never set.");
        }

        static void ThrowDeallocated(in AtomicSafetyHandle handle)
        {
            if (handle.versionNode == IntPtr.Zero)
                throw new InvalidOperationException($"The {ObjectName(handle)} has no valid safety handle: it was never created (default value) or was created without one.");
            string name = ObjectName(handle);
            if ((handle.version & SecondaryFlag) != 0)
                throw new ObjectDisposedException(name, $"The {name} has been deallocated, it is not allowed to access it (it was a view, e.g. NativeList.AsArray(), invalidated by a change of its owner's length or capacity, or by its disposal).");
            throw new ObjectDisposedException(name, $"The {name} has been deallocated, it is not allowed to access it");
        }

        /// <summary>
        /// Version nodes (five ints: primary and secondary version, their job grace versions, the tracked flag) in unmanaged memory. Nodes are recycled but never
        /// freed, and their versions only ever grow, so a stale handle stays invalid after its node is reused.
        /// </summary>
        static class SafetyNodePool
        {
            static readonly Stack<IntPtr> s_Free = new Stack<IntPtr>();

            internal static IntPtr Rent()
            {
                lock (s_Free)
                {
                    if (s_Free.Count > 0)
                        return s_Free.Pop();
                }
                // [0] primary version, [1] secondary version, [2]/[3] versions still granted to jobs (0: none),
                // [4] (TrackedSlot) 1 while an unsynced job uses the container.
                var node = Marshal.AllocHGlobal(5 * sizeof(int));
                unsafe
                {
                    ((int*)node)[0] = VersionIncrement;
                    ((int*)node)[1] = VersionIncrement;
                    ((int*)node)[2] = 0;
                    ((int*)node)[3] = 0;
                    ((int*)node)[TrackedSlot] = 0;
                }
                return node;
            }

            internal static void Return(IntPtr node)
            {
                lock (s_Free)
                    s_Free.Push(node);
            }
        }
    }
}
