// Stand-in only: what Unity's native scheduler does to a job's copy before the job runs (JobsUtility.Schedule, for
// Schedule and Run alike): every safety handle the copy holds under a [ReadOnly] field loses write access, and under
// a [WriteOnly] field loses read access, so that a job writing a container it declared read-only fails the container's
// own CheckWriteAndThrow ("has been declared as [ReadOnly] in the job, but you are writing to it"). As in Unity the
// attribute reaches containers nested in plain struct fields (Unity Physics' [ReadOnly] CollisionWorld holds its
// bodies' arrays), a field marked [NativeDisableContainerSafetyRestriction] keeps its handles as they are, and the
// caller's own copy of the job is never touched. The same walk lists the job's handles and the access each keeps, for
// JobSafetyTracker's checks between jobs. The walk of each job type is compiled once (a dynamic method taking the job
// by reference), so Run allocates nothing, as in Unity.
// Deviations: the IJobParallelFor restriction of writes to a batch's own index range, the refusal at Schedule of a job
// holding a released container or Temp memory (and, in some Unity versions, a container never created: the package's
// jobs hold none, checked on every job its tests schedule), and NativeList's secondary-version bump when a job that
// writes it is scheduled (stale AsArray() views) are not modelled. Compiled only with ENABLE_UNITY_COLLECTIONS_CHECKS, as the safety
// system is: the Benchmark configuration, which mirrors a player, pays nothing.
using System;
using System.Collections.Generic;
using System.Reflection;
using System.Reflection.Emit;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;

namespace UnityStandIns
{
    /// <summary>One safety handle of a job's copy and the access the job keeps to it.</summary>
    internal struct HandleAccess
    {
        internal IntPtr Node;
        internal bool Reads;
        internal bool Writes;
        // "JobType.field.path", for error messages.
        internal string Field;
        // The handle's static safety id (the container's type name in messages).
        internal int StaticSafetyId;
        // The handle's place in the job type's walk (names the field).
        internal int Leaf;
    }

    internal static class JobAccessRestriction
    {
        /// <summary>
        /// Takes the declared access away from every safety handle under an access attribute in job; with accesses,
        /// also lists every live handle of the job (not under [NativeDisableContainerSafetyRestriction]).
        /// </summary>
        internal static void Apply<T>(ref T job, List<HandleAccess> accesses = null) where T : struct
        {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            var plan = Plan<T>.Walk;
            if (plan == null)
                return;
            int first = accesses?.Count ?? 0;
            plan(ref job, accesses);
            if (accesses == null)
                return;
            for (int i = first; i < accesses.Count; i++)
            {
                var access = accesses[i];
                access.Field = Plan<T>.Names[access.Leaf];
                accesses[i] = access;
            }
#endif
        }

        /// <summary>
        /// Run: restricts the job's copy and checks it against the unsynced scheduled jobs, as Unity's Run does.
        /// </summary>
        internal static void ApplyForRun<T>(ref T job) where T : struct
        {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            // A Run inside a job works on its caller's containers, which can never be its dependency: not checked.
            if (Unity.Jobs.LowLevel.Unsafe.JobsUtility.IsExecutingJob)
            {
                Apply(ref job);
                return;
            }
            var accesses = t_RunAccesses ??= new List<HandleAccess>();
            accesses.Clear();
            Apply(ref job, accesses);
            JobScheduler.CheckRun(typeof(T), accesses);
            accesses.Clear();
#endif
        }

        /// <summary>True when the job type holds safety handles to restrict and track.</summary>
        internal static bool HasHandles<T>() where T : struct => Plan<T>.Walk != null;

#if ENABLE_UNITY_COLLECTIONS_CHECKS
        // Reused by Run on each thread, so that running a job allocates nothing.
        [ThreadStatic]
        static List<HandleAccess> t_RunAccesses;
#endif

        delegate void Walk<T>(ref T job, List<HandleAccess> accesses);

        static class Plan<T>
        {
            internal static readonly string[] Names;
            // Null when the type holds no safety handle.
            internal static readonly Walk<T> Walk = Compile<T>(out Names);
        }

        /// <summary>A safety handle, the fields leading to it from the job and the access they deny.</summary>
        struct Leaf
        {
            internal FieldInfo[] Path;
            internal int Denied;
        }

        const BindingFlags InstanceFields = BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic;

        static Walk<T> Compile<T>(out string[] names)
        {
            var leaves = new List<Leaf>();
            Collect(typeof(T), 0, new List<FieldInfo>(), leaves);
            names = new string[leaves.Count];
            if (leaves.Count == 0)
                return null;
            var method = new DynamicMethod("Walk_" + typeof(T).Name, typeof(void),
                new[] { typeof(T).MakeByRefType(), typeof(List<HandleAccess>) }, typeof(JobAccessRestriction).Module, true);
            var il = method.GetILGenerator();
            var visit = typeof(JobAccessRestriction).GetMethod(nameof(Visit), BindingFlags.Static | BindingFlags.NonPublic);
            for (int i = 0; i < leaves.Count; i++)
            {
                var leaf = leaves[i];
                // Named as Unity names it: the job type and the fields down to the container (not its handle field).
                var name = typeof(T).Name;
                for (int f = 0; f < leaf.Path.Length - 1; f++)
                    name += "." + leaf.Path[f].Name;
                names[i] = name;
                il.Emit(OpCodes.Ldarg_0);
                foreach (var field in leaf.Path)
                    il.Emit(OpCodes.Ldflda, field);
                il.Emit(OpCodes.Ldc_I4, leaf.Denied);
                il.Emit(OpCodes.Ldc_I4, i);
                il.Emit(OpCodes.Ldarg_1);
                il.Emit(OpCodes.Call, visit);
            }
            il.Emit(OpCodes.Ret);
            return (Walk<T>)method.CreateDelegate(typeof(Walk<T>));
        }

        // Every safety handle under type, with the access denied on the way in; the depth bounds the walk (job
        // structs nest a few levels).
        static void Collect(Type type, int denied, List<FieldInfo> path, List<Leaf> leaves)
        {
            if (path.Count > 16)
                return;
            foreach (var field in type.GetFields(InstanceFields))
            {
                var fieldType = field.FieldType;
                if (!fieldType.IsValueType || fieldType.IsPrimitive || fieldType.IsEnum || fieldType.IsPointer)
                    continue;
                if (field.IsDefined(typeof(NativeDisableContainerSafetyRestrictionAttribute), false))
                    continue;
                int fieldDenied = denied;
                if (field.IsDefined(typeof(ReadOnlyAttribute), false))
                    fieldDenied |= AtomicSafetyHandle.Write;
                if (field.IsDefined(typeof(WriteOnlyAttribute), false))
                    fieldDenied |= AtomicSafetyHandle.Read;
                path.Add(field);
                if (fieldType == typeof(AtomicSafetyHandle))
                    leaves.Add(new Leaf { Path = path.ToArray(), Denied = fieldDenied });
                else
                    Collect(fieldType, fieldDenied, path, leaves);
                path.RemoveAt(path.Count - 1);
            }
        }

        // A default handle (a container never created) stays the default value; a handle already released (the
        // dispose job of Dispose(JobHandle) holds one) is not listed.
        static void Visit(ref AtomicSafetyHandle handle, int denied, int leaf, List<HandleAccess> accesses)
        {
            if (handle.versionNode == IntPtr.Zero)
                return;
            handle.version |= denied;
            if (accesses == null || !AtomicSafetyHandle.IsHandleValid(handle))
                return;
            accesses.Add(new HandleAccess
            {
                Node = handle.versionNode,
                Reads = (handle.version & AtomicSafetyHandle.Read) == 0,
                Writes = (handle.version & AtomicSafetyHandle.Write) == 0,
                StaticSafetyId = handle.staticSafetyId,
                Leaf = leaf,
            });
        }
    }
}
