// Mirrors: UnityCsReference 2022.3 Runtime/Export/Burst/BurstDiscardAttribute.cs.
// In Unity this attribute ships in UnityEngine.CoreModule (namespace Unity.Burst), not in com.unity.burst,
// so it lives in this stand-in too.
using System;

namespace Unity.Burst
{
    /// <summary>Removes a method or property from Burst compilation (it still runs in managed code).</summary>
    [AttributeUsage(AttributeTargets.Method | AttributeTargets.Property)]
    public class BurstDiscardAttribute : Attribute
    {
    }
}
