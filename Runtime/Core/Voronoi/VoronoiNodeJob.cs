// One job per inner node of the Voronoi tree: its parent's pieces cropped to the node's box.
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Crops the pieces of node <see cref="Node"/>'s parent (the root slot for a child of node 0) to the node's box
    /// (<see cref="VoronoiTree"/>) into <see cref="Output"/>, so that the node's cells, and its children, cut only what
    /// lies near them. Each piece is cut with <see cref="PlaneCut"/> by the box's faces that take off at least
    /// <see cref="MinCropFraction"/> of its extent along their axis, keeping the inside; a piece outside the box is
    /// dropped. The box holds every cell of the node with room to spare, so cropping less is never wrong, only slower:
    /// a face whose cut of a closed input's piece would not close its section is skipped. The output keeps one piece
    /// per input piece it holds (with that piece's id and parent, its islands together), for the cells to split.
    /// Deterministic: the output depends only on the parent's pieces and the box.
    /// </summary>
    [BurstCompile]
    internal struct VoronoiNodeJob : IJob
    {
        /// <summary>A box face crops a piece only when it takes off at least this fraction of the piece's extent
        /// along its axis: every cut reads and writes the whole piece.</summary>
        public const float MinCropFraction = 0.25f;

        [ReadOnly] public MeshBatch Parent;
        [ReadOnly] public NativeList<FracturePiece> ParentPieces;
        [ReadOnly] public NativeList<Aabb> Boxes;
        /// <summary>[0]: 1 when the input is closed and consistently oriented (<see cref="InputClosedJob"/>).</summary>
        [ReadOnly] public NativeArray<int> InputClosed;
        public int Node;
        public int InteriorSubMesh;
        public FractureSettings Settings;

        public MeshBatch Output;
        public NativeList<FracturePiece> OutputPieces;
        public VoronoiWorkspace Work;

        public void Execute()
        {
            var options = Settings.Cut;
            options.InteriorSubMesh = InteriorSubMesh;
            options.Split = SplitMode.ThreeWay;
            Crop(Parent, ParentPieces, Boxes[Node], InputClosed[0] != 0, options, ref Output, ref OutputPieces, ref Work);
        }

        /// <summary>Replaces <paramref name="output"/> and <paramref name="outputPieces"/> with the pieces of
        /// <paramref name="input"/> cropped to <paramref name="box"/> (see the type).</summary>
        public static void Crop(in MeshBatch input, in NativeList<FracturePiece> inputPieces, Aabb box, bool inputClosed,
            in CutOptions options, ref MeshBatch output, ref NativeList<FracturePiece> outputPieces, ref VoronoiWorkspace work)
        {
            output.Clear(input.Layout);
            outputPieces.Clear();
            if (box.IsEmpty)
                return;
            for (int p = 0; p < input.Count; p++)
            {
                FracturePiece piece = inputPieces[p];
                Aabb bounds = piece.Bounds;
                MeshSource source = MeshSource.From(input, p);
                bool inPlace = true, dropped = false;
                for (int face = 0; face < 6 && !dropped; face++)
                {
                    int axis = face >> 1;
                    bool upper = (face & 1) != 0;
                    float extent = bounds.Max[axis] - bounds.Min[axis];
                    float at = upper ? box.Max[axis] : box.Min[axis];
                    if (upper ? at <= bounds.Min[axis] : at >= bounds.Max[axis])
                    {
                        dropped = true;
                        break;
                    }
                    float gain = upper ? bounds.Max[axis] - at : at - bounds.Min[axis];
                    if (!(gain >= MinCropFraction * extent) || !(gain > 0f))
                        continue;
                    float3 normal = float3.zero;
                    normal[axis] = 1f;
                    var point = float3.zero;
                    point[axis] = at;
                    CutPlane plane = CutPlane.FromPointNormal(point, normal);
                    int keep = upper ? -1 : 1;
                    CutResult result = PlaneCut.CutOwnPiece(source, plane, options, ref work.Positive, ref work.Negative,
                        ref work.Cut);
                    if (result.Status == CutStatus.NotCut)
                    {
                        if (result.WholeSide != keep)
                            dropped = true;
                        continue;
                    }
                    if (result.Status != CutStatus.Cut)
                        continue;
                    if (inputClosed && (result.OpenChainCount != 0 || result.UncappedLoopCount != 0))
                        continue;
                    work.KeepSide(keep > 0);
                    inPlace = false;
                    source = MeshSource.From(work.Current);
                    bounds = BoundsOf(work.Current);
                    if (work.Current.IndexCount == 0)
                        dropped = true;
                }
                if (dropped)
                    continue;
                if (inPlace)
                    output.AddFrom(input, p);
                else
                    output.Add(work.Current);
                piece.Bounds = bounds;
                outputPieces.Add(piece);
            }
        }

        static Aabb BoundsOf(in MeshBuffers mesh)
        {
            var bounds = Aabb.Empty;
            for (int v = 0; v < mesh.Positions.Length; v++)
                bounds.Encapsulate(mesh.Positions[v]);
            return bounds;
        }
    }
}
