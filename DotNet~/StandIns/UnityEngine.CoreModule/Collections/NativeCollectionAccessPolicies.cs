// Mirrors: UnityCsReference 2022.3 Runtime/Export/Collections/NativeCollectionAccessPolicies.cs
// (only the attributes the package uses). [ReadOnly], [WriteOnly] and [NativeDisableContainerSafetyRestriction] act
// on a job's copy as in Unity (UnityStandIns.JobAccessRestriction); the others are markers only.
using System;

namespace Unity.Collections
{
    /// <summary>Marks a job field (or parameter/return value) as read-only.</summary>
    [AttributeUsage(AttributeTargets.Field | AttributeTargets.Parameter | AttributeTargets.ReturnValue)]
    public sealed class ReadOnlyAttribute : Attribute
    {
    }

    /// <summary>Marks a job field (or parameter/return value) as write-only.</summary>
    [AttributeUsage(AttributeTargets.Field | AttributeTargets.Parameter | AttributeTargets.ReturnValue)]
    public sealed class WriteOnlyAttribute : Attribute
    {
    }

    /// <summary>Asks the job system to dispose the container when the job completes.</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class DeallocateOnJobCompletionAttribute : Attribute
    {
    }

    /// <summary>Lifts the "write only your own index" restriction of parallel-for jobs.</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class NativeDisableParallelForRestrictionAttribute : Attribute
    {
    }
}

namespace Unity.Collections.LowLevel.Unsafe
{
    /// <summary>Allows raw pointers in job structs.</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class NativeDisableUnsafePtrRestrictionAttribute : Attribute
    {
    }

    /// <summary>Disables the job-system safety checks for one container field.</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class NativeDisableContainerSafetyRestrictionAttribute : Attribute
    {
    }
}
