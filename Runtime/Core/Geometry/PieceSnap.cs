// Joins a finished piece's vertices that lie closer than the closedness weld without being equal.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// A piece cut by many planes can hold two cut points (on two edges of a sliver, or where a later plane crosses a
    /// cap edge next to an earlier cut point) closer together than <see cref="Weld"/>, the weld of the README's
    /// definition of closed, without being the same point: every edge still matches exactly, but a weld joins the two
    /// into a non-manifold edge, so the piece is not closed by that definition. This pass joins them, for the plane
    /// fracture's finished pieces and each part of a Voronoi cell alike, in expected linear time through a hash grid:
    /// <list type="bullet">
    /// <item>The vertices are taken in order, the cap vertices (those of the last sub-mesh's triangles) first, then
    /// the others; within each, those with more vertices at other positions within the weld first (the inside of a
    /// dense run of cut points before its ends, so a vertex beside the run does not take part of it and fold the
    /// surface across the run), then by index. A vertex not yet taken by a centre becomes one, and takes every vertex
    /// not yet taken that lies within <see cref="Weld"/> of it in every coordinate; each vertex moves onto its centre.
    /// So no vertex moves by more than the weld (a chain of close points along a sliver is not pulled into one), two
    /// centres are never within the weld of each other (the later one would have been taken by the earlier), and
    /// afterwards no two distinct positions are within it. Vertices at one position share their centre. A cap vertex moves only onto
    /// another cap vertex, so a cap two pieces share and both snap alike stays shared (their volumes still add up),
    /// and surface vertices move onto the caps. The choice depends only on the positions, the caps and the order.</item>
    /// <item>A triangle two of whose corners now share a position is dropped (it had no area beyond the weld), and so
    /// is every pair of triangles on the same three positions with opposite windings that the snap made (a sliver
    /// folded flat: together they bound no volume), so every edge stays matched; the vertices no triangle uses any
    /// more go, the others keep their order and attributes (a move of at most the weld). A pair the snap made has a
    /// corner on a position some vertex moved onto, so only the triangles with such a corner are paired (a few per
    /// piece; sorting every triangle and edge of a snapped piece would be a quarter of a Voronoi cell's work); a pair on
    /// positions no vertex moved onto was in the piece before (neither kernel makes one: the input's own, as in
    /// suzanne) and stays.</item>
    /// <item>Where the snap closed the neck between the piece and a wedge thinner than the weld (an edge then used by
    /// four triangles), the wedge goes too (<see cref="PieceSnapWedges"/>).</item>
    /// <item>A piece that no triangle would be left of (all of it within the weld) is left as it was.</item>
    /// </list>
    /// A piece without close vertices is not changed at all. Deterministic; touches only its arguments.
    /// </summary>
    internal static unsafe class PieceSnap
    {
        /// <summary>The weld of the README's definition of closed, in input units.</summary>
        public const float Weld = 1e-6f;

        // The grid's cells are 32 welds wide (a vertex near a cell face, which looks in the neighbour beyond it too, is
        // rare; a piece's vertices are far more than a cell apart but where they are close); a vertex within 1.25
        // welds of a cell face also looks in the neighbour beyond it, so any vertex within the weld on that axis is in
        // its own cell or that neighbour (the quarter weld to spare absorbs the rounding of p times the inverse size).
        const double k_Cell = 32.0 * Weld;
        const double k_InverseCell = 1.0 / k_Cell;
        const double k_Near = 1.25 / 32.0;

        // Beyond this magnitude a coordinate's neighbouring floats are more than a weld away (2^-19 below 32, more
        // above), so only vertices with the same coordinate can be within the weld: their cell on that axis is the
        // coordinate itself, and the cell index of a float beyond it (its bits, at least 2^30 in magnitude) never
        // equals a grid cell's (at most 1e6).
        const float k_GridLimit = 32f;

        /// <summary>Snaps <paramref name="mesh"/> as the type says; returns how many vertices moved.</summary>
        public static int Snap(ref MeshBuffers mesh, ref PieceSnapScratch s)
        {
            return Snap(ref mesh, null, ref s);
        }

        /// <summary>
        /// <see cref="Snap(ref MeshBuffers, ref PieceSnapScratch)"/>, where <paramref name="apart"/> (one byte per
        /// vertex, or null for none) marks the vertices the caller knows to have no vertex of the mesh at another
        /// position within <see cref="Weld"/> in every coordinate (a Voronoi cell's input vertices far from every cell
        /// face, <see cref="VoronoiLocalCut"/>): they are left out of the search, so only the rest pays for the grid.
        /// Such a vertex keeps its position and is its own centre; for a mesh whose marked vertices are as the caller
        /// says, the result is the whole search's, except that a marked vertex's exact twins (the same position at
        /// another index) are not given one centre, so a triangle with two corners at one marked position (degenerate
        /// already) is not dropped.
        /// </summary>
        public static int Snap(ref MeshBuffers mesh, byte* apart, ref PieceSnapScratch s)
        {
            int vertices = mesh.Positions.Length, indices = mesh.Indices.Length;
            int moved = Snap((float3*)mesh.Positions.GetUnsafePtr(), (float*)mesh.Attributes.GetUnsafePtr(), mesh.Layout.Stride,
                ref vertices, (int*)mesh.Indices.GetUnsafePtr(), ref indices, (SubMeshRange*)mesh.SubMeshes.GetUnsafePtr(),
                mesh.SubMeshes.Length, apart, ref s);
            mesh.Positions.ResizeUninitialized(vertices);
            mesh.Attributes.ResizeUninitialized(vertices * mesh.Layout.Stride);
            mesh.Indices.ResizeUninitialized(indices);
            return moved;
        }

        /// <summary>
        /// Snaps every mesh of <paramref name="batch"/> whose piece in <paramref name="pieces"/> was made by a cut
        /// (generation above 0: a part of the input that was never cut keeps the input's vertices as they are), moves
        /// the meshes after a snapped one down so the batch stays back to back, and gives a piece whose vertices moved
        /// its new bounds. Returns how many vertices moved.
        /// </summary>
        public static int SnapPieces(ref MeshBatch batch, ref NativeList<FracturePiece> pieces, ref PieceSnapScratch s)
        {
            int stride = batch.Layout.Stride;
            float3* positions = (float3*)batch.Positions.GetUnsafePtr();
            float* attributes = (float*)batch.Attributes.GetUnsafePtr();
            int* indices = (int*)batch.Indices.GetUnsafePtr();
            SubMeshRange* subMeshes = (SubMeshRange*)batch.SubMeshes.GetUnsafePtr();
            int vertexWrite = 0, indexWrite = 0, subMeshWrite = 0, moved = 0;
            for (int i = 0; i < batch.Entries.Length; i++)
            {
                MeshBatchEntry e = batch.Entries[i];
                MoveDown(positions, e.VertexStart, vertexWrite, e.VertexCount);
                MoveDown(attributes, e.VertexStart * stride, vertexWrite * stride, e.VertexCount * stride);
                MoveDown(indices, e.IndexStart, indexWrite, e.IndexCount);
                MoveDown(subMeshes, e.SubMeshStart, subMeshWrite, e.SubMeshCount);
                e.VertexStart = vertexWrite;
                e.IndexStart = indexWrite;
                e.SubMeshStart = subMeshWrite;
                if (pieces[i].Generation > 0)
                {
                    int pieceMoved = Snap(positions + vertexWrite, attributes + vertexWrite * stride, stride, ref e.VertexCount,
                        indices + indexWrite, ref e.IndexCount, subMeshes + subMeshWrite, e.SubMeshCount, null, ref s);
                    batch.Entries[i] = e;
                    if (pieceMoved > 0)
                    {
                        FracturePiece piece = pieces[i];
                        piece.Bounds = FractureMass.Bounds(batch, i);
                        pieces[i] = piece;
                        moved += pieceMoved;
                    }
                }
                batch.Entries[i] = e;
                vertexWrite += e.VertexCount;
                indexWrite += e.IndexCount;
                subMeshWrite += e.SubMeshCount;
            }
            batch.Positions.ResizeUninitialized(vertexWrite);
            batch.Attributes.ResizeUninitialized(vertexWrite * stride);
            batch.Indices.ResizeUninitialized(indexWrite);
            batch.SubMeshes.ResizeUninitialized(subMeshWrite);
            return moved;
        }

        // Moves count elements from `from` down to `to` (to <= from: front to back never reads what it overwrote).
        static void MoveDown<T>(T* data, int from, int to, int count) where T : unmanaged
        {
            if (from == to)
                return;
            for (int i = 0; i < count; i++)
                data[to + i] = data[from + i];
        }

        /// <summary>
        /// Snaps one mesh given as buffers (sub-mesh ranges relative to <paramref name="indices"/>), compacting it in
        /// place: <paramref name="vertexCount"/> and <paramref name="indexCount"/> become the kept counts and the
        /// ranges the kept triangles'. <paramref name="apart"/>: as in <see cref="Snap(ref MeshBuffers, byte*, ref PieceSnapScratch)"/>.
        /// Returns how many vertices moved (0: nothing changed).
        /// </summary>
        public static int Snap(float3* positions, float* attributes, int stride, ref int vertexCount, int* indices,
            ref int indexCount, SubMeshRange* subMeshes, int subMeshCount, byte* apart, ref PieceSnapScratch s)
        {
            int n = vertexCount;
            if (n < 2 || !Grid(positions, n, apart, ref s))
                return 0;
            int* close = (int*)s.Close.GetUnsafePtr();
            // The cap vertices: those of the last sub-mesh's triangles.
            s.OnCap.Clear();
            s.OnCap.Resize(n, NativeArrayOptions.ClearMemory);
            byte* onCap = (byte*)s.OnCap.GetUnsafePtr();
            if (subMeshCount > 0)
            {
                SubMeshRange caps = subMeshes[subMeshCount - 1];
                for (int i = caps.IndexStart; i < caps.IndexStart + caps.IndexCount; i++)
                    onCap[indices[i]] = 1;
            }
            s.Centre.ResizeUninitialized(n);
            int* centre = (int*)s.Centre.GetUnsafePtr();
            UnsafeUtility.MemSet(centre, 0xFF, (long)n * sizeof(int));
            // The order centres are chosen in: cap vertices first, then those with more other positions within the
            // weld (the inside of a cluster before its rim), then by index. Only the vertices with other positions
            // within the weld are sorted; the rest of each group follows them in index order. A vertex of the rest
            // has no other position within the weld: it is its own centre unless a vertex at its position came first
            // (then it takes that one's), so only one with such a twin looks in the grid.
            s.Faces.Clear();
            for (int v = 0; v < n; v++)
            {
                int count = close[v] & k_CountMask;
                if (count > 0)
                    s.Faces.Add(new int4(1 - onCap[v], -count, v, 0));
            }
            s.Faces.Sort(new FaceOrder());
            int closeVertices = s.Faces.Length;
            int sorted = 0;
            for (int group = 0; group < 2; group++)
            {
                for (; sorted < closeVertices && s.Faces[sorted].x == group; sorted++)
                {
                    int v = s.Faces[sorted].z;
                    if (centre[v] < 0)
                        TakeAround(positions, v, centre, ref s);
                }
                for (int v = 0; v < n; v++)
                {
                    if (centre[v] >= 0 || 1 - onCap[v] != group)
                        continue;
                    if (close[v] == 0)
                        centre[v] = v;
                    else
                        TakeAround(positions, v, centre, ref s);
                }
            }
            // The centres some vertex moved onto: only a vertex with another position within the weld can move.
            s.Hot.Clear();
            s.Hot.Resize(n, NativeArrayOptions.ClearMemory);
            byte* hot = (byte*)s.Hot.GetUnsafePtr();
            for (int k = 0; k < closeVertices; k++)
            {
                int v = s.Faces[k].z;
                if (!math.all(positions[centre[v]] == positions[v]))
                    hot[centre[v]] = 1;
            }
            int triangles = indexCount / 3;
            int dropped = MarkDropped(indices, triangles, centre, hot, ref s);
            dropped += PieceSnapWedges.Mark(positions, indices, triangles, centre, hot, ref s);
            if (dropped == triangles)
                return 0;
            int moved = 0;
            for (int v = 0; v < n; v++)
            {
                float3 target = positions[centre[v]];
                if (!math.all(target == positions[v]))
                {
                    positions[v] = target;
                    moved++;
                }
            }
            byte* drop = (byte*)s.Drop.GetUnsafePtr();
            int write = 0;
            for (int sm = 0; sm < subMeshCount; sm++)
            {
                SubMeshRange range = subMeshes[sm];
                int start = write;
                for (int i = range.IndexStart; i < range.IndexStart + range.IndexCount; i += 3)
                {
                    if (drop[i / 3] != 0)
                        continue;
                    indices[write] = indices[i];
                    indices[write + 1] = indices[i + 1];
                    indices[write + 2] = indices[i + 2];
                    write += 3;
                }
                subMeshes[sm] = new SubMeshRange(start, write - start);
            }
            indexCount = write;
            vertexCount = DropUnused(positions, attributes, stride, n, indices, write, ref s);
            return moved;
        }

        // Per vertex in s.Close: how many vertices at other positions lie within the weld in every coordinate, plus
        // k_Twin when another vertex has its very position.
        const int k_Twin = 1 << 30;
        const int k_CountMask = k_Twin - 1;

        // Puts every finite vertex not marked `apart` into the hash grid (s.CellKeys, s.CellHeads, s.Next) and counts
        // its close vertices and twins into s.Close (each pair is met once, when its later vertex goes in); true when
        // two vertices within the weld in every coordinate are not equal (something to snap). A marked vertex has
        // s.Close 0 and no grid entry, so it is its own centre and no search finds it.
        static bool Grid(float3* positions, int n, byte* apart, ref PieceSnapScratch s)
        {
            s.Next.ResizeUninitialized(n);
            s.Close.ResizeUninitialized(n);
            int searched = n;
            if (apart != null)
                for (int v = 0; v < n; v++)
                    searched -= apart[v] != 0 ? 1 : 0;
            if (searched < 2)
                return false;
            int capacity = ExactPositionTable.Capacity(searched);
            s.CellKeys.ResizeUninitialized(capacity);
            s.CellHeads.ResizeUninitialized(capacity);
            int* next = (int*)s.Next.GetUnsafePtr();
            int* close = (int*)s.Close.GetUnsafePtr();
            int3* keys = (int3*)s.CellKeys.GetUnsafePtr();
            int* heads = (int*)s.CellHeads.GetUnsafePtr();
            UnsafeUtility.MemSet(heads, 0xFF, (long)capacity * sizeof(int));
            UnsafeUtility.MemClear(close, (long)n * sizeof(int));
            int mask = capacity - 1;
            bool any = false;
            for (int v = 0; v < n; v++)
            {
                next[v] = -1;
                if (apart != null && apart[v] != 0)
                    continue;
                float3 p = positions[v];
                if (!math.all(math.isfinite(p)))
                    continue;
                int3 cell = new int3(Cell(p.x, out int sx), Cell(p.y, out int sy), Cell(p.z, out int sz));
                // The vertex's own cell's slot, searched first (corner 0) and then where it goes in.
                int own = Slot(keys, heads, mask, cell);
                for (int corner = 0; corner < 8; corner++)
                {
                    if (!Neighbour(cell, sx, sy, sz, corner, out int3 c))
                        continue;
                    for (int w = heads[corner == 0 ? own : Slot(keys, heads, mask, c)]; w >= 0; w = next[w])
                    {
                        float3 q = positions[w];
                        if (math.cmax(math.abs(p - q)) > Weld)
                            continue;
                        if (math.all(p == q))
                        {
                            close[v] |= k_Twin;
                            close[w] |= k_Twin;
                        }
                        else
                        {
                            close[v]++;
                            close[w]++;
                            any = true;
                        }
                    }
                }
                if (heads[own] < 0)
                    keys[own] = cell;
                next[v] = heads[own];
                heads[own] = v;
            }
            return any;
        }

        // Makes v a centre and gives it every vertex without one within the weld of it in every coordinate.
        static void TakeAround(float3* positions, int v, int* centre, ref PieceSnapScratch s)
        {
            centre[v] = v;
            float3 p = positions[v];
            if (!math.all(math.isfinite(p)))
                return;
            int* next = (int*)s.Next.GetUnsafePtr();
            int3* keys = (int3*)s.CellKeys.GetUnsafePtr();
            int* heads = (int*)s.CellHeads.GetUnsafePtr();
            int mask = s.CellHeads.Length - 1;
            int3 cell = new int3(Cell(p.x, out int sx), Cell(p.y, out int sy), Cell(p.z, out int sz));
            for (int corner = 0; corner < 8; corner++)
            {
                if (!Neighbour(cell, sx, sy, sz, corner, out int3 c))
                    continue;
                for (int w = heads[Slot(keys, heads, mask, c)]; w >= 0; w = next[w])
                    if (centre[w] < 0 && math.cmax(math.abs(p - positions[w])) <= Weld)
                        centre[w] = v;
            }
        }

        // The cell of corner `corner` (one bit per axis) of the up to eight a vertex within the weld may be in: false
        // for a corner that steps along an axis with no near neighbour.
        static bool Neighbour(int3 cell, int sx, int sy, int sz, int corner, out int3 c)
        {
            c = cell;
            if ((corner & 1) != 0) { if (sx == 0) return false; c.x += sx; }
            if ((corner & 2) != 0) { if (sy == 0) return false; c.y += sy; }
            if ((corner & 4) != 0) { if (sz == 0) return false; c.z += sz; }
            return true;
        }

        // The slot of cell c: where its key is, or the empty slot where it would go.
        static int Slot(int3* keys, int* heads, int mask, int3 c)
        {
            uint h = (uint)c.x * 0x8DA6B343u ^ (uint)c.y * 0xD8163841u ^ (uint)c.z * 0xCB1AB31Fu;
            h ^= h >> 15;
            h *= 0x2C1B3C6Du;
            h ^= h >> 12;
            int slot = (int)(h & (uint)mask);
            while (heads[slot] >= 0 && !math.all(keys[slot] == c))
                slot = (slot + 1) & mask;
            return slot;
        }

        // A coordinate's cell on one axis, and which neighbour a vertex within the weld may be in: -1 or +1 near a
        // cell face, 0 otherwise.
        static int Cell(float x, out int side)
        {
            side = 0;
            if (!(math.abs(x) < k_GridLimit))
                return math.asint(x + 0f);
            double v = x * k_InverseCell;
            int t = (int)v; // truncates toward zero
            int cell = v < t ? t - 1 : t;
            double fraction = v - cell;
            if (fraction < k_Near)
                side = -1;
            else if (fraction > 1.0 - k_Near)
                side = 1;
            return cell;
        }

        // Marks in s.Drop the triangles with two corners on one centre and the pairs of triangles on the same three
        // centres with opposite windings; returns how many are marked. A pair can only have been made by the snap if
        // a corner's centre is one a vertex moved onto (`hot`), and then both triangles have a corner there: only
        // such triangles are paired. A pair on positions that no vertex moved onto was in the piece before (the
        // input's own), and is the input's to keep.
        static int MarkDropped(int* indices, int triangles, int* groupOf, byte* hot, ref PieceSnapScratch s)
        {
            s.Drop.Clear();
            s.Drop.Resize(triangles, NativeArrayOptions.ClearMemory);
            byte* drop = (byte*)s.Drop.GetUnsafePtr();
            s.Faces.Clear();
            int dropped = 0;
            for (int t = 0; t < triangles; t++)
            {
                int a = groupOf[indices[3 * t]], b = groupOf[indices[3 * t + 1]], c = groupOf[indices[3 * t + 2]];
                if (a == b || b == c || a == c)
                {
                    drop[t] = 1;
                    dropped++;
                    continue;
                }
                if ((hot[a] | hot[b] | hot[c]) == 0)
                    continue;
                // Rotate so the smallest centre comes first; the winding is whether the other two are in rising order.
                if (b < a && b < c)
                {
                    int x = a; a = b; b = c; c = x;
                }
                else if (c < a && c < b)
                {
                    int x = c; c = b; b = a; a = x;
                }
                s.Faces.Add(new int4(a, math.min(b, c), math.max(b, c), t * 2 + (b < c ? 1 : 0)));
            }
            s.Faces.Sort(new FaceOrder());
            int4* faces = (int4*)s.Faces.GetUnsafePtr();
            int count = s.Faces.Length;
            for (int i = 0; i < count;)
            {
                int j = i;
                while (j < count && faces[j].x == faces[i].x && faces[j].y == faces[i].y && faces[j].z == faces[i].z)
                    j++;
                // Within one centre triple: the first rising triangles pair with the first falling ones, both dropped.
                int rising = 0, falling = 0;
                for (int k = i; k < j; k++)
                {
                    if ((faces[k].w & 1) != 0) rising++;
                    else falling++;
                }
                int pairs = math.min(rising, falling), droppedRising = 0, droppedFalling = 0;
                for (int k = i; k < j && pairs > 0; k++)
                {
                    bool r = (faces[k].w & 1) != 0;
                    if (r ? droppedRising < pairs : droppedFalling < pairs)
                    {
                        drop[faces[k].w >> 1] = 1;
                        dropped++;
                        if (r) droppedRising++;
                        else droppedFalling++;
                    }
                }
                i = j;
            }
            return dropped;
        }

        // Drops the vertices no kept triangle uses, keeping the others in order; returns how many are kept.
        static int DropUnused(float3* positions, float* attributes, int stride, int n, int* indices, int indexCount,
            ref PieceSnapScratch s)
        {
            int* newIndex = (int*)s.Next.GetUnsafePtr();
            UnsafeUtility.MemClear(newIndex, (long)n * sizeof(int));
            for (int i = 0; i < indexCount; i++)
                newIndex[indices[i]] = 1;
            int kept = 0;
            for (int v = 0; v < n; v++)
            {
                if (newIndex[v] == 0)
                {
                    newIndex[v] = -1;
                    continue;
                }
                newIndex[v] = kept;
                if (kept != v)
                {
                    positions[kept] = positions[v];
                    for (int a = 0; a < stride; a++)
                        attributes[kept * stride + a] = attributes[v * stride + a];
                }
                kept++;
            }
            if (kept != n)
                for (int i = 0; i < indexCount; i++)
                    indices[i] = newIndex[indices[i]];
            return kept;
        }

        internal struct FaceOrder : System.Collections.Generic.IComparer<int4>
        {
            public int Compare(int4 p, int4 q)
            {
                if (p.x != q.x) return p.x < q.x ? -1 : 1;
                if (p.y != q.y) return p.y < q.y ? -1 : 1;
                if (p.z != q.z) return p.z < q.z ? -1 : 1;
                return p.w < q.w ? -1 : p.w > q.w ? 1 : 0;
            }
        }
    }
}
