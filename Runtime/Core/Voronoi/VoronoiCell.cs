// Cuts one Voronoi cell out of a fracture's input pieces: the bisector planes of the other sites, one after the other.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// The kernel of a Voronoi fracture. Cell i is the set of points nearer to site i than to any other site: the
    /// intersection of the half-spaces bounded by the bisector planes of site i and each other site j. Each input piece
    /// is cut by those planes in turn with <see cref="PlaneCut"/>, keeping site i's side, so the cell's part of the
    /// piece comes out with the plane cut's guarantees: closed for a closed piece, caps on the cell faces in the
    /// interior submesh (planar UVs, cap colour), every attribute interpolated.
    /// <list type="bullet">
    /// <item>Planes: the bisector of sites a &lt; b has normal s_b - s_a through their midpoint, computed from the pair
    /// in index order, so the two cells on either side of a face cut by the very same plane and meet face to face.</item>
    /// <item>Order and culling: for a large piece, the plane among the nearest remaining sites' that keeps the fewest of
    /// its vertices (each cut reads the whole piece, the next ones only what it kept); for a small one the nearest
    /// remaining site's (its plane removes the most); a plane whose half-space holds the
    /// piece's bounds is skipped, one that excludes them ends the piece (it is not in the cell), and once the remaining
    /// sites are all more than twice as far from site i as any corner of the bounds, no remaining plane can cut it.</item>
    /// <item>Islands and the budget: what is left is split into its connected parts, each with its planar regions
    /// triangulated again once (<see cref="PlanarRegionMerger"/>) and its vertices closer than the 1e-6 weld joined
    /// (<see cref="PieceSnap"/>); when the cell's parts of all the input pieces exceed the cell's share of the piece
    /// budget, the smallest stay together in one piece.</item>
    /// </list>
    /// Deterministic: the output depends only on the input pieces, the sites and the cell index.
    /// </summary>
    internal static partial class VoronoiCell
    {
        /// <summary>
        /// Replaces <paramref name="output"/> and <paramref name="outputPieces"/> with cell <paramref name="cell"/>'s
        /// parts of every piece of <paramref name="input"/>, each connected part a piece of its own, and at most
        /// <paramref name="budget"/> pieces (at least 1) whatever the number of input pieces and parts: beyond it the
        /// budget - 1 largest parts (by triangle count; of equal ones, the first) stay pieces and all the smaller ones
        /// are one piece together (as a plane generation keeps islands beyond its budget together, without a note:
        /// <see cref="FractureNotes.PartsMerged"/> is the root's, for an input of more parts than the budget). For a
        /// closed input (<paramref name="inputClosed"/>), a cut whose section does not close or cannot be capped is put
        /// off until the cell's other planes have cut the piece, and taken as it is only if it fails again:
        /// <see cref="FractureNotes.SectionUncapped"/>. Mass properties are left to the caller.
        /// </summary>
        public static FractureNotes Cut(in MeshBatch input, in NativeList<FracturePiece> inputPieces,
            in NativeList<float3> sites, int cell, int budget, bool inputClosed, in CutOptions options,
            ref MeshBatch output, ref NativeList<FracturePiece> outputPieces, ref VoronoiWorkspace work)
        {
            work.Grid.Build(input);
            return Cut(input, inputPieces, work.Grid, sites, cell, budget, inputClosed, 0.0, options, ref output,
                ref outputPieces, ref work);
        }

        /// <summary>As above, with <paramref name="grid"/> the grid over <paramref name="input"/>'s triangles
        /// (<see cref="VoronoiTriangleGrid"/>, built once per fracture by the <see cref="VoronoiTriangleGridJob"/>): the
        /// local kernel reads only the triangles near the cell through it, and its inside test's rays only those in
        /// their columns. For a closed input, a part whose volume is below <paramref name="volumeFloor"/> (the root's
        /// <see cref="FractureSettings.MinPieceVolumeFraction"/> of the input's volume; 0 joins nothing) joins the
        /// cell's largest part (<see cref="JoinDust"/>) before the budget is applied.</summary>
        public static unsafe FractureNotes Cut(in MeshBatch input, in NativeList<FracturePiece> inputPieces, in VoronoiTriangleGrid grid,
            in NativeList<float3> sites, int cell, int budget, bool inputClosed, double volumeFloor, in CutOptions options,
            ref MeshBatch output, ref NativeList<FracturePiece> outputPieces, ref VoronoiWorkspace work)
        {
            output.Clear(input.Layout);
            outputPieces.Clear();
            work.EntryParent.Clear();
            var notes = FractureNotes.None;
            if (cell < 0 || cell >= sites.Length)
                return notes;
            SortOthers(sites, cell, ref work);
            for (int p = 0; p < input.Count; p++)
            {
                // While the output is empty (the cell's first piece, and for a one-piece input its only one), the kernel
                // writes straight into its buffers, which then hold the piece's mesh as a one-entry batch holds it, so
                // a one-part result is snapped in place and becomes the entry without a copy.
                bool inBatch = output.Count == 0;
                MeshBuffers target = inBatch ? AsMesh(output) : work.Current;
                int local = VoronoiLocalCut.Cut(input, p, grid, inputPieces[p].Bounds, sites, cell, inputClosed, options,
                    work.Order, work.DistanceSq, ref target, ref work.Local);
                if (local == VoronoiLocalCut.Failed)
                {
                    if (inBatch)
                        output.Clear(input.Layout);
                    work.SequentialPieces++;
                    if (!CutPiece(input, p, inputPieces[p].Bounds, sites, cell, inputClosed, options, ref output, ref work))
                        notes |= FractureNotes.SectionUncapped;
                }
                else
                {
                    work.LocalPieces++;
                    int parts = 0;
                    byte* far = null;
                    if (local == VoronoiLocalCut.Clipped)
                    {
                        far = FarMask(target.VertexCount, ref work.Local);
                        parts = IslandLabeler.Label(target, far, ref work.Islands);
                    }
                    if (parts > 0)
                        AppendParts(parts, false, ref target, inBatch, far, ref output, ref work);
                    else
                    {
                        if (inBatch)
                            output.Clear(input.Layout);
                        if (local == VoronoiLocalCut.Whole)
                            output.AddFrom(input, p);
                    }
                }
                while (work.EntryParent.Length < output.Count)
                    work.EntryParent.Add(p);
            }
            if (inputClosed && volumeFloor > 0.0 && output.Count > 1)
                JoinDust(volumeFloor, ref output, ref work);
            if (output.Count > math.max(1, budget))
                MergeSmallest(math.max(1, budget), ref output, ref work);
            int cellId = FracturePlanner.ChildId(0, cell);
            for (int index = 0; index < output.Count; index++)
            {
                FracturePiece parent = inputPieces[work.EntryParent[index]];
                outputPieces.Add(new FracturePiece
                {
                    Generation = 1,
                    Id = FracturePlanner.ChildId(cellId ^ parent.Id, index),
                    Parent = parent.Id,
                    Bounds = FractureMass.Bounds(output, index),
                });
            }
            return notes;
        }

        // States of a plane in work.Done for the piece being cut.
        const byte k_Pending = 0, k_Used = 1, k_Deferred = 2, k_Retry = 3;

        static bool IsPending(byte state) => state == k_Pending || state == k_Retry;

        // Cuts piece p by the cell's planes and appends what is left, each connected part a piece, to the output. A
        // cut of a closed piece whose section does not close (an open chain) or leaves a loop uncapped would leave
        // the piece open, and a cut the plane cut nudged off its plane (a pinched section) would leave a slab
        // that the neighbouring cell, cut by the exact plane, overlaps or misses: the plane is put off (the others
        // cut the piece first, so its section is then another, smaller polygon) and tried once more at the end;
        // false when a section failed to close again and was taken as it was.
        static unsafe bool CutPiece(in MeshBatch input, int p, Aabb bounds, in NativeList<float3> sites, int cell,
            bool inputClosed, in CutOptions options, ref MeshBatch output, ref VoronoiWorkspace work)
        {
            bool capped = true, closed = inputClosed;
            float3 site = sites[cell];
            bool inPlace = true;
            MeshSource source = MeshSource.From(input, p);
            work.Done.Clear();
            work.Done.Resize(work.Order.Length, NativeArrayOptions.ClearMemory);
            int nearest = 0;
            bool weigh = true;
            bool deferred = false;
            while (true)
            {
                while (nearest < work.Order.Length && !IsPending(work.Done[nearest]))
                    nearest++;
                if (nearest == work.Order.Length || 0.25f * work.DistanceSq[nearest] > FarthestCornerSq(bounds, site))
                {
                    if (!deferred)
                        break;
                    deferred = false;
                    for (int d = 0; d < work.Done.Length; d++)
                        if (work.Done[d] == k_Deferred)
                            work.Done[d] = k_Retry;
                    nearest = 0;
                    weigh = true;
                    continue;
                }
                int k = weigh ? NextPlane(source, sites, cell, nearest, ref work) : nearest;
                weigh = false;
                byte state = work.Done[k];
                work.Done[k] = k_Used;
                int other = work.Order[k];
                CutPlane plane = Bisector(sites, cell, other);
                float keep = cell > other ? 1f : -1f;
                float3 normal = plane.Normal;
                float centre = keep * plane.SignedDistance(bounds.Center);
                float reach = math.dot(math.abs(normal), bounds.Extents);
                if (centre - reach >= 0f)
                    continue;
                if (centre + reach <= 0f)
                    return capped;
                int sides = SidesOf(source, plane, keep);
                if (sides == 1)
                    continue;
                if (sides == -1)
                    return capped;

                CutResult result = PlaneCut.CutOwnPiece(source, plane, options, ref work.Positive, ref work.Negative, ref work.Cut);
                if (result.Status == CutStatus.NotCut)
                {
                    if (result.WholeSide == (int)keep)
                        continue;
                    return capped;
                }
                if (result.Status != CutStatus.Cut)
                    continue;
                bool open = closed && (result.OpenChainCount != 0 || result.UncappedLoopCount != 0);
                if ((open || result.NudgeCount != 0) && state == k_Pending)
                {
                    work.Done[k] = k_Deferred;
                    deferred = true;
                    weigh = true;
                    continue;
                }
                if (open)
                {
                    capped = false;
                    closed = false;
                }
                work.KeepSide(keep > 0f);
                inPlace = false;
                weigh = true;
                source = MeshSource.From(work.Current);
                bounds = BoundsOf(work.Current);
                if (work.Current.IndexCount == 0)
                    return capped;
            }

            if (inPlace)
            {
                output.AddFrom(input, p);
                return capped;
            }
            int parts = IslandSplitter.CountCutOutput(work.Current, ref work.Islands);
            if (parts == 0)
                return capped;
            AppendParts(parts, true, ref work.Current, false, null, ref output, ref work);
            return capped;
        }

        /// <summary>How much the planar-region merge of a finished part may move its volume, relative to it
        /// (<see cref="AppendParts"/>): the cells' parts together then move the total by at most half of the 1e-6
        /// relative the volumes must add up within.</summary>
        public const double MergeVolumeTolerance = 5e-7;

        // Appends the parts of work.Current (parts of them), each with its planar regions triangulated again from their
        // boundaries (PlanarRegionMerger): a cell face's cap is made when its plane cuts a piece larger than the cell
        // and split by every later plane that crosses it; once no plane cuts the part again, the face gets back one
        // triangulation of its polygon. The merge takes a region within a tolerance of planar: a cap whose section took
        // input vertices within the cut's tolerance of its plane is not exactly planar, and its new triangulation moves
        // the volume a little; a part whose volume moves by more than MergeVolumeTolerance of it is appended as
        // the cuts left it. (Merging after every cut, as the plane fracture does, would let the next cuts read fewer
        // cap triangles, but a region that is not exactly planar moves slivers of both signs that a later cut keeps
        // only some of: fandisk into 128 cells, seed 3, then lost 3e-6 of its volume.) Then each part's vertices closer
        // than the closedness weld are joined (PieceSnap). Without `merge` (the local kernel's parts, whose cell faces
        // are triangulated once already) the parts are only snapped. `current` holds the parts: work.Current, or with
        // `inBatch` the empty output's own buffers (AsMesh), which end as the output's entries. `far`: the local
        // kernel's vertices at far input positions (FarMask), or null.
        static unsafe void AppendParts(int parts, bool merge, ref MeshBuffers current, bool inBatch, byte* far,
            ref MeshBatch output, ref VoronoiWorkspace work)
        {
            if (!merge && parts == 1)
            {
                // One part with nothing to merge: snapped where it is, not copied through the batches, its input
                // vertices far from every cell face left out of the snap's search (VoronoiLocalCut.FaceReach).
                PieceSnap.Snap(ref current, far, ref work.Snap);
                if (inBatch)
                {
                    if (current.IndexCount > 0)
                        output.Entries.Add(new MeshBatchEntry
                        {
                            VertexCount = current.VertexCount,
                            IndexCount = current.IndexCount,
                            SubMeshCount = current.SubMeshCount,
                        });
                    else
                        output.Clear(output.Layout);
                }
                else if (current.IndexCount > 0)
                    output.Add(current);
                return;
            }
            var merged = work.Merged;
            var unmerged = work.Unmerged;
            merged.Clear(current.Layout);
            unmerged.Clear(current.Layout);
            if (parts == 1)
                merged.Add(current);
            else
                IslandSplitter.AppendCounted(current, parts, ref merged, ref work.Islands);
            if (inBatch)
                output.Clear(output.Layout);
            if (merge)
            {
                for (int i = 0; i < merged.Count; i++)
                    unmerged.AddFrom(merged, i);
                PlanarRegionMerger.Simplify(ref merged, 0, ref work.Merge);
            }
            for (int i = 0; i < merged.Count; i++)
            {
                if (merge)
                {
                    double before = MeshStats.SignedVolume(MeshSource.From(unmerged, i));
                    double after = MeshStats.SignedVolume(MeshSource.From(merged, i));
                    if (math.abs(after - before) <= MergeVolumeTolerance * math.abs(before))
                        merged.CopyTo(i, ref work.Positive);
                    else
                        unmerged.CopyTo(i, ref work.Positive);
                }
                else
                    merged.CopyTo(i, ref work.Positive);
                PieceSnap.Snap(ref work.Positive, ref work.Snap);
                // A part within the weld in every direction folds flat: nothing of it is left to be a piece.
                if (work.Positive.IndexCount > 0)
                    output.Add(work.Positive);
            }
            work.Merged = merged;
            work.Unmerged = unmerged;
        }

        // The buffers of an empty batch as a mesh: what the kernel writes there is the batch's first entry's mesh (its
        // indices and submesh ranges are relative to the entry's starts, all 0).
        static MeshBuffers AsMesh(in MeshBatch batch)
        {
            return new MeshBuffers
            {
                Layout = batch.Layout,
                Positions = batch.Positions,
                Attributes = batch.Attributes,
                Indices = batch.Indices,
                SubMeshes = batch.SubMeshes,
            };
        }

        // One byte per vertex of the local kernel's output, 1 for those it copied from input vertices far from every
        // cell face (VoronoiLocalScratch.FarOutput).
        static unsafe byte* FarMask(int vertexCount, ref VoronoiLocalScratch local)
        {
            local.FarMask.ResizeUninitialized(vertexCount);
            byte* mask = local.FarMask.GetUnsafePtr();
            UnsafeUtility.MemClear(mask, vertexCount);
            int* far = local.FarOutput.GetUnsafePtr();
            for (int i = 0; i < local.FarOutput.Length; i++)
                mask[far[i]] = 1;
            return mask;
        }

        /// <summary>Planes among the nearest remaining sites' that <see cref="NextPlane"/> weighs for a large piece.</summary>
        public const int Candidates = 8;
        /// <summary>Pieces with fewer vertices than this are cut nearest site first, without weighing.</summary>
        public const int WeighedMinVertices = 512;
        /// <summary>About how many of a piece's vertices (evenly strided) a candidate plane is weighed on.</summary>
        public const int WeighedSamples = 1024;

        // Every cut reads the whole piece it cuts: for a large piece just made (or the input piece), the position in
        // work.Order of the plane, among the nearest remaining sites', whose kept side holds the fewest of its
        // vertices (so the next cuts read less); otherwise the nearest remaining site's. The count is over about WeighedSamples vertices, evenly
        // strided: far cheaper than the cut, which reads and writes every vertex.
        static unsafe int NextPlane(in MeshSource mesh, in NativeList<float3> sites, int cell, int nearest,
            ref VoronoiWorkspace work)
        {
            if (mesh.VertexCount < WeighedMinVertices)
                return nearest;
            int best = nearest, bestKept = int.MaxValue, weighed = 0;
            int stride = math.max(1, mesh.VertexCount / WeighedSamples);
            for (int k = nearest; k < work.Order.Length && weighed < Candidates; k++)
            {
                if (!IsPending(work.Done[k]))
                    continue;
                weighed++;
                int other = work.Order[k];
                CutPlane plane = Bisector(sites, cell, other);
                float keep = cell > other ? 1f : -1f;
                int kept = 0;
                for (int v = 0; v < mesh.VertexCount; v += stride)
                {
                    if (keep * plane.SignedDistance(mesh.Positions[v]) > 0f)
                        kept++;
                }
                if (kept < bestKept)
                {
                    best = k;
                    bestKept = kept;
                }
            }
            return best;
        }

        /// <summary>The bisector plane of sites <paramref name="a"/> and <paramref name="b"/>, the same for either
        /// order: its normal points from the lower-indexed site to the higher one.</summary>
        public static CutPlane Bisector(in NativeList<float3> sites, int a, int b)
        {
            int low = math.min(a, b), high = math.max(a, b);
            float3 from = sites[low], to = sites[high];
            return CutPlane.FromPointNormal((from + to) * 0.5f, to - from);
        }

        // The other sites in work.Order, nearest first (ties by index), with their squared distances.
        static void SortOthers(in NativeList<float3> sites, int cell, ref VoronoiWorkspace work)
        {
            work.Order.Clear();
            work.DistanceSq.Clear();
            float3 site = sites[cell];
            for (int j = 0; j < sites.Length; j++)
            {
                if (j == cell)
                    continue;
                float d = math.distancesq(sites[j], site);
                int at = work.Order.Length;
                work.Order.Add(j);
                work.DistanceSq.Add(d);
                while (at > 0 && work.DistanceSq[at - 1] > d)
                {
                    work.Order[at] = work.Order[at - 1];
                    work.DistanceSq[at] = work.DistanceSq[at - 1];
                    at--;
                }
                work.Order[at] = j;
                work.DistanceSq[at] = d;
            }
        }

        // +1 when every vertex of the mesh lies strictly on the kept side of the plane (the cut would keep it whole), -1
        // when every vertex lies strictly on the other side, 0 otherwise (the cut decides, with its tolerance): a plane
        // that misses the piece costs one pass over its positions instead of a cut that copies it.
        static unsafe int SidesOf(in MeshSource mesh, CutPlane plane, float keep)
        {
            bool kept = false, dropped = false;
            for (int v = 0; v < mesh.VertexCount; v++)
            {
                float d = keep * plane.SignedDistance(mesh.Positions[v]);
                if (d > 0f)
                    kept = true;
                else if (d < 0f)
                    dropped = true;
                else
                    return 0;
                if (kept && dropped)
                    return 0;
            }
            return kept ? 1 : -1;
        }

        static float FarthestCornerSq(Aabb bounds, float3 site)
        {
            float3 far = math.max(math.abs(bounds.Min - site), math.abs(bounds.Max - site));
            return math.lengthsq(far);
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
