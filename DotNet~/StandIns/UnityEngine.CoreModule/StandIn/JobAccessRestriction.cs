// Stand-in only: what Unity's native scheduler does to a job's copy before the job runs (JobsUtility.Schedule, for
// Schedule and Run alike): every safety handle the copy holds under a [ReadOnly] field loses write access, and under
// a [WriteOnly] field loses read access, so that a job writing a container it declared read-only fails the container's
// own CheckWriteAndThrow ("has been declared as [ReadOnly] in the job, but you are writing to it"). As in Unity the
// attribute reaches containers nested in plain struct fields (Unity Physics' [ReadOnly] CollisionWorld holds its
// bodies' arrays), a field marked [NativeDisableContainerSafetyRestriction] keeps its handles as they are, and the
// caller's own copy of the job is never touched. The restriction of each job type is compiled once (a dynamic method
// taking the job by reference), so scheduling allocates nothing, as in Unity.
// Deviation: Unity's job debugger also tracks readers and writers across scheduled jobs (a job writing a container
// another unfinished job reads); that is not modelled. Compiled only with ENABLE_UNITY_COLLECTIONS_CHECKS, as the
// safety system is: the Benchmark configuration, which mirrors a player, pays nothing.
using System;
using System.Collections.Generic;
using System.Reflection;
using System.Reflection.Emit;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;

namespace UnityStandIns
{
    internal static class JobAccessRestriction
    {
        /// <summary>Takes the declared access away from every safety handle under an access attribute in job.</summary>
        internal static void Apply<T>(ref T job) where T : struct
        {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            Plan<T>.Restrict?.Invoke(ref job);
#endif
        }

        delegate void Restriction<T>(ref T job);

        static class Plan<T>
        {
            // Null when no handle of the type loses access.
            internal static readonly Restriction<T> Restrict = Compile<T>();
        }

        /// <summary>A safety handle that loses access, and the fields leading to it from the job.</summary>
        struct Leaf
        {
            internal FieldInfo[] Path;
            internal int Denied;
        }

        const BindingFlags InstanceFields = BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic;

        static Restriction<T> Compile<T>()
        {
            var leaves = new List<Leaf>();
            Collect(typeof(T), 0, new List<FieldInfo>(), leaves);
            if (leaves.Count == 0)
                return null;
            var method = new DynamicMethod("Restrict_" + typeof(T).Name, typeof(void), new[] { typeof(T).MakeByRefType() },
                typeof(JobAccessRestriction).Module, true);
            var il = method.GetILGenerator();
            var deny = typeof(JobAccessRestriction).GetMethod(nameof(Deny), BindingFlags.Static | BindingFlags.NonPublic);
            foreach (var leaf in leaves)
            {
                il.Emit(OpCodes.Ldarg_0);
                foreach (var field in leaf.Path)
                    il.Emit(OpCodes.Ldflda, field);
                il.Emit(OpCodes.Ldc_I4, leaf.Denied);
                il.Emit(OpCodes.Call, deny);
            }
            il.Emit(OpCodes.Ret);
            return (Restriction<T>)method.CreateDelegate(typeof(Restriction<T>));
        }

        // Every safety handle under type that loses access, given the access already denied on the way in; the
        // depth bounds the walk (job structs nest a few levels).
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
                {
                    if (fieldDenied != 0)
                        leaves.Add(new Leaf { Path = path.ToArray(), Denied = fieldDenied });
                }
                else
                    Collect(fieldType, fieldDenied, path, leaves);
                path.RemoveAt(path.Count - 1);
            }
        }

        // A default handle (a container never created) stays the default value.
        static void Deny(ref AtomicSafetyHandle handle, int denied)
        {
            if (handle.versionNode != IntPtr.Zero)
                handle.version |= denied;
        }
    }
}
