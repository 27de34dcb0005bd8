// Mirrors: needle-mirror/com.unity.burst Runtime/NoAliasAttribute.cs.
using System;

namespace Unity.Burst
{
    /// <summary>States that a parameter, field, struct or return value does not alias other memory.</summary>
    [AttributeUsage(AttributeTargets.Parameter | AttributeTargets.Field | AttributeTargets.Struct | AttributeTargets.ReturnValue)]
    public class NoAliasAttribute : Attribute
    {
    }
}
