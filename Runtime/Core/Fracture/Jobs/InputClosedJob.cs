// Whether a fracture's input is closed, worked out in parallel with the root and the cuts.
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Writes 1 to <see cref="Closed"/>[0] when the input is closed and consistently oriented at exact positions,
    /// else 0. The mass jobs read it, and the Voronoi cells (a closed input's cell puts off a plane whose section
    /// cannot close), so it runs in parallel with the root and the plane cuts, and only those readers wait for it.
    /// It needs no valid input: indices out of range and non-finite positions only make
    /// the input open, and an input the root rejects gives no piece to read it. Its working memory is the
    /// operation's, reused from one fracture to the next.
    /// </summary>
    [BurstCompile]
    internal struct InputClosedJob : IJob
    {
        [ReadOnly] public MeshBuffers Input;
        [WriteOnly] public NativeArray<int> Closed;
        public EdgeAnalysisScratch Scratch;

        public void Execute()
        {
            Closed[0] = MeshStats.IsClosedAndOrientedExact(Input, ref Scratch) ? 1 : 0;
        }
    }
}
