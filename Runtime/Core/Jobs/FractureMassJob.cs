// Mass properties of the pieces of one final fracture slot.
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Fills the mass properties of every piece in <see cref="Pieces"/> from its mesh in <see cref="Meshes"/>
    /// (<see cref="FractureMass.ComputeAll"/>). Runs once per final slot, after that slot's cuts and the
    /// <see cref="InputClosedJob"/>.
    /// </summary>
    [BurstCompile]
    internal struct FractureMassJob : IJob
    {
        [ReadOnly] public MeshBatch Meshes;
        public NativeList<FracturePiece> Pieces;
        [ReadOnly] public NativeArray<int> InputClosed;
        public float Density;

        public void Execute()
        {
            FractureMass.ComputeAll(Meshes, ref Pieces, Density, InputClosed[0] != 0);
        }
    }
}
