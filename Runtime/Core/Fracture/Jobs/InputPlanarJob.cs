// Whether a plane fracture's input has planar regions of its own, worked out beside the root job.
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Writes 1 to <see cref="HasPlanarRegion"/>[0] when a valid <see cref="Input"/>, taken as one piece, has a region
    /// the planar merge would take in its own submeshes (<see cref="PlanarRegionMerger.HasPlanarRegion(in MeshBuffers,
    /// ref PlanarMergeScratch)"/>), else 0. When the root's only piece is the input as it is (one part, not
    /// reoriented), that is the answer the first generation would work out on it, so the first generation reads it
    /// instead and this pass over the whole input runs beside the root rather than after it. It validates the input
    /// itself, as it does not wait for the root. Its scratch is the first generation's merge scratch, which that job
    /// uses only after this one.
    /// </summary>
    [BurstCompile]
    internal struct InputPlanarJob : IJob
    {
        [ReadOnly] public MeshBuffers Input;
        [WriteOnly] public NativeArray<int> HasPlanarRegion;
        public PlanarMergeScratch Scratch;

        public void Execute()
        {
            bool planar = MeshValidation.Validate(Input, -1) == CutStatus.Valid &&
                          PlanarRegionMerger.HasPlanarRegion(Input, ref Scratch);
            HasPlanarRegion[0] = planar ? 1 : 0;
        }
    }
}
