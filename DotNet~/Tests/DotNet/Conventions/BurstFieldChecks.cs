// By reflection: every field of every Burst-compiled or job struct is unmanaged data or a native container.
using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    /// <summary>
    /// Burst compiles only unmanaged data (HPC#, UNITY.md 4.1). This check takes every type of an assembly that
    /// carries [BurstCompile] or implements a job interface, and requires
    /// <list type="bullet">
    /// <item>of a struct: every instance field to be a primitive, enum, pointer, a struct made only of such fields,
    /// or a native container (whose element types must be unmanaged in turn); classes, strings, arrays, delegates and
    /// interfaces are managed and rejected;</item>
    /// <item>of any such type: every static field to be readonly or const (Burst cannot store to, nor load from, a
    /// mutable static: use SharedStatic&lt;T&gt;).</item>
    /// </list>
    /// Types are matched by full name, not by reference, so the check runs the same against the stand-ins, against
    /// Unity's assemblies or against a test snippet. Native containers are accepted by name because their .NET stand-ins
    /// may hold managed safety and leak-tracking state that the real ones keep in unmanaged memory.
    /// </summary>
    public static class BurstFieldChecks
    {
        public const string BurstCompileAttribute = "Unity.Burst.BurstCompileAttribute";

        public static readonly string[] JobInterfaces =
        {
            "Unity.Jobs.IJob", "Unity.Jobs.IJobFor", "Unity.Jobs.IJobParallelFor", "Unity.Jobs.IJobParallelForDefer",
            "Unity.Jobs.IJobParallelForBatch", "Unity.Jobs.IJobParallelForFilter", "Unity.Jobs.IJobFilter",
            "UnityEngine.Jobs.IJobParallelForTransform",
        };

        /// <summary>Engine and Collections handle types whose layout is unmanaged in Unity (generic definitions by `arity).</summary>
        public static readonly string[] NativeTypes =
        {
            "Unity.Collections.NativeArray`1", "Unity.Collections.NativeArray`1+ReadOnly", "Unity.Collections.NativeSlice`1",
            "Unity.Collections.NativeList`1", "Unity.Collections.NativeList`1+ParallelWriter",
            "Unity.Collections.NativeHashMap`2", "Unity.Collections.NativeHashMap`2+ReadOnly",
            "Unity.Collections.NativeHashSet`1", "Unity.Collections.NativeParallelHashMap`2",
            "Unity.Collections.NativeParallelHashMap`2+ParallelWriter", "Unity.Collections.NativeParallelHashMap`2+ReadOnly",
            "Unity.Collections.NativeParallelMultiHashMap`2", "Unity.Collections.NativeParallelMultiHashMap`2+ParallelWriter",
            "Unity.Collections.NativeParallelHashSet`1", "Unity.Collections.NativeQueue`1", "Unity.Collections.NativeQueue`1+ParallelWriter",
            "Unity.Collections.NativeReference`1", "Unity.Collections.NativeReference`1+ReadOnly",
            "Unity.Collections.NativeStream", "Unity.Collections.NativeStream+Reader", "Unity.Collections.NativeStream+Writer",
            "Unity.Collections.NativeBitArray", "Unity.Collections.NativeText",
            "Unity.Collections.LowLevel.Unsafe.UnsafeList`1", "Unity.Collections.LowLevel.Unsafe.UnsafeList`1+ParallelWriter",
            "Unity.Collections.LowLevel.Unsafe.UnsafeHashMap`2", "Unity.Collections.LowLevel.Unsafe.UnsafeParallelHashMap`2",
            "Unity.Collections.LowLevel.Unsafe.UnsafeHashSet`1", "Unity.Collections.LowLevel.Unsafe.UnsafeStream",
            "Unity.Collections.AllocatorManager+AllocatorHandle", "Unity.Jobs.JobHandle",
            "Unity.Collections.LowLevel.Unsafe.AtomicSafetyHandle", "Unity.Burst.FunctionPointer`1", "Unity.Burst.SharedStatic`1",
        };

        const string k_NativeContainerAttribute = "Unity.Collections.LowLevel.Unsafe.NativeContainerAttribute";

        /// <summary>The types of <paramref name="assembly"/> that Burst compiles (by attribute or job interface).</summary>
        public static List<Type> BurstTypes(Assembly assembly)
        {
            Type[] types;
            try
            {
                types = assembly.GetTypes();
            }
            catch (ReflectionTypeLoadException e)
            {
                types = e.Types.Where(t => t != null).ToArray();
            }
            return types.Where(IsBurstType).OrderBy(t => t.FullName, StringComparer.Ordinal).ToList();
        }

        public static bool IsBurstType(Type type)
        {
            if (type.GetCustomAttributesData().Any(a => a.AttributeType.FullName == BurstCompileAttribute)) return true;
            return type.IsValueType && type.GetInterfaces().Any(i => JobInterfaces.Contains(Definition(i)));
        }

        static string Definition(Type type)
        {
            return type.IsGenericType ? type.GetGenericTypeDefinition().FullName : type.FullName;
        }

        public static List<string> Check(Assembly assembly)
        {
            return Check(BurstTypes(assembly));
        }

        public static List<string> Check(IEnumerable<Type> types)
        {
            var violations = new List<string>();
            const BindingFlags all = BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly;
            foreach (Type type in types)
            {
                if (type.IsValueType)
                {
                    foreach (FieldInfo field in type.GetFields(all | BindingFlags.Instance))
                    {
                        string reason = Unmanaged(field.FieldType, new HashSet<Type>());
                        if (reason != null) violations.Add(type.FullName + "." + field.Name + ": " + reason);
                    }
                }
                foreach (FieldInfo field in type.GetFields(all | BindingFlags.Static))
                {
                    if (!field.IsInitOnly && !field.IsLiteral)
                    {
                        violations.Add(type.FullName + "." + field.Name +
                                       ": static field is not readonly (Burst cannot read or write it; use SharedStatic<T>)");
                    }
                }
            }
            return violations;
        }

        /// <summary>Null if values of <paramref name="type"/> are unmanaged data Burst accepts in a job; otherwise why not.</summary>
        public static string Unmanaged(Type type, HashSet<Type> visiting)
        {
            if (type.IsGenericParameter)
            {
                bool valueType = (type.GenericParameterAttributes & GenericParameterAttributes.NotNullableValueTypeConstraint) != 0;
                return valueType ? null : "type parameter " + type.Name + " is not constrained to unmanaged";
            }
            if (type.IsPointer || type.IsPrimitive || type.IsEnum || type == typeof(IntPtr) || type == typeof(UIntPtr)) return null;
            if (type.IsByRef) return "by-ref field";
            string definition = Definition(type);
            if (NativeTypes.Contains(definition) ||
                type.GetCustomAttributesData().Any(a => a.AttributeType.FullName == k_NativeContainerAttribute))
            {
                if (definition == "Unity.Burst.FunctionPointer`1") return null; // holds an IntPtr; T is the delegate type
                foreach (Type argument in type.GetGenericArguments())
                {
                    string reason = Unmanaged(argument, visiting);
                    if (reason != null) return "native container " + Name(type) + " of managed elements (" + reason + ")";
                }
                return null;
            }
            if (type == typeof(string)) return "string is managed";
            if (type.IsArray) return "managed array " + Name(type);
            if (typeof(Delegate).IsAssignableFrom(type)) return "delegate " + Name(type) + " is managed";
            if (type.IsInterface) return "interface " + Name(type) + " is managed";
            if (!type.IsValueType) return "class " + Name(type) + " is managed";
            if (!visiting.Add(type)) return null;
            foreach (FieldInfo field in type.GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic))
            {
                string reason = Unmanaged(field.FieldType, visiting);
                if (reason != null) return "struct " + Name(type) + " has field " + field.Name + ": " + reason;
            }
            visiting.Remove(type);
            return null;
        }

        static string Name(Type type)
        {
            if (!type.IsGenericType) return type.FullName ?? type.Name;
            string name = type.GetGenericTypeDefinition().FullName ?? type.Name;
            int tick = name.IndexOf('`');
            if (tick >= 0) name = name.Substring(0, tick);
            return name + "<" + string.Join(", ", type.GetGenericArguments().Select(Name)) + ">";
        }
    }
}
