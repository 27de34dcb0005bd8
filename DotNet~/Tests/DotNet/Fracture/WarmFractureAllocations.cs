// What a warm synchronous fracture allocates, measured on the calling thread.
using RealtimeDestruction.Core;

namespace RealtimeDestruction.Tests.DotNet.Fracture
{
    /// <summary>
    /// The least managed bytes (the GC's count for this thread) and the least native allocations (the stand-ins'
    /// leak tracker) over three synchronous fractures of an operation already warm: a fracture that allocates does
    /// so on every run, while the runtime may allocate a few kilobytes once on this thread in one-off work of its own
    /// (such as tiered compilation) during any of them.
    /// </summary>
    static class WarmFractureAllocations
    {
        public static void LeastOfThree(FractureOperation operation, in MeshBuffers mesh, in FractureSettings settings,
            out long managedBytes, out int nativeAllocations, out int pieces)
        {
            managedBytes = long.MaxValue;
            nativeAllocations = int.MaxValue;
            pieces = 0;
            for (int i = 0; i < 3; i++)
            {
                int mark = UnityStandIns.NativeLeakTracker.Mark();
                long before = System.GC.GetAllocatedBytesForCurrentThread();
                operation.Run(mesh, settings);
                pieces = operation.CompleteInPlace().Count;
                managedBytes = System.Math.Min(managedBytes, System.GC.GetAllocatedBytesForCurrentThread() - before);
                nativeAllocations = System.Math.Min(nativeAllocations, UnityStandIns.NativeLeakTracker.Mark() - mark);
            }
        }
    }
}
