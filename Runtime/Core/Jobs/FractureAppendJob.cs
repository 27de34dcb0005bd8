// Gathers the pieces of one final slot into the fracture's result, in slot order.
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;

namespace RealtimeDestruction.Core
{
    /// <summary>Appends every piece of <see cref="Source"/> to the result. The appends of one fracture are
    /// chained, so the result lists slots in order whatever the thread timing; the first runs after every
    /// slot's <see cref="FractureMassJob"/> and reserves the whole result from their <see cref="Sizes"/>.</summary>
    [BurstCompile]
    internal struct FractureAppendJob : IJob
    {
        [ReadOnly] public MeshBatch Source;
        [ReadOnly] public NativeList<FracturePiece> SourcePieces;
        public bool First;
        [ReadOnly] public NativeArray<int> Sizes;
        public int SlotCount;
        public MeshBatch Meshes;
        public NativeList<FracturePiece> Pieces;

        public void Execute()
        {
            if (First)
                FractureSizes.Reserve(Sizes, SlotCount, ref Meshes, ref Pieces, Source.Layout);
            for (int i = 0; i < Source.Count; i++)
            {
                Meshes.AddFrom(Source, i);
                Pieces.Add(SourcePieces[i]);
            }
        }
    }
}
