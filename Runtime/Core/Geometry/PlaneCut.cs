// The plane-cut kernel: splits a mesh by a plane into two closed meshes with capped cross-sections.

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Cuts a mesh by a plane (the report's method, made exact).
    /// <para>Contract.</para>
    /// <list type="bullet">
    /// <item>Space and sides: everything is in the mesh's local space. <paramref name="positive"/> receives what
    /// lies where <see cref="CutPlane.SignedDistance"/> &gt; 0, <paramref name="negative"/> the rest.</item>
    /// <item>Tolerance: a vertex within <see cref="CutOptions.RelativeTolerance"/> times the mesh size of the plane
    /// counts as on it (it is not moved), so no cut makes slivers; such vertices may sit up to that far on
    /// the wrong side. A triangle with all corners on the plane goes to the side its normal faces away from.</item>
    /// <item>Split: a crossing triangle is split four ways (the report) or three ways
    /// (<see cref="CutOptions.Split"/>). Each crossing edge gets one cut point, computed from the edge in a
    /// canonical direction (its endpoints ordered by position), so both triangles on the edge, and the two
    /// sides of a UV seam, get bit-identical positions: no cracks, no T-junctions.</item>
    /// <item>Attributes: every input attribute is kept. New vertices interpolate linearly in the edge parameter;
    /// normals and tangent directions are renormalised, tangent sign kept.</item>
    /// <item>Cap: the cut edges are chained into loops (several per cut, holes included) and filled with the
    /// report's centroid fan where that is valid, else by ear clipping with holes. Both outputs get the cap,
    /// with opposite winding; normals along +normal on the negative output and -normal on the positive. Cap UVs
    /// are a planar projection in object space (<see cref="CutOptions.CapMetresPerUv"/>, offset), the same
    /// on both sides; cap colour is <see cref="CutOptions.CapColor"/>. Cap triangles go to
    /// <see cref="CutOptions.InteriorSubMesh"/>. Chains that do not close (open input) are counted and left
    /// open.</item>
    /// <item>Winding: outward normal = cross(b - a, c - a), for input and output.</item>
    /// <item>Memory: <paramref name="positive"/> and <paramref name="negative"/> are caller-owned, created
    /// buffers; they are cleared and refilled (their layout becomes the input's). Nothing else is
    /// allocated except growth of <paramref name="scratch"/>, which the caller owns and disposes.</item>
    /// <item>Status: errors are detected before any work and leave both outputs empty; a plane that misses
    /// returns <see cref="CutStatus.NotCut"/> with the whole mesh on one side.</item>
    /// <item>Grazing planes: when vertices or edges within the tolerance of the plane would pinch a piece
    /// (two parts of one side meeting along the plane), the plane is moved along its normal by a few
    /// tolerances, up to four times, and <see cref="CutResult.NudgeCount"/> says how often.</item>
    /// </list>
    /// Every tolerance of the cut and its cap, and why: Documentation~/design/tolerances.md.
    /// </summary>
    public static unsafe class PlaneCut
    {
        const int k_NudgeAttempts = 4;
        const float k_NudgeTolerances = 3f;

        // The plane's offset along its normal at each attempt, in steps of k_NudgeTolerances tolerances: first
        // unmoved, then alternately to either side and further out, each offset once (an offset tried twice would
        // give the same pinch twice). One entry per attempt, k_NudgeAttempts + 1 in all.
        static readonly float[] k_NudgeOffsets = { 0f, 1f, -1f, 2f, -2f };

        /// <summary>How many times a grazing plane may be moved: the cut makes up to this many attempts after the first.</summary>
        internal const int NudgeAttempts = k_NudgeAttempts;

        /// <summary>The plane's offset at attempt <paramref name="attempt"/> (0 to <see cref="NudgeAttempts"/>), in
        /// steps of a few tolerances along the normal.</summary>
        internal static float NudgeOffset(int attempt) => k_NudgeOffsets[attempt];

        /// <summary>
        /// True when the cut's section was checked manifold: every attempt but the last refuses a section whose
        /// points do not each end exactly two boundary edges (the last one, after <see cref="CutResult.NudgeCount"/>
        /// nudges, takes what it gets).
        /// </summary>
        internal static bool SectionCheckedManifold(in CutResult result) => result.NudgeCount < k_NudgeAttempts;

        /// <summary>Cuts <paramref name="input"/> by <paramref name="plane"/>; see the class contract.</summary>
        public static CutResult Cut(in MeshBuffers input, CutPlane plane, in CutOptions options,
            ref MeshBuffers positive, ref MeshBuffers negative, ref CutScratch scratch)
        {
            if (!input.IsCreated)
            {
                if (positive.IsCreated) positive.Clear(input.Layout);
                if (negative.IsCreated) negative.Clear(input.Layout);
                return new CutResult { Status = CutStatus.InvalidArguments };
            }
            return Cut(MeshSource.From(input), true, plane, options, ref positive, ref negative, ref scratch);
        }

        /// <summary>
        /// Cuts mesh <paramref name="index"/> of <paramref name="batch"/> in place, without copying it out, and
        /// without the O(n) <see cref="MeshValidation"/> pass: for a fracture's own pieces, which come from a
        /// validated input through this kernel and the island splitter (valid by their contracts). The positive
        /// side goes to <paramref name="positive"/>; the negative side is written straight into the tail of
        /// <paramref name="negativeBatch"/>, another batch than the one cut (after its last mesh, see <see cref="MeshBatch.TailView"/>) instead of
        /// into a mesh of its own, so a side that is kept whole is not copied again. The tail is left for the caller
        /// to commit or truncate; it holds the negative side only when the status is <see cref="CutStatus.Cut"/>
        /// (a plane that misses may have put the whole piece there). The cut needs an interior submesh. Otherwise
        /// the same as the public overload.
        /// </summary>
        internal static CutResult CutOwnPieceIntoTail(in MeshBatch batch, int index, CutPlane plane, in CutOptions options,
            ref MeshBuffers positive, ref MeshBatch negativeBatch, ref CutScratch scratch)
        {
            if (options.InteriorSubMesh < 0 || negativeBatch.Layout != batch.Layout)
                return new CutResult { Status = CutStatus.InvalidArguments };
            MeshBuffers negative = negativeBatch.TailView();
            return Cut(MeshSource.From(batch, index), false, plane, options, ref positive, ref negative, ref scratch, true);
        }

        /// <summary>
        /// Cuts a mesh read in place (<see cref="MeshSource"/>) into two mesh buffers, without the O(n)
        /// <see cref="MeshValidation"/> pass: for a fracture's own pieces (valid by the contracts of this kernel and
        /// the island splitter), as <see cref="CutOwnPieceIntoTail"/>. The cut needs an interior submesh. Otherwise
        /// the same as the public overload.
        /// </summary>
        internal static CutResult CutOwnPiece(in MeshSource input, CutPlane plane, in CutOptions options,
            ref MeshBuffers positive, ref MeshBuffers negative, ref CutScratch scratch)
        {
            if (options.InteriorSubMesh < 0)
                return new CutResult { Status = CutStatus.InvalidArguments };
            return Cut(input, false, plane, options, ref positive, ref negative, ref scratch);
        }

        static CutResult Cut(in MeshSource input, bool validate, CutPlane plane, in CutOptions options,
            ref MeshBuffers positive, ref MeshBuffers negative, ref CutScratch scratch, bool negativeIsTail = false)
        {
            var result = new CutResult();
            if (validate)
                result.Status = MeshValidation.Validate(input, options.InteriorSubMesh);
            else if (input.VertexCount == 0 || input.IndexCount == 0)
                result.Status = CutStatus.EmptyMesh;
            else if (options.InteriorSubMesh < -1 || options.InteriorSubMesh >= input.SubMeshCount)
                result.Status = CutStatus.InvalidSubMeshes;
            else
                result.Status = CutStatus.Valid;
            if (result.Status == CutStatus.Valid && !plane.IsValid)
                result.Status = CutStatus.InvalidPlane;
            if (result.Status == CutStatus.Valid &&
                (!positive.IsCreated || !negative.IsCreated || !scratch.IsCreated ||
                 !(options.RelativeTolerance >= 0f) || !(options.CapMetresPerUv > 0f)))
                result.Status = CutStatus.InvalidArguments;
            if (positive.IsCreated) positive.Clear(input.Layout);
            if (negative.IsCreated && !negativeIsTail) negative.Clear(input.Layout);
            if (result.Status != CutStatus.Valid)
                return result;

            // A plane grazing the mesh where two parts of one side meet (a crease on the plane) would pinch a
            // piece: it is moved along its normal by a few tolerances and the cut made again.
            var unmoved = plane.Normalized();
            var unit = unmoved;
            for (int attempt = 0; ; attempt++)
            {
                var cutter = new PlaneCutter(input, unit, options, positive, negative, scratch);
                bool last = attempt >= k_NudgeAttempts;
                if (cutter.Run(ref result, !last))
                    break;
                result = new CutResult();
                result.NudgeCount = attempt + 1;
                float step = k_NudgeTolerances * options.RelativeTolerance * cutter.Scale;
                unit.Distance = unmoved.Distance + NudgeOffset(attempt + 1) * step;
            }
            return result;
        }
    }
}
