// Mirrors: UnityCsReference 2022.3 Runtime/Export/Collections/NativeCollectionEnums.bindings.cs (enum Allocator).
// Note: Allocator.Domain (= 6) only exists from Unity 6000.0 on, so it is deliberately absent here.
namespace Unity.Collections
{
    /// <summary>Which allocator a native container's memory comes from.</summary>
    public enum Allocator
    {
        Invalid = 0,
        None = 1,
        Temp = 2,
        TempJob = 3,
        Persistent = 4,
        AudioKernel = 5,
        FirstUserIndex = 64,
    }
}
