// Joins a Voronoi cell's vertices that lie closer than the closedness weld without being equal.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// A cell is cut by a dozen planes, and two of its cut points (on two edges of a sliver, or where a later plane
    /// crosses a cap edge next to an earlier cut point) can land closer together than <see cref="Weld"/>, the weld the
    /// README's definition of closed uses, without being the same point: every edge still matches exactly, but a weld
    /// joins the two into a non-manifold edge, so the piece is not closed by that definition. This pass joins them:
    /// the vertices are grouped by single linkage (two vertices closer than <see cref="Weld"/> in every coordinate are
    /// in one group) and every vertex takes the position of its group's first vertex (in the order of a projection on
    /// a fixed direction, so the choice depends only on the positions and their indices). The positions kept are
    /// vertices of the piece, and any two vertices of different groups were farther apart than the weld, so afterwards
    /// no two distinct positions are closer than <see cref="Weld"/>. A triangle two of whose corners now share a
    /// position is dropped (it had no area beyond the weld), and so is every pair of triangles on the same three
    /// positions with opposite windings (a sliver folded flat: they bound no volume), so every edge stays matched; the
    /// vertices no triangle uses any more go.
    /// Attributes are kept as they were (a move of at most a few <see cref="Weld"/>). Deterministic.
    /// </summary>
    internal static class VoronoiSnap
    {
        /// <summary>The weld of the README's definition of closed, in input units.</summary>
        public const float Weld = 1e-6f;

        // A direction of no special alignment with the axes (3, 2, 1 normalised): points on an axis-aligned face still
        // spread along it, so the window of candidates each vertex scans stays small.
        const float k_DirectionX = 0.8017837f, k_DirectionY = 0.5345225f, k_DirectionZ = 0.2672612f;

        static float Along(float3 p) => p.x * k_DirectionX + p.y * k_DirectionY + p.z * k_DirectionZ;

        // The float's bits in an order that sorts as the floats do.
        static ulong Sortable(float f)
        {
            uint u = math.asuint(f);
            return (u & 0x80000000u) != 0 ? ~u : u | 0x80000000u;
        }

        /// <summary>Joins <paramref name="mesh"/>'s vertices closer than <see cref="Weld"/> as the type says; returns
        /// how many vertices moved.</summary>
        public static int Snap(ref MeshBuffers mesh, ref VoronoiSnapScratch s)
        {
            int n = mesh.Positions.Length;
            if (n < 2)
                return 0;
            s.Keys.Clear();
            s.Parent.Clear();
            s.Parent.ResizeUninitialized(n);
            for (int v = 0; v < n; v++)
            {
                s.Parent[v] = v;
                s.Keys.Add((Sortable(Along(mesh.Positions[v])) << 32) | (uint)v);
            }
            s.Keys.Sort();
            // Two points within the weld in every coordinate are within Weld * |direction|_1 along the direction, plus
            // the float rounding of the two projections (a few ulps of their size).
            float window = Weld * (k_DirectionX + k_DirectionY + k_DirectionZ) * 1.0001f;
            bool close = false;
            for (int a = 0; a < n; a++)
            {
                float3 pa = mesh.Positions[Vertex(s.Keys[a])];
                float along = Along(pa);
                for (int b = a + 1; b < n; b++)
                {
                    float3 pb = mesh.Positions[Vertex(s.Keys[b])];
                    float alongB = Along(pb);
                    if (alongB - along > window + 4e-7f * math.max(math.abs(along), math.abs(alongB)))
                        break;
                    if (math.cmax(math.abs(pa - pb)) <= Weld)
                    {
                        Union(a, b, ref s);
                        if (!math.all(pa == pb))
                            close = true;
                    }
                }
            }
            if (!close)
                return 0;
            // Parent is over the sorted order, and a root is its group's first in that order.
            s.Snapped.Clear();
            s.Snapped.ResizeUninitialized(n);
            int moved = 0;
            for (int a = 0; a < n; a++)
            {
                int v = Vertex(s.Keys[a]);
                float3 target = mesh.Positions[Vertex(s.Keys[Find(a, ref s)])];
                s.Snapped[v] = target;
                if (!math.all(target == mesh.Positions[v]))
                    moved++;
            }
            for (int v = 0; v < n; v++)
                mesh.Positions[v] = s.Snapped[v];
            DropFlat(ref mesh, ref s);
            return moved;
        }

        // Drops the triangles with two corners on one position, and the pairs of triangles on the same three positions
        // with opposite windings, submesh by submesh (the ranges stay back to back).
        static void DropFlat(ref MeshBuffers mesh, ref VoronoiSnapScratch s)
        {
            // Opposite-wound pairs: a key per triangle from its positions' group ids in canonical rotation.
            s.GroupOf.Clear();
            s.GroupOf.ResizeUninitialized(mesh.Positions.Length);
            for (int a = 0; a < s.Keys.Length; a++)
                s.GroupOf[Vertex(s.Keys[a])] = Find(a, ref s);
            int triangles = mesh.Indices.Length / 3;
            s.Drop.Clear();
            s.Drop.Resize(triangles, NativeArrayOptions.ClearMemory);
            s.Faces.Clear();
            for (int t = 0; t < triangles; t++)
            {
                int a = s.GroupOf[mesh.Indices[3 * t]], b = s.GroupOf[mesh.Indices[3 * t + 1]], c = s.GroupOf[mesh.Indices[3 * t + 2]];
                if (a == b || b == c || a == c)
                {
                    s.Drop[t] = 1;
                    continue;
                }
                // Rotate so the smallest group comes first; the winding is whether the other two are in rising order.
                if (b < a && b < c)
                {
                    int x = a; a = b; b = c; c = x;
                }
                else if (c < a && c < b)
                {
                    int x = c; c = b; b = a; a = x;
                }
                bool rising = b < c;
                int lo = math.min(b, c), hi = math.max(b, c);
                s.Faces.Add(new int4(a, lo, hi, t * 2 + (rising ? 1 : 0)));
            }
            s.Faces.Sort(new FaceOrder());
            for (int i = 0; i < s.Faces.Length;)
            {
                int j = i;
                while (j < s.Faces.Length && s.Faces[j].x == s.Faces[i].x && s.Faces[j].y == s.Faces[i].y && s.Faces[j].z == s.Faces[i].z)
                    j++;
                // Within one position triple: pair each rising triangle with a falling one and drop both.
                int rising = 0, falling = 0;
                for (int k = i; k < j; k++)
                {
                    if ((s.Faces[k].w & 1) != 0) rising++;
                    else falling++;
                }
                int pairs = math.min(rising, falling);
                int droppedRising = 0, droppedFalling = 0;
                for (int k = i; k < j; k++)
                {
                    bool r = (s.Faces[k].w & 1) != 0;
                    int t = s.Faces[k].w >> 1;
                    if (r && droppedRising < pairs)
                    {
                        s.Drop[t] = 1;
                        droppedRising++;
                    }
                    else if (!r && droppedFalling < pairs)
                    {
                        s.Drop[t] = 1;
                        droppedFalling++;
                    }
                }
                i = j;
            }

            int write = 0;
            for (int sm = 0; sm < mesh.SubMeshes.Length; sm++)
            {
                SubMeshRange range = mesh.SubMeshes[sm];
                int start = write;
                for (int i = range.IndexStart; i < range.IndexStart + range.IndexCount; i += 3)
                {
                    if (s.Drop[i / 3] != 0)
                        continue;
                    mesh.Indices[write] = mesh.Indices[i];
                    mesh.Indices[write + 1] = mesh.Indices[i + 1];
                    mesh.Indices[write + 2] = mesh.Indices[i + 2];
                    write += 3;
                }
                mesh.SubMeshes[sm] = new SubMeshRange(start, write - start);
            }
            if (write == mesh.Indices.Length)
                return;
            mesh.Indices.ResizeUninitialized(write);
            DropUnused(ref mesh, ref s);
        }

        // Drops the vertices no triangle uses any more (a dropped triangle's own cap vertices), keeping the others in
        // order.
        static void DropUnused(ref MeshBuffers mesh, ref VoronoiSnapScratch s)
        {
            int n = mesh.Positions.Length;
            s.GroupOf.Clear();
            s.GroupOf.Resize(n, NativeArrayOptions.ClearMemory);
            for (int i = 0; i < mesh.Indices.Length; i++)
                s.GroupOf[mesh.Indices[i]] = 1;
            int stride = mesh.Layout.Stride, kept = 0;
            for (int v = 0; v < n; v++)
            {
                if (s.GroupOf[v] == 0)
                {
                    s.GroupOf[v] = -1;
                    continue;
                }
                s.GroupOf[v] = kept;
                if (kept != v)
                {
                    mesh.Positions[kept] = mesh.Positions[v];
                    for (int a = 0; a < stride; a++)
                        mesh.Attributes[kept * stride + a] = mesh.Attributes[v * stride + a];
                }
                kept++;
            }
            if (kept == n)
                return;
            mesh.Positions.ResizeUninitialized(kept);
            mesh.Attributes.ResizeUninitialized(kept * stride);
            for (int i = 0; i < mesh.Indices.Length; i++)
                mesh.Indices[i] = s.GroupOf[mesh.Indices[i]];
        }

        struct FaceOrder : System.Collections.Generic.IComparer<int4>
        {
            public int Compare(int4 p, int4 q)
            {
                if (p.x != q.x) return p.x < q.x ? -1 : 1;
                if (p.y != q.y) return p.y < q.y ? -1 : 1;
                if (p.z != q.z) return p.z < q.z ? -1 : 1;
                return p.w < q.w ? -1 : p.w > q.w ? 1 : 0;
            }
        }

        static int Vertex(ulong key) => (int)(key & 0xFFFFFFFFu);

        // Union-find over positions in the sorted order (UnionFind's lowest-index form): the root is the smaller position.
        static unsafe int Find(int a, ref VoronoiSnapScratch s) => UnionFind.Find((int*)s.Parent.GetUnsafePtr(), a);

        static unsafe void Union(int a, int b, ref VoronoiSnapScratch s) =>
            UnionFind.UnionByLowestIndex((int*)s.Parent.GetUnsafePtr(), a, b);
    }
}
