// Counts and status returned by one plane cut.
namespace RealtimeDestruction.Core
{
    /// <summary>What <see cref="PlaneCut.Cut"/> produced. Counts are zero when <see cref="Status"/> is an error.</summary>
    public struct CutResult
    {
        public CutStatus Status;
        /// <summary>For <see cref="CutStatus.NotCut"/>: +1 when the mesh went to the positive output, -1 for the negative.</summary>
        public int WholeSide;
        /// <summary>Input triangles that crossed the plane and were split.</summary>
        public int SplitTriangleCount;
        /// <summary>Whole triangles split at an edge midpoint to avoid a T-junction (four-way split only).</summary>
        public int MidpointSplitTriangleCount;
        /// <summary>Input triangles skipped because two corners share an index or a position.</summary>
        public int DegenerateTriangleCount;
        /// <summary>Closed cap boundaries that were filled: outer loops.</summary>
        public int CapLoopCount;
        /// <summary>Closed cap boundaries that were filled as holes inside an outer loop.</summary>
        public int CapHoleCount;
        /// <summary>Cap boundaries filled with the report's centroid fan (the rest were ear-clipped).</summary>
        public int FanCapCount;
        /// <summary>Chains of cut edges that did not close (open input): left uncapped.</summary>
        public int OpenChainCount;
        /// <summary>Closed loops left uncapped: a hole with no outer loop around it, a loop of zero area, or a
        /// loop the triangulator could not finish.</summary>
        public int UncappedLoopCount;
        /// <summary>Cap triangles added to each output.</summary>
        public int CapTriangleCount;
        /// <summary>How many times the plane was moved along its normal to avoid pinching a piece (0 normally).</summary>
        public int NudgeCount;
        /// <summary>For <see cref="CutStatus.Cut"/>: input vertices within the tolerance of the (last) plane, counted
        /// as on it (0 for almost every plane in general position).</summary>
        public int OnPlaneVertexCount;

        public bool IsError => Status >= CutStatus.EmptyMesh && Status <= CutStatus.InvalidArguments;
    }
}
