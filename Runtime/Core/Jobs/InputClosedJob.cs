// Whether a fracture's input is closed, worked out beside the first generation instead of before it.
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Writes 1 to <see cref="Closed"/>[0] when <see cref="Input"/> is valid (<see cref="MeshValidation"/>) and
    /// closed and consistently oriented at exact positions, else 0. Only the mass properties read it, so it runs
    /// in parallel with the cuts and they wait for it only at the end.
    /// </summary>
    [BurstCompile]
    internal struct InputClosedJob : IJob
    {
        [ReadOnly] public MeshBuffers Input;
        [WriteOnly] public NativeArray<int> Closed;

        public void Execute()
        {
            bool closed = MeshValidation.Validate(Input, -1) == CutStatus.Cut &&
                          MeshStats.AnalyzeEdges(Input, 0f, Allocator.Temp).IsClosedAndOriented;
            Closed[0] = closed ? 1 : 0;
        }
    }
}
