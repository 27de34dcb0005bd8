// Gives each planar region of a fracture piece back its polygon once a later cut has crossed it: the region's
// triangles are replaced by a triangulation of its boundary without interior points. This file writes the piece
// again and checks its new edges; PlanarRegionFinder finds the regions (union-find), PlanarRegionAnalyser checks one,
// PlanarSharedRuns drops the points two regions share on a straight run, PlanarRegionTriangulator re-triangulates.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// A cap is the report's centroid fan; a later cut crossing it splits its triangles four ways, and every
    /// crossing of a later generation splits more, as it does a flat face of the input. This pass runs on the
    /// pieces a cut has just made. A region is a piece's triangles of one submesh connected through shared vertex
    /// indices (a cap plane, since every cut gives its cap vertices of their own; a flat face whose vertices are its
    /// own). A region that is planar, edge-manifold, with one boundary edge out of every boundary point and
    /// attributes that are one affine function of the position in its plane (caps always: constant normal, tangent
    /// and colour, planar UVs) is triangulated again from its boundary loops with <see cref="CapTriangulator"/>,
    /// by ear clipping, without interior points: b boundary points and h holes give b + 2h - 2 triangles. Before
    /// that, a boundary point that exactly two such regions share and nothing else uses, in the middle of a
    /// straight run on both (the line where two planes meet), is dropped from both boundaries. A region with one
    /// interior point (a fresh cap's centre) keeps the report's fan around it when that point sees every edge.
    ///
    /// Every boundary point kept and every boundary edge not spanning dropped points stays, and the dropped
    /// points leave both regions along the same straight edge, so the piece stays closed, its volume is the same
    /// to float rounding, and attributes interpolate to the same values (they are affine on each region). A
    /// region is left as it was when a check fails (a loop the triangulator leaves open, a triangle count other
    /// than the polygon's, a folded triangle, new edges that do not close against the boundary). When a region
    /// with dropped points fails, or a new edge would run where another edge already does, the piece is merged
    /// again without dropping any point, and left as it was when that fails too.
    /// </summary>
    internal static unsafe class PlanarRegionMerger
    {
        /// <summary>Re-triangulates the crossed planar regions of pieces [<paramref name="firstPiece"/>, Count) of
        /// <paramref name="batch"/>, which must be its last pieces with nothing written after them, and drops the
        /// vertices no triangle uses any more, moving the pieces down in place. Returns the number of triangles
        /// removed.</summary>
        public static int Simplify(ref MeshBatch batch, int firstPiece, ref PlanarMergeScratch s)
        {
            return Simplify(ref batch, firstPiece, -1, ref s);
        }

        /// <summary>As <see cref="Simplify(ref MeshBatch, int, ref PlanarMergeScratch)"/>, searching regions only in
        /// submesh <paramref name="onlySubMesh"/> (every submesh when it is negative): the triangles of the others
        /// are kept as they are, and cost one pass over their indices.</summary>
        public static int Simplify(ref MeshBatch batch, int firstPiece, int onlySubMesh, ref PlanarMergeScratch s)
        {
            return Simplify(ref batch, firstPiece, onlySubMesh, -1, ref s);
        }

        /// <summary>As <see cref="Simplify(ref MeshBatch, int, int, ref PlanarMergeScratch)"/>, where piece
        /// <paramref name="firstPiece"/>, when <paramref name="firstLeadingVertices"/> is not negative, is a plane cut's
        /// side as <see cref="PlaneCutter"/> wrote it, <paramref name="firstLeadingVertices"/> being the number of its
        /// vertices the submeshes before <paramref name="onlySubMesh"/> use (<see cref="CutScratch"/>'s
        /// LeadingVertexCounts): then the search reads no index of those submeshes to know which vertices are the
        /// searched submesh's own. The same pieces either way.</summary>
        public static int Simplify(ref MeshBatch batch, int firstPiece, int onlySubMesh, int firstLeadingVertices,
            ref PlanarMergeScratch s)
        {
            if (firstPiece >= batch.Count)
                return 0;
            MeshBatchEntry first = batch.Entries[firstPiece];
            int vCursor = first.VertexStart, iCursor = first.IndexStart;
            int removed = 0;
            for (int k = firstPiece; k < batch.Count; k++)
            {
                MeshBatchEntry e = batch.Entries[k];
                // Without dropping shared points when that fails: the regions' interior points still go.
                int leading = k == firstPiece ? firstLeadingVertices : -1;
                bool changed = SubMeshesInOrder(batch, e) && MergePiece(batch, e, onlySubMesh, leading, ref s);
                int indexCount = e.IndexCount;
                if (changed)
                    Rewrite(ref batch, ref e, vCursor, iCursor, ref s);
                else
                    Move(ref batch, ref e, vCursor, iCursor);
                removed += (indexCount - e.IndexCount) / 3;
                batch.Entries[k] = e;
                vCursor += e.VertexCount;
                iCursor += e.IndexCount;
            }
            batch.Positions.ResizeUninitialized(vCursor);
            batch.Attributes.ResizeUninitialized(vCursor * batch.Layout.Stride);
            batch.Indices.ResizeUninitialized(iCursor);
            return removed;
        }

        /// <summary>Appends <paramref name="mesh"/> (one piece, of the batch's layout) to <paramref name="batch"/> as
        /// <see cref="Simplify(ref MeshBatch, int, int, ref PlanarMergeScratch)"/> would leave it after
        /// <see cref="MeshBatch.Add"/>, the same bytes, but read where it lies and written once: its new triangles and
        /// the vertices they use, or the mesh as it is when nothing changes. Returns the number of triangles removed
        /// (-1, with nothing appended, for a mesh of another layout, as <see cref="MeshBatch.Add"/>).</summary>
        public static int AppendSimplified(ref MeshBatch batch, in MeshBuffers mesh, int onlySubMesh, ref PlanarMergeScratch s)
        {
            return AppendSimplified(ref batch, mesh, onlySubMesh, -1, ref s);
        }

        /// <summary>As <see cref="AppendSimplified(ref MeshBatch, in MeshBuffers, int, ref PlanarMergeScratch)"/>, for a
        /// plane cut's side as <see cref="PlaneCutter"/> wrote it when <paramref name="leadingVertices"/> is not
        /// negative (see <see cref="Simplify(ref MeshBatch, int, int, int, ref PlanarMergeScratch)"/>).</summary>
        public static int AppendSimplified(ref MeshBatch batch, in MeshBuffers mesh, int onlySubMesh, int leadingVertices,
            ref PlanarMergeScratch s)
        {
            if (mesh.Layout != batch.Layout)
                return batch.Add(mesh) < 0 ? -1 : 0;
            var source = OnePieceView(mesh, out MeshBatchEntry e);
            if (!(SubMeshesInOrder(source, e) && MergePiece(source, e, onlySubMesh, leadingVertices, ref s)))
            {
                batch.Add(mesh);
                return 0;
            }
            int* old = mesh.Indices.GetUnsafePtr();
            int kept = MarkUsed(e.VertexCount, old, ref s);
            int* remap = s.Remap.GetUnsafePtr();
            int stride = batch.Layout.Stride;
            int leading = s.KeptIndexCount;
            var entry = new MeshBatchEntry
            {
                VertexStart = batch.Positions.Length,
                VertexCount = kept,
                IndexStart = batch.Indices.Length,
                IndexCount = leading + s.NewIndices.Length,
                SubMeshStart = batch.SubMeshes.Length,
                SubMeshCount = e.SubMeshCount,
            };
            batch.Positions.ResizeUninitialized(entry.VertexStart + kept);
            batch.Attributes.ResizeUninitialized((entry.VertexStart + kept) * stride);
            batch.Indices.ResizeUninitialized(entry.IndexStart + entry.IndexCount);
            batch.SubMeshes.ResizeUninitialized(entry.SubMeshStart + entry.SubMeshCount);
            float3* fromPos = mesh.Positions.GetUnsafePtr();
            float* fromAttr = mesh.Attributes.GetUnsafePtr();
            float3* pos = batch.Positions.GetUnsafePtr() + entry.VertexStart;
            float* attr = batch.Attributes.GetUnsafePtr() + (long)entry.VertexStart * stride;
            for (int v = 0; v < e.VertexCount; v++)
            {
                int to = remap[v];
                if (to < 0)
                    continue;
                pos[to] = fromPos[v];
                UnsafeUtility.MemCpy(attr + (long)to * stride, fromAttr + (long)v * stride, (long)stride * sizeof(float));
            }
            int* fresh = s.NewIndices.GetUnsafePtr();
            int* idx = batch.Indices.GetUnsafePtr() + entry.IndexStart;
            for (int j = 0; j < leading; j++)
                idx[j] = remap[old[j]];
            for (int j = leading; j < entry.IndexCount; j++)
                idx[j] = remap[fresh[j - leading]];
            int written = 0;
            for (int sm = 0; sm < e.SubMeshCount; sm++)
            {
                int count = s.SubMeshCounts[sm];
                batch.SubMeshes[entry.SubMeshStart + sm] = new SubMeshRange(written, count);
                written += count;
            }
            batch.Entries.Add(entry);
            return (e.IndexCount - entry.IndexCount) / 3;
        }

        // Submesh ranges back to back from 0 to the piece's index count, as the cut writes them.
        internal static bool SubMeshesInOrder(in MeshBatch batch, in MeshBatchEntry e)
        {
            int running = 0;
            for (int sm = 0; sm < e.SubMeshCount; sm++)
            {
                SubMeshRange r = batch.SubMeshes[e.SubMeshStart + sm];
                if (r.IndexStart != running || r.IndexCount < 0 || r.IndexCount % 3 != 0)
                    return false;
                running += r.IndexCount;
            }
            return running == e.IndexCount;
        }

        /// <summary>Whether piece <paramref name="piece"/> of <paramref name="batch"/> has a region the merge would
        /// take (planar, edge-manifold, affine attributes) in a submesh other than <paramref name="exceptSubMesh"/>:
        /// for a fracture's input, whether its own submeshes have flat faces whose vertices are their own.</summary>
        public static bool HasPlanarRegion(in MeshBatch batch, int piece, int exceptSubMesh, ref PlanarMergeScratch s)
        {
            MeshBatchEntry e = batch.Entries[piece];
            if (!SubMeshesInOrder(batch, e) || PlanarRegionFinder.FindRegions(batch, e, -1, false, ref s) == 0)
                return false;
            for (int r = 0; r < s.Regions.Length; r++)
            {
                ref PlanarRegion region = ref s.Regions.ElementAt(r);
                if (region.Valid && region.SubMesh != exceptSubMesh)
                    return true;
            }
            return false;
        }

        // The mesh's lists seen as a batch of one piece, its entry in `entry` (no entry list: the merge reads the lists
        // only).
        static MeshBatch OnePieceView(in MeshBuffers mesh, out MeshBatchEntry entry)
        {
            entry = new MeshBatchEntry
            {
                VertexCount = mesh.Positions.Length,
                IndexCount = mesh.Indices.Length,
                SubMeshCount = mesh.SubMeshes.Length,
            };
            return new MeshBatch
            {
                Layout = mesh.Layout,
                Positions = mesh.Positions,
                Attributes = mesh.Attributes,
                Indices = mesh.Indices,
                SubMeshes = mesh.SubMeshes,
            };
        }

        /// <summary><see cref="HasPlanarRegion(in MeshBatch, int, int, ref PlanarMergeScratch)"/> of
        /// <paramref name="mesh"/> (valid) as a batch's one piece, in any of its submeshes: the same answer as for
        /// that piece with empty submeshes appended, excepting one of those.</summary>
        public static bool HasPlanarRegion(in MeshBuffers mesh, ref PlanarMergeScratch s)
        {
            var source = OnePieceView(mesh, out MeshBatchEntry e);
            if (!SubMeshesInOrder(source, e) || PlanarRegionFinder.FindRegions(source, e, -1, false, ref s) == 0)
                return false;
            for (int r = 0; r < s.Regions.Length; r++)
                if (s.Regions.ElementAt(r).Valid)
                    return true;
            return false;
        }

        // Fills s.NewIndices with the piece's new index buffer, submesh by submesh (s.SubMeshCounts); false when
        // nothing changes. The regions (of submesh onlySubMesh only, when it is >= 0) are found and checked once;
        // their triangles are written first with the shared points on straight runs dropped, and again without
        // dropping any point when that fails. leadingVertices: see FindRegions.
        static bool MergePiece(in MeshBatch batch, in MeshBatchEntry e, int onlySubMesh, int leadingVertices,
            ref PlanarMergeScratch s)
        {
            int validCount = PlanarRegionFinder.FindRegions(batch, e, onlySubMesh, true, leadingVertices, ref s);
            if (validCount < 0 || (validCount == 0 && s.Deferred.Length < 2))
                return false;
            float3* p = batch.Positions.GetUnsafePtr() + e.VertexStart;
            float* attributes = batch.Attributes.GetUnsafePtr() + (long)e.VertexStart * batch.Layout.Stride;
            int* tri = batch.Indices.GetUnsafePtr() + e.IndexStart;
            SubMeshRange* ranges = batch.SubMeshes.GetUnsafePtr() + e.SubMeshStart;
            PlanarSharedRuns.ComputePositionIds(p, e.VertexCount, ref s);
            validCount += PlanarRegionFinder.CheckDeferred(p, attributes, batch.Layout.Stride, tri, onlySubMesh, ref s);
            if (validCount == 0)
                return false;
            if (EmitPiece(p, tri, ranges, e.SubMeshCount, onlySubMesh, true, validCount, out int dropped, ref s))
                return true;
            // Nothing was dropped: the same triangles without dropping would fail the same way.
            if (dropped == 0)
                return false;
            byte* flags = s.Flags.GetUnsafePtr();
            for (int i = 0; i < s.Boundary.Length; i++)
                flags[s.Boundary[i]] &= 0xFD;
            return EmitPiece(p, tri, ranges, e.SubMeshCount, onlySubMesh, false, validCount, out dropped, ref s);
        }

        // Writes the piece's regions of s.Regions (found and checked by MergePiece) into s.NewIndices, the valid
        // ones with interior points or dropped boundary points triangulated again; false when nothing changes, or
        // when a region whose boundary points were dropped could not be triangulated again (its neighbour regions
        // dropped the same points) or a new edge does not pair up. Shared points on straight runs are dropped
        // (flag 2, counted in dropped) only with dropRuns.
        static bool EmitPiece(float3* p, int* tri, SubMeshRange* ranges, int subMeshCount, int onlySubMesh, bool dropRuns,
            int validCount, out int dropped, ref PlanarMergeScratch s)
        {
            byte* flags = s.Flags.GetUnsafePtr();
            int* order = s.Order.GetUnsafePtr();
            // Boundary points two regions share and nothing else uses, in the middle of a straight run on both
            // (the line where two planes meet), are dropped from both boundaries.
            dropped = dropRuns && validCount >= 2 ? PlanarSharedRuns.Drop(p, ref s) : 0;

            s.NewIndices.Clear();
            s.SubMeshCounts.Clear();
            s.CheckEdges.Clear();
            // When the searched submesh is the last, the submeshes before it stay where they are (s.KeptIndexCount
            // leading indices of the piece), not copied into s.NewIndices.
            bool keepLeading = onlySubMesh >= 0 && onlySubMesh == subMeshCount - 1;
            s.KeptIndexCount = 0;
            bool changed = false;
            for (int sm = 0; sm < subMeshCount; sm++)
            {
                int before = s.NewIndices.Length;
                if (onlySubMesh >= 0 && sm != onlySubMesh)
                {
                    // Not searched: its triangles as they are.
                    if (keepLeading)
                        s.KeptIndexCount += ranges[sm].IndexCount;
                    else
                        s.NewIndices.AddRange(tri + ranges[sm].IndexStart, ranges[sm].IndexCount);
                    s.SubMeshCounts.Add(ranges[sm].IndexCount);
                    continue;
                }
                for (int r = 0; r < s.Regions.Length; r++)
                {
                    // By reference: a region is a large struct, and most are skipped on their submesh.
                    ref PlanarRegion region = ref s.Regions.ElementAt(r);
                    if (region.SubMesh != sm)
                        continue;
                    bool hasDropped = false;
                    if (region.Valid && dropped > 0)
                        for (int i = 0; i < region.BoundaryCount; i++)
                            hasDropped |= (flags[s.Boundary[region.BoundaryStart + i]] & 2) != 0;
                    if (region.Valid && (hasDropped || region.InteriorCount >= 2) && PlanarRegionTriangulator.Retriangulate(p, tri, r, region, hasDropped, ref s))
                    {
                        changed = true;
                        continue;
                    }
                    if (hasDropped)
                        return false;
                    for (int i = region.OrderStart; i < region.OrderEnd; i++)
                    {
                        int t = order[i];
                        s.NewIndices.Add(tri[3 * t]);
                        s.NewIndices.Add(tri[3 * t + 1]);
                        s.NewIndices.Add(tri[3 * t + 2]);
                    }
                }
                s.SubMeshCounts.Add(s.NewIndices.Length - before);
            }
            if (!changed)
                return false;
            return NewEdgesPaired(tri, ref s);
        }

        // Whether every new edge (a diagonal, or a boundary edge spanning dropped points) is used by exactly two
        // triangles of the new piece, once each way, by position: a diagonal may not run where an edge of another
        // region already does.
        static bool NewEdgesPaired(int* tri, ref PlanarMergeScratch s)
        {
            int* id = s.PositionId.GetUnsafePtr();
            ref var uses = ref s.Cap.FlipEdges;
            int checkCount = s.CheckEdges.Length;
            uses.Reset(checkCount);
            s.PositionMark.ResizeUninitialized(s.PositionCount.Length);
            byte* mark = s.PositionMark.GetUnsafePtr();
            UnsafeUtility.MemClear(mark, s.PositionCount.Length);
            for (int i = 0; i < checkCount; i++)
            {
                int2 edge = s.CheckEdges[i];
                int a = id[edge.x], b = id[edge.y];
                if (a == b)
                    return false;
                uses.Set(EdgeMap.PairKey(a, b), 0);
                mark[a] = 1;
                mark[b] = 1;
            }
            // The marks per vertex, so the pass over the triangles reads one byte per corner. Of the vertices before
            // SearchFirst only those listed in SharedBefore have a position id.
            int vertexCount = s.PositionId.Length;
            int first = s.SearchFirst;
            s.VertexMark.ResizeUninitialized(vertexCount);
            byte* vertexMark = s.VertexMark.GetUnsafePtr();
            UnsafeUtility.MemClear(vertexMark, first);
            int* shared = s.SharedBefore.GetUnsafePtr();
            for (int i = 0; i < s.SharedBefore.Length; i++)
                vertexMark[shared[i]] = mark[id[shared[i]]];
            for (int v = first; v < vertexCount; v++)
                vertexMark[v] = id[v] >= 0 ? mark[id[v]] : (byte)0;
            CountUses(tri, s.KeptIndexCount, id, vertexMark, ref uses);
            CountUses(s.NewIndices.GetUnsafePtr(), s.NewIndices.Length, id, vertexMark, ref uses);
            for (int i = 0; i < checkCount; i++)
            {
                int2 edge = s.CheckEdges[i];
                if (!uses.TryGetValue(EdgeMap.PairKey(id[edge.x], id[edge.y]), out int count) || count != 65537)
                    return false;
            }
            return true;
        }

        // Counts the uses of the edges in the map: 1 from the lower position id to the higher, 65536 the other way.
        // Only edges between marked vertices (at the ends of the map's edges) are looked up.
        static void CountUses(int* tri, int indexCount, int* id, byte* vertexMark, ref EdgeMap uses)
        {
            for (int i = 0; i + 2 < indexCount; i += 3)
                for (int j = 0; j < 3; j++)
                {
                    int va = tri[i + j], vb = tri[i + (j + 1) % 3];
                    if ((vertexMark[va] & vertexMark[vb]) == 0)
                        continue;
                    int a = id[va], b = id[vb];
                    int* count = uses.ValueOf(EdgeMap.PairKey(a, b));
                    if (count != null)
                        *count += a < b ? 1 : 65536;
                }
        }

        // s.Remap: for each of the piece's vertexCount vertices, its number among those the new piece uses (the
        // s.KeptIndexCount leading indices of tri, then s.NewIndices; in vertex order), or -1 when no new triangle
        // uses it. Returns how many are used.
        static int MarkUsed(int vertexCount, int* tri, ref PlanarMergeScratch s)
        {
            s.Remap.ResizeUninitialized(vertexCount);
            int* remap = s.Remap.GetUnsafePtr();
            UnsafeUtility.MemSet(remap, 0xFF, (long)vertexCount * sizeof(int));
            for (int j = 0; j < s.KeptIndexCount; j++)
                remap[tri[j]] = 0;
            int* fresh = s.NewIndices.GetUnsafePtr();
            int indexCount = s.NewIndices.Length;
            for (int j = 0; j < indexCount; j++)
                remap[fresh[j]] = 0;
            int kept = 0;
            for (int v = 0; v < vertexCount; v++)
                if (remap[v] >= 0)
                    remap[v] = kept++;
            return kept;
        }

        // Writes the piece at the cursors with its new index buffer and only the vertices still used.
        static void Rewrite(ref MeshBatch batch, ref MeshBatchEntry e, int vCursor, int iCursor, ref PlanarMergeScratch s)
        {
            int vertexCount = e.VertexCount;
            int* old = batch.Indices.GetUnsafePtr() + e.IndexStart;
            int kept = MarkUsed(vertexCount, old, ref s);
            int* remap = s.Remap.GetUnsafePtr();
            int* fresh = s.NewIndices.GetUnsafePtr();
            int leading = s.KeptIndexCount;
            int indexCount = leading + s.NewIndices.Length;

            float3* pos = batch.Positions.GetUnsafePtr();
            float* attr = batch.Attributes.GetUnsafePtr();
            int stride = batch.Layout.Stride;
            for (int v = 0; v < vertexCount; v++)
            {
                int to = remap[v];
                if (to < 0)
                    continue;
                // Forward copies: the destination never lies after the source (to <= v, vCursor <= VertexStart).
                pos[vCursor + to] = pos[e.VertexStart + v];
                float* from = attr + (long)(e.VertexStart + v) * stride;
                float* dest = attr + (long)(vCursor + to) * stride;
                for (int j = 0; j < stride; j++)
                    dest[j] = from[j];
            }

            // The leading indices move down (forward, each read before it is overwritten); the others are in scratch
            // memory, so the piece's old ones may be overwritten freely.
            int* idx = batch.Indices.GetUnsafePtr() + iCursor;
            for (int j = 0; j < leading; j++)
                idx[j] = remap[old[j]];
            for (int j = leading; j < indexCount; j++)
                idx[j] = remap[fresh[j - leading]];
            int written = 0;
            for (int sm = 0; sm < e.SubMeshCount; sm++)
            {
                int count = s.SubMeshCounts[sm];
                batch.SubMeshes[e.SubMeshStart + sm] = new SubMeshRange(written, count);
                written += count;
            }
            e.VertexStart = vCursor;
            e.VertexCount = kept;
            e.IndexStart = iCursor;
            e.IndexCount = indexCount;
        }

        // Moves an unchanged piece down to the cursors (the destination never lies after the source).
        static void Move(ref MeshBatch batch, ref MeshBatchEntry e, int vCursor, int iCursor)
        {
            if (vCursor != e.VertexStart)
            {
                int stride = batch.Layout.Stride;
                MoveDown((byte*)batch.Positions.GetUnsafePtr(), (long)vCursor * sizeof(float3),
                    (long)e.VertexStart * sizeof(float3), (long)e.VertexCount * sizeof(float3));
                MoveDown((byte*)batch.Attributes.GetUnsafePtr(), (long)vCursor * stride * sizeof(float),
                    (long)e.VertexStart * stride * sizeof(float), (long)e.VertexCount * stride * sizeof(float));
                e.VertexStart = vCursor;
            }
            if (iCursor != e.IndexStart)
            {
                MoveDown((byte*)batch.Indices.GetUnsafePtr(), (long)iCursor * sizeof(int), (long)e.IndexStart * sizeof(int),
                    (long)e.IndexCount * sizeof(int));
                e.IndexStart = iCursor;
            }
        }

        // Copies bytes [from, from + size) of buffer to [to, to + size), to < from, all multiples of 4, front to back:
        // in blocks of at most from - to bytes (no block overlaps its own source, and each overwrites only bytes
        // already copied), or word by word when that gap is short.
        static void MoveDown(byte* buffer, long to, long from, long size)
        {
            long gap = from - to;
            if (gap < 256 && gap < size)
            {
                int* dest = (int*)(buffer + to), source = (int*)(buffer + from);
                for (long j = 0; j < size / 4; j++)
                    dest[j] = source[j];
                return;
            }
            for (long offset = 0; offset < size; offset += gap)
                UnsafeUtility.MemCpy(buffer + to + offset, buffer + from + offset, gap < size - offset ? gap : size - offset);
        }
    }
}
