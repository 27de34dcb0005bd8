// One job of a fracture generation: cuts its share of the parent's pieces, splits islands, keeps the budget.
using Unity.Burst;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Cuts the pieces of one half of a parent slot (or all of them, see <see cref="Share"/>) with one plane
    /// each, splits both sides into their connected parts and writes them to <see cref="Output"/>. A piece is
    /// passed on whole when it is too small, too far from the impact, the plane misses it twice, cutting it
    /// would exceed the slot's piece budget, or a closed cut would leave a side whose largest part is below the
    /// volume floor (the plane barely clips the piece; see <see cref="FractureSettings.MinPieceVolumeFraction"/>)
    /// both for its plane and for the same plane moved through the mean of its vertices.
    /// Smaller parts below the floor (dust) are not pieces of their own: each joins its side's largest part
    /// (<see cref="IslandDust"/>). The two sibling jobs of a parent read it concurrently, read-only.
    /// Deterministic: each piece's plane depends only on the seed and the piece's id.
    /// </summary>
    [BurstCompile]
    internal struct FractureGenerationJob : IJob
    {
        [ReadOnly] public MeshBatch Parent;
        [ReadOnly] public NativeList<FracturePiece> ParentPieces;
        [ReadOnly] public NativeArray<int> ParentBudget;
        public ParentShare Share;
        public int Generation;
        public int InteriorSubMesh;
        public FractureSettings Settings;

        public MeshBatch Output;
        public NativeList<FracturePiece> OutputPieces;
        public NativeArray<int> OutputBudget;
        public FractureWorkspace Work;
        // The InputPlanarJob's answer for the input as one piece, and the root's Status ([1]: its FractureNotes); the
        // first generation reads them.
        [ReadOnly] public NativeArray<int> InputPlanar;
        [ReadOnly] public NativeArray<int> RootNotes;

        // The smallest volume a part of a closed cut may have (FractureSettings.MinPieceVolumeFraction of the input's).
        float m_VolumeFloor;
        // The submesh the merge searches for planar regions (-1: every submesh).
        int m_MergeSubMesh;

        public void Execute()
        {
            Output.Clear(Parent.Layout);
            OutputPieces.Clear();
            int count = Parent.Count;
            int middle = (count + 1) / 2;
            int first = Share == ParentShare.SecondHalf ? middle : 0;
            int end = Share == ParentShare.FirstHalf ? middle : count;
            int parentBudget = ParentBudget[0];
            int extra = math.max(0, parentBudget - count);
            int budget = Share == ParentShare.All ? math.max(parentBudget, count)
                : Share == ParentShare.FirstHalf ? (end - first) + (extra - extra / 2)
                : (end - first) + extra / 2;
            OutputBudget[0] = budget;
            OutputBudget[1] = ParentBudget[1];
            m_VolumeFloor = math.asfloat(unchecked((uint)ParentBudget[1]));
            // The merge searches the caps' submesh only, unless the input has planar regions of its own (flat faces
            // whose vertices are their own): a curved surface is never one, and searching it costs a pass over
            // most of every piece. The first generation looks at the input (the root's pieces).
            OutputBudget[2] = Generation == 1 ? (InputHasPlanarRegion() ? 1 : 0) : ParentBudget[2];
            m_MergeSubMesh = OutputBudget[2] != 0 ? -1 : InteriorSubMesh;

            var options = Settings.Cut;
            options.InteriorSubMesh = InteriorSubMesh;
            for (int k = first; k < end; k++)
            {
                FracturePiece piece = ParentPieces[k];
                int remaining = end - k - 1;
                if (!(Output.Count + remaining + 2 <= budget) || !FracturePlanner.ShouldCut(Settings, piece.Bounds) ||
                    !TryCut(k, piece, options, budget - remaining))
                    PassOn(k, piece);
            }
            // The last generation's pieces are the fracture's: their cut points closer than the closedness weld are
            // joined (PieceSnap).
            if (Generation == Settings.Generations)
                PieceSnap.SnapPieces(ref Output, ref OutputPieces, ref Work.Snap);
        }

        // Whether a piece of the input (the root's) has a region the merge would take outside the caps' submesh. When
        // the root's only piece is the input as it is (one part, not reoriented), the InputPlanarJob has answered.
        bool InputHasPlanarRegion()
        {
            if (Parent.Count == 1 && ((FractureNotes)RootNotes[1] & FractureNotes.InputReoriented) == 0)
                return InputPlanar[0] != 0;
            for (int k = 0; k < Parent.Count; k++)
                if (PlanarRegionMerger.HasPlanarRegion(Parent, k, InteriorSubMesh, ref Work.Merge))
                    return true;
            return false;
        }

        void PassOn(int k, FracturePiece piece)
        {
            Output.AddFrom(Parent, k);
            OutputPieces.Add(piece);
        }

        // How one plane's cut of a piece ended.
        enum CutOutcome
        {
            // The parts are in the output.
            Made,
            // Not made: the plane missed, the cut failed or the parts would exceed the budget.
            Refused,
            // Not made: the largest part on one side is below the volume floor (the plane barely clips the piece).
            Clipped,
        }

        bool TryCut(int k, FracturePiece piece, CutOptions options, int maxOutput)
        {
            var random = FracturePlanner.PieceRandom(Settings.Seed, piece.Id);
            CutPlane plane = FracturePlanner.PlaneFor(Settings, piece.Bounds, ref random);
            CutOutcome outcome = CutWith(k, piece, plane, options, maxOutput, true);
            // A plane that only clips dust off the piece is moved through the mean of its vertices, where it splits
            // the piece for real.
            if (outcome == CutOutcome.Clipped)
                outcome = CutWith(k, piece, CutPlane.FromPointNormal(VertexMean(Parent, k), plane.Normal), options,
                    maxOutput, false);
            return outcome == CutOutcome.Made;
        }

        CutOutcome CutWith(int k, FracturePiece piece, CutPlane plane, CutOptions options, int maxOutput, bool mayMoveToMean)
        {
            // The piece is cut where it lies in the parent batch, without a copy, and its negative side is written
            // straight after the output's last piece (the tail), so a side kept whole is never copied again.
            MeshBatchEntry tail = Output.TailStart();
            CutResult result = PlaneCut.CutOwnPieceIntoTail(Parent, k, plane, options, ref Work.Positive, ref Output, ref Work.Cut);
            if (result.Status == CutStatus.NotCut && mayMoveToMean)
            {
                // A plane through the mean of the vertices always has vertices on both sides.
                Output.TruncateTo(tail);
                plane = CutPlane.FromPointNormal(VertexMean(Parent, k), plane.Normal);
                result = PlaneCut.CutOwnPieceIntoTail(Parent, k, plane, options, ref Work.Positive, ref Output, ref Work.Cut);
            }
            if (result.Status != CutStatus.Cut)
            {
                Output.TruncateTo(tail);
                return CutOutcome.Refused;
            }

            // Both sides are labelled before anything is committed, so a cut that would exceed the budget leaves
            // the output as it was; the parts then go into the output, negative side first. A section that is one
            // closed loop needs no labelling (see SeparatesIntoTwoParts). The negative side is labelled where it was
            // written and stays there when it is one part; a side of several parts is moved out to be split.
            bool oneLoop = SeparatesIntoTwoParts(result);
            bool negativeInTail = true;
            int negativeParts = 1, positiveParts = 1;
            if (!oneLoop)
            {
                negativeParts = CountTailParts(tail);
                negativeInTail = negativeParts == 1;
                if (!negativeInTail)
                {
                    // The same buffers, so the labels stay those of the copy.
                    Output.CopyTailTo(tail, ref Work.Negative);
                    Output.TruncateTo(tail);
                }
                positiveParts = IslandSplitter.CountCutOutput(Work.Positive, ref Work.PositiveIslands);
                // Dust parts join their side's largest part; only a side whose largest part is dust refuses the cut.
                if (m_VolumeFloor > 0f && SectionCloses(result))
                {
                    bool negativeDust;
                    if (negativeInTail)
                        negativeDust = !(math.abs(TailVolume(tail)) >= m_VolumeFloor);
                    else
                        negativeParts = IslandDust.JoinToLargest(Work.Negative, negativeParts, m_VolumeFloor, ref Work.Islands,
                            out negativeDust);
                    positiveParts = IslandDust.JoinToLargest(Work.Positive, positiveParts, m_VolumeFloor,
                        ref Work.PositiveIslands, out bool positiveDust);
                    if (negativeDust || positiveDust)
                    {
                        Output.TruncateTo(tail);
                        return CutOutcome.Clipped;
                    }
                }
            }
            if (Output.Count + negativeParts + positiveParts > maxOutput)
            {
                Output.TruncateTo(tail);
                return CutOutcome.Refused;
            }
            int first = Output.Count;
            if (negativeInTail)
                Output.CommitTail(tail);
            else
                IslandSplitter.AppendCounted(Work.Negative, negativeParts, ref Output, ref Work.Islands);
            // A positive side of one part goes into the output merged, read where the cut wrote it (below); one of
            // several is split into the output first.
            bool positiveWhole = positiveParts == 1;
            if (!positiveWhole)
                IslandSplitter.AppendCounted(Work.Positive, positiveParts, ref Output, ref Work.PositiveIslands);
            if (oneLoop && HasDust(result, first, positiveWhole))
            {
                Output.Entries.ResizeUninitialized(first);
                Output.TruncateTo(tail);
                return CutOutcome.Clipped;
            }
            // Planar regions this cut crossed get their polygons back (PlanarRegionMerger), so later cuts do not
            // split their spokes again.
            // A side kept as the cut wrote it (the negative one in the tail, a positive one of one part) tells the merge
            // how many of its vertices its surface uses (CutScratch.LeadingVertexCounts).
            PlanarRegionMerger.Simplify(ref Output, first, m_MergeSubMesh, negativeInTail ? Work.Cut.LeadingVertexCounts[1] : -1,
                ref Work.Merge);
            if (positiveWhole)
                PlanarRegionMerger.AppendSimplified(ref Output, Work.Positive, m_MergeSubMesh, Work.Cut.LeadingVertexCounts[0],
                    ref Work.Merge);
            for (int index = first; index < Output.Count; index++)
            {
                OutputPieces.Add(new FracturePiece
                {
                    Generation = Generation,
                    Id = FracturePlanner.ChildId(piece.Id, index - first),
                    Parent = piece.Id,
                    Bounds = FractureMass.Bounds(Output, index),
                });
            }
            return CutOutcome.Made;
        }

        // True when a cut of one connected piece is known to leave exactly one part on each side, so its sides need
        // no labelling: a section of one closed loop, checked manifold, with no hole, open chain, input vertex on the
        // plane or dropped degenerate triangle. Why that suffices, and why each condition is needed:
        // Documentation~/design/one-loop-shortcut.md.
        internal static bool SeparatesIntoTwoParts(in CutResult result)
        {
            return result.Status == CutStatus.Cut && result.CapLoopCount == 1 && result.CapHoleCount == 0 &&
                   result.OpenChainCount == 0 && result.UncappedLoopCount == 0 && result.OnPlaneVertexCount == 0 &&
                   result.DegenerateTriangleCount == 0 && PlaneCut.SectionCheckedManifold(result);
        }

        // The connected parts of the negative side the cut has just written after the output's last piece, labelled
        // in place into Work.Islands (as IslandSplitter.CountCutOutput labels a mesh of its own).
        unsafe int CountTailParts(in MeshBatchEntry tail)
        {
            int vertexCount = Output.Positions.Length - tail.VertexStart;
            int indexCount = Output.Indices.Length - tail.IndexStart;
            if (vertexCount == 0 || indexCount == 0)
                return 0;
            return IslandLabeler.Label(Output.Positions.GetUnsafeReadOnlyPtr() + tail.VertexStart, vertexCount,
                Output.Indices.GetUnsafeReadOnlyPtr() + tail.IndexStart, indexCount, ref Work.Islands);
        }

        // The signed volume of the negative side written after the output's last piece.
        unsafe double TailVolume(in MeshBatchEntry tail)
        {
            int vertexCount = Output.Positions.Length - tail.VertexStart;
            float3* positions = Output.Positions.GetUnsafeReadOnlyPtr() + tail.VertexStart;
            int* indices = Output.Indices.GetUnsafeReadOnlyPtr() + tail.IndexStart;
            return MeshStats.SignedVolume(positions, vertexCount, indices, Output.Indices.Length - tail.IndexStart);
        }

        // True when the section closed: no uncapped loop, no open chain, so each part is a closed surface whose
        // volume means something.
        static bool SectionCloses(in CutResult result)
        {
            return result.UncappedLoopCount == 0 && result.OpenChainCount == 0;
        }

        // True when the section closed and a part from `first` on, or the positive side in Work.Positive when
        // `positiveApart` (not yet in the output), holds less than the volume floor. For a cut of one part per side
        // (the one-loop shortcut), where such a part is the whole of its side.
        bool HasDust(in CutResult result, int first, bool positiveApart)
        {
            if (!(m_VolumeFloor > 0f) || !SectionCloses(result))
                return false;
            for (int index = first; index < Output.Count; index++)
                if (!(math.abs(MeshStats.SignedVolume(MeshSource.From(Output, index))) >= m_VolumeFloor))
                    return true;
            return positiveApart && !(math.abs(MeshStats.SignedVolume(MeshSource.From(Work.Positive))) >= m_VolumeFloor);
        }

        static float3 VertexMean(in MeshBatch batch, int index)
        {
            MeshBatchEntry e = batch.Entries[index];
            double x = 0, y = 0, z = 0;
            for (int i = e.VertexStart; i < e.VertexStart + e.VertexCount; i++)
            {
                float3 p = batch.Positions[i];
                x += p.x;
                y += p.y;
                z += p.z;
            }
            int n = e.VertexCount;
            return new float3((float)(x / n), (float)(y / n), (float)(z / n));
        }
    }
}
