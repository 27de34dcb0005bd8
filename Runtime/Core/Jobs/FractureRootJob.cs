// First job of a fracture: checks the input and copies it, with an empty interior submesh, into the root slot.
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Validates <see cref="Input"/> (<see cref="MeshValidation"/>) and writes its connected parts as the
    /// pieces of the root slot, each with one empty interior submesh appended so every later cut adds its
    /// caps to the same submesh. An invalid input leaves the slot empty and its status in <see cref="Status"/>[0].
    /// </summary>
    [BurstCompile]
    internal struct FractureRootJob : IJob
    {
        [ReadOnly] public MeshBuffers Input;
        public FractureSettings Settings;
        public bool ComputeMass;
        /// <summary>Written: 1 when the input is closed and consistently oriented (exact positions).</summary>
        public NativeArray<int> InputClosed;
        public MeshBatch Output;
        public NativeList<FracturePiece> OutputPieces;
        public NativeArray<int> OutputBudget;
        public NativeArray<int> Status;
        public MeshBuffers Work;
        public IslandScratch Islands;

        public void Execute()
        {
            Output.Clear(Input.Layout);
            OutputPieces.Clear();
            OutputBudget[0] = Settings.MaxPieces;
            CutStatus status = MeshValidation.Validate(Input, -1);
            Status[0] = (int)status;
            InputClosed[0] = 0;
            if (status != CutStatus.Cut)
                return;
            // The input with an empty interior submesh, then split into its parts.
            Work.Clear(Input.Layout);
            Work.Positions.AddRange(Input.Positions.AsArray());
            Work.Attributes.AddRange(Input.Attributes.AsArray());
            Work.Indices.AddRange(Input.Indices.AsArray());
            Work.SubMeshes.AddRange(Input.SubMeshes.AsArray());
            Work.CloseSubMesh();
            InputClosed[0] = MeshStats.AnalyzeEdges(Work, 0f, Allocator.Temp).IsClosedAndOriented ? 1 : 0;
            int parts = IslandSplitter.Split(Work, ref Output, ref Islands);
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
            if (ComputeMass)
                FractureMass.ComputeAll(Output, ref OutputPieces, Settings.Density, InputClosed[0] != 0);
        }
    }
}
