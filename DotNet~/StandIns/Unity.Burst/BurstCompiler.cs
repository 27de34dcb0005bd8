// Mirrors: needle-mirror/com.unity.burst Runtime/BurstCompiler.cs (only BurstCompiler.IsEnabled).
// BurstDiscardAttribute is not here: Unity ships it in UnityEngine.CoreModule (see that stand-in).
namespace Unity.Burst
{
    /// <summary>The Burst compiler's runtime switches.</summary>
    public static class BurstCompiler
    {
        /// <summary>Always false on .NET: nothing is Burst-compiled, all code runs as managed C#.</summary>
        public static bool IsEnabled => false;
    }
}
