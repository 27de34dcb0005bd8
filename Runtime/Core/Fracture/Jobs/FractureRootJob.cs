// First job of a fracture: checks the input and writes its connected parts, each with an empty interior submesh, into the root slot.
using Unity.Burst;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Validates <see cref="Input"/> (<see cref="MeshValidation"/>) and writes its connected parts as the
    /// pieces of the root slot, each with one empty interior submesh appended so every later cut adds its
    /// caps to the same submesh. An invalid input leaves the slot empty and its status in <see cref="Status"/>[0].
    /// More parts than <see cref="FractureSettings.MaxPieces"/> are merged, the smallest together, and a closed,
    /// consistently wound input of negative volume is written with every triangle reversed (outward); both set
    /// their <see cref="FractureNotes"/> in <see cref="Status"/>[1]. The closedness check runs only for a negative
    /// volume, so an outward input costs one volume sum. Mass properties are left to <see cref="FractureMassJob"/>.
    /// </summary>
    [BurstCompile]
    internal struct FractureRootJob : IJob
    {
        [ReadOnly] public MeshBuffers Input;
        public FractureSettings Settings;
        public MeshBatch Output;
        public NativeList<FracturePiece> OutputPieces;
        public NativeArray<int> OutputBudget;
        public NativeArray<int> Status;
        public IslandScratch Islands;
        public EdgeAnalysisScratch Edges;

        public void Execute()
        {
            Output.Clear(Input.Layout);
            OutputPieces.Clear();
            OutputBudget[0] = Settings.MaxPieces;
            OutputBudget[1] = 0;
            CutStatus status = MeshValidation.Validate(Input, -1);
            Status[0] = (int)status;
            Status[1] = (int)FractureNotes.None;
            if (status != CutStatus.Valid)
                return;
            var notes = FractureNotes.None;
            int parts = IslandSplitter.SplitValidated(Input, ref Output, ref Islands, 1, Settings.MaxPieces, out bool merged);
            if (merged)
                notes |= FractureNotes.PartsMerged;
            if (ReverseInsideOutParts(out double volume))
                notes |= FractureNotes.InputReoriented;
            OutputBudget[1] = Settings.WithoutVolumeFloor ? 0
                : math.asint((float)(volume * FractureSettings.MinPieceVolumeFraction));
            Status[1] = (int)notes;
            for (int p = 0; p < parts; p++)
            {
                OutputPieces.Add(new FracturePiece
                {
                    Generation = 0,
                    Id = parts == 1 ? 0 : FracturePlanner.ChildId(0, p),
                    Parent = -1,
                    Bounds = FractureMass.Bounds(Output, p),
                });
            }
        }

        // Reverses every part of negative volume when the input is closed and consistently wound (then each part is a
        // closed surface whose sign says which way it faces); true when it reversed one. The closedness check runs
        // only when some part is negative. `volume` is the sum of the parts' absolute volumes.
        unsafe bool ReverseInsideOutParts(out double volume)
        {
            volume = 0.0;
            float3* positions = (float3*)Output.Positions.GetUnsafeReadOnlyPtr();
            int* indices = (int*)Output.Indices.GetUnsafePtr();
            bool checkedClosed = false, closed = false, reversed = false;
            for (int p = 0; p < Output.Count; p++)
            {
                MeshBatchEntry e = Output.Entries[p];
                int* part = indices + e.IndexStart;
                double partVolume = MeshStats.SignedVolume(positions + e.VertexStart, e.VertexCount, part, e.IndexCount);
                volume += math.abs(partVolume);
                if (!(partVolume < 0.0) || (checkedClosed && !closed))
                    continue;
                if (!checkedClosed)
                {
                    closed = MeshStats.IsClosedAndOrientedExact(Input, ref Edges);
                    checkedClosed = true;
                    if (!closed)
                        continue;
                }
                for (int i = 0; i + 2 < e.IndexCount; i += 3)
                {
                    int b = part[i + 1];
                    part[i + 1] = part[i + 2];
                    part[i + 2] = b;
                }
                reversed = true;
            }
            return reversed;
        }
    }
}
