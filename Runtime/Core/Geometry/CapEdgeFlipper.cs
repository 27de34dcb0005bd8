// Improves an ear-clipped cap by Lawson edge flips, so nearly flat boundary runs do not leave slivers.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;
using static RealtimeDestruction.Core.PolygonMath;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Makes a triangulation of a polygon locally Delaunay by flipping interior edges (Lawson 1977): an edge
    /// shared by triangles (u, v, w) and (v, u, x) is replaced by (w, x) when x lies inside the circumcircle of
    /// (u, v, w) and the quad u-x-v-w is convex. Boundary edges (used once) are never flipped, so the polygon
    /// and its holes stay exactly as they were: the result is the constrained Delaunay triangulation of the
    /// same points, whose smallest angles are as large as the boundary allows. The topology stays a valid
    /// triangulation after every flip, so watertightness never depends on it. Bounded work.
    /// </summary>
    internal static unsafe class CapEdgeFlipper
    {

        /// <summary>Flips among triangles [<paramref name="first"/>, end) of <paramref name="triangles"/>
        /// (counter-clockwise in the frame where <paramref name="sign"/> folds the winding). The hash map only
        /// builds the triangles' adjacency; flips then update it in place, in constant time each.</summary>
        public static void Improve(NativeList<int3> triangles, int first, float2* p, double sign, ref EdgeMap edges,
            ref NativeList<int> stack, ref NativeList<int3> neighbours)
        {
            int count = triangles.Length - first;
            if (count < 2)
                return;
            int3* t = triangles.GetUnsafePtr() + first;

            // neighbours[i]: the triangle across edges (x, y), (y, z) and (z, x) of triangle i, or -1. Two
            // triangles are neighbours across an edge only when each claims it once, in opposite directions; an edge
            // claimed twice in one direction (a degenerate triangulation) has no neighbours, so neither side of it
            // is ever flipped.
            neighbours.ResizeUninitialized(count);
            int3* n = neighbours.GetUnsafePtr();
            if (!PairEdges(t, n, count, ref edges))
                PairDirectedEdges(t, n, count, ref edges);

            // Entries (triangle, u, v, passes): the directed edge u -> v of that triangle, to test, and how many
            // boundary edges were pushed above it. A boundary edge (no neighbour) stays one and is never flipped, so
            // its test would do nothing: it is not stored, only counted on the entry below it, whose pop first spends
            // one pass of the budget for each, so the flips (and where the budget stops them) are those of testing
            // every pushed edge. The stack is written through a pointer; the list is only grown (to at least sixteen
            // free slots before a flip's four pushes) and its length is not kept.
            stack.ResizeUninitialized(12 * count + 16);
            int* st = stack.GetUnsafePtr();
            int capacity = stack.Length;
            int length = 0;
            for (int i = 0; i < count; i++)
            {
                Push(st, ref length, i, t[i].x, t[i].y, n[i].x);
                Push(st, ref length, i, t[i].y, t[i].z, n[i].y);
                Push(st, ref length, i, t[i].z, t[i].x, n[i].z);
            }
            // The triangles' corners and neighbours as flat arrays: triangle i's are at 3 * i + slot.
            int* corners = (int*)t;
            int* across = (int*)n;
            int budget = 16 * count + 64;
            while (length >= 4)
            {
                length -= 4;
                int passed = st[length + 3];
                if (budget <= passed)
                    break;
                budget -= passed + 1;
                int t1 = st[length], u = st[length + 1], v = st[length + 2];
                int* c1 = corners + 3 * t1;
                int k1 = Slot(c1, u, v);
                if (k1 < 0)
                    continue; // flipped away since it was pushed
                int* n1 = across + 3 * t1;
                int t2 = n1[k1];
                if (t2 < 0)
                    continue; // a boundary edge
                int* c2 = corners + 3 * t2;
                int k2 = Slot(c2, v, u);
                if (k2 < 0)
                    continue;
                int k1Next = k1 == 2 ? 0 : k1 + 1, k1Last = k1 == 0 ? 2 : k1 - 1;
                int k2Next = k2 == 2 ? 0 : k2 + 1, k2Last = k2 == 0 ? 2 : k2 - 1;
                int w = c1[k1Last];
                int x = c2[k2Last];
                if (w == x)
                    continue;
                float2 pu = Mirrored(p, u, sign), pv = Mirrored(p, v, sign), pw = Mirrored(p, w, sign), px = Mirrored(p, x, sign);
                // Convex quad u, x, v, w (counter-clockwise): the new diagonal w-x must split it into two
                // counter-clockwise triangles.
                if (Orient(pu, px, pw) <= 0 || Orient(px, pv, pw) <= 0)
                    continue;
                if (InCircle(pu, pv, pw, px) <= 0)
                    continue;
                // Before: t1 = (u, v, w), t2 = (v, u, x); after: t1 = (u, x, w), t2 = (x, v, w).
                int* n2 = across + 3 * t2;
                int acrossVW = n1[k1Next], acrossWU = n1[k1Last];
                int acrossUX = n2[k2Next], acrossXV = n2[k2Last];
                c1[0] = u;
                c1[1] = x;
                c1[2] = w;
                n1[0] = acrossUX;
                n1[1] = t2;
                n1[2] = acrossWU;
                c2[0] = x;
                c2[1] = v;
                c2[2] = w;
                n2[0] = acrossXV;
                n2[1] = acrossVW;
                n2[2] = t1;
                if (acrossUX >= 0)
                    SetAcross(corners, across, acrossUX, x, u, t1);
                if (acrossVW >= 0)
                    SetAcross(corners, across, acrossVW, w, v, t2);
                if (length + 16 > capacity)
                {
                    stack.ResizeUninitialized(2 * capacity);
                    st = stack.GetUnsafePtr();
                    capacity = stack.Length;
                }
                Push(st, ref length, t1, u, x, acrossUX);
                Push(st, ref length, t2, x, v, acrossXV);
                Push(st, ref length, t2, v, w, acrossVW);
                Push(st, ref length, t1, w, u, acrossWU);
            }
        }

        // Fills the neighbours from one map entry per undirected edge: its first half-edge (3 * triangle + slot,
        // >= 0), then -3 - that half-edge once the opposite half-edge has paired with it, or -2 once a third
        // half-edge or a second one in the same direction comes (the pair, if any, is undone). False, with the
        // neighbours unset, when a triangle repeats a corner: PairDirectedEdges takes those.
        static bool PairEdges(int3* t, int3* n, int count, ref EdgeMap edges)
        {
            for (int i = 0; i < count; i++)
                if (t[i].x == t[i].y || t[i].y == t[i].z || t[i].z == t[i].x)
                    return false;
            edges.Reset(count * 3);
            for (int i = 0; i < count; i++)
                n[i] = new int3(-1, -1, -1);
            for (int i = 0; i < count; i++)
                for (int k = 0; k < 3; k++)
                {
                    int a = At(t[i], k), b = At(t[i], (k + 1) % 3);
                    ulong key = EdgeMap.PairKey(a, b);
                    int first = edges.GetOrAdd(key, 3 * i + k, out bool added);
                    if (added || first == -2)
                        continue;
                    if (first >= 0 && At(t[first / 3], first % 3) == b)
                    {
                        // The opposite half-edge: the two triangles are neighbours across it.
                        SetSlot(n, i, k, first / 3);
                        SetSlot(n, first / 3, first % 3, i);
                        edges.Set(key, -3 - first);
                        continue;
                    }
                    if (first <= -3)
                    {
                        // A third half-edge: the pair is undone.
                        int e = -3 - first, t1 = e / 3, k1 = e % 3;
                        int t2 = At(n[t1], k1);
                        SetSlot(n, t1, k1, -1);
                        SetSlot(n, t2, Slot(t[t2], At(t[t1], (k1 + 1) % 3), At(t[t1], k1)), -1);
                    }
                    edges.Set(key, -2);
                }
            return true;
        }

        // The neighbours from a map of directed edges, for triangulations with a repeated corner: directed edge ->
        // its triangle, -2 for an edge claimed twice.
        static void PairDirectedEdges(int3* t, int3* n, int count, ref EdgeMap edges)
        {
            edges.Reset(count * 3);
            for (int i = 0; i < count; i++)
            {
                Claim(ref edges, t[i].x, t[i].y, i);
                Claim(ref edges, t[i].y, t[i].z, i);
                Claim(ref edges, t[i].z, t[i].x, i);
            }
            for (int i = 0; i < count; i++)
                n[i] = new int3(Across(ref edges, t[i].x, t[i].y, i), Across(ref edges, t[i].y, t[i].z, i),
                    Across(ref edges, t[i].z, t[i].x, i));
        }

        static void SetSlot(int3* n, int triangle, int k, int value)
        {
            if (k == 0) n[triangle].x = value;
            else if (k == 1) n[triangle].y = value;
            else n[triangle].z = value;
        }

        static void Claim(ref EdgeMap edges, int a, int b, int triangle)
        {
            edges.GetOrAdd(Directed(a, b), triangle, out bool added);
            if (!added)
                edges.Set(Directed(a, b), -2);
        }

        // The triangle across edge a -> b of triangle i (the one holding b -> a), or -1 when there is none or
        // either direction is claimed twice.
        static int Across(ref EdgeMap edges, int a, int b, int i)
        {
            if (!edges.TryGetValue(Directed(a, b), out int self) || self != i)
                return -1;
            if (!edges.TryGetValue(Directed(b, a), out int other) || other < 0)
                return -1;
            return other;
        }

        // Pushes the edge u -> v of a triangle, whose neighbour across it is `across`; a boundary edge (-1) is only
        // counted on the entry below (none below: the stack would end with it, a test that does nothing).
        static void Push(int* stack, ref int length, int triangle, int u, int v, int across)
        {
            if (across < 0)
            {
                if (length > 0)
                    stack[length - 1]++;
                return;
            }
            stack[length] = triangle;
            stack[length + 1] = u;
            stack[length + 2] = v;
            stack[length + 3] = 0;
            length += 4;
        }

        // Which edge of tri runs a -> b: 0 for (x, y), 1 for (y, z), 2 for (z, x); -1 for none.
        static int Slot(int3 tri, int a, int b)
        {
            if (tri.x == a && tri.y == b) return 0;
            if (tri.y == a && tri.z == b) return 1;
            if (tri.z == a && tri.x == b) return 2;
            return -1;
        }

        // Which edge of the triangle with these corners runs a -> b, as Slot.
        static int Slot(int* c, int a, int b)
        {
            if (c[0] == a && c[1] == b) return 0;
            if (c[1] == a && c[2] == b) return 1;
            if (c[2] == a && c[0] == b) return 2;
            return -1;
        }

        static void SetAcross(int* corners, int* across, int triangle, int a, int b, int value)
        {
            int k = Slot(corners + 3 * triangle, a, b);
            if (k >= 0)
                across[3 * triangle + k] = value;
        }

        static int At(int3 v, int k) => k == 0 ? v.x : k == 1 ? v.y : v.z;
    }
}
