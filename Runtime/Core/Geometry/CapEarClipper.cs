// Ear clipping of one cap ring (Meisters 1975 for ears), with the z-order search of mapbox's earcut for
// blocking corners, straight-run points taken out and put back, and a forced clip as the last resort.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;
using static RealtimeDestruction.Core.PolygonMath;

namespace RealtimeDestruction.Core
{
    /// <summary>Triangulates one outer loop of <see cref="CapScratch"/> and its holes by ear clipping, in the working
    /// frame (mirrored in y for inverted loops); the triangles keep the outer loop's winding.</summary>
    internal static unsafe class CapEarClipper
    {
        // Ear clipping of one outer loop and its holes. It works in a frame mirrored in y for inverted loops,
        // where the outer ring runs counter-clockwise; rings keep the loops' own order, so triangles taken as
        // (previous, ear, next) keep the outer loop's winding in the real frame. On failure the triangles
        // of this region are taken back, so no partial cap is left.
        public static bool Clip(ref CapScratch cap, int outer, float2* p, NativeList<int3> triangles, double sign,
            double areaEpsilon)
        {
            int firstTriangle = triangles.Length;
            cap.NodePoint.Clear();
            cap.NodePrev.Clear();
            cap.NodeNext.Clear();
            int start = CapHoleBridge.AppendRing(ref cap, cap.LoopRanges[outer]);
            int nodeCount = cap.LoopRanges[outer].y;

            if (!CapHoleBridge.JoinHoles(ref cap, start, p, sign, ref nodeCount))
                return false;

            int* point = cap.NodePoint.GetUnsafePtr();
            int* prev = cap.NodePrev.GetUnsafePtr();
            int* next = cap.NodeNext.GetUnsafePtr();
            int remaining = nodeCount;
            start = CollapseCoincident(start, ref remaining, point, prev, next, p, triangles);
            cap.Pending.Clear();
            start = RemoveFlat(start, ref remaining, point, prev, next, p, sign, ref cap.Pending);
            // Only reflex (or flat) corners can block an ear (Blocks), so while the ring has none the ear test
            // needs no search, and the z-order list is built only once some corner is reflex.
            cap.NodeReflex.ResizeUninitialized(cap.NodePoint.Length);
            byte* reflex = cap.NodeReflex.GetUnsafePtr();
            int reflexCount = 0;
            int node = start;
            for (int i = 0; i < remaining; i++, node = next[node])
            {
                reflex[node] = IsReflex(node, point, prev, next, p, sign) ? (byte)1 : (byte)0;
                reflexCount += reflex[node];
            }
            // The reflex corners sorted in z-order, rebuilt whenever a corner turns reflex (dirty).
            var z = default(CapZOrder);
            bool zBuilt = false, dirty = true;
            int ear = start;
            int stop = ear;
            int mode = 0;
            // Each clip takes at most three sweeps of the ring (strict, relaxed, forced).
            long guard = 3L * nodeCount * nodeCount + 16;
            while (remaining > 3 && guard-- > 0)
            {
                if (reflexCount > 0 && dirty)
                {
                    if (!zBuilt)
                        z = CapZOrder.Frame(ear, remaining, point, next, p, sign);
                    z.SortReflex(ref cap, ear, remaining, point, next, p, sign, reflex);
                    zBuilt = true;
                    dirty = false;
                }
                int a = prev[ear], c = next[ear];
                bool clip = mode < 2
                    ? IsEar(ear, point, prev, next, p, sign, areaEpsilon, mode == 1, z, reflexCount > 0, reflex)
                    : false;
                if (!clip && mode == 2)
                {
                    // Last resort on a ring the strict tests reject (rounding, a sliver of nearly collinear
                    // points, touching loops): clip the most convex corner, however flat, so the ring still
                    // closes topologically and the walk terminates. What is left then has next to no area.
                    ear = MostConvex(ear, remaining, point, prev, next, p, sign);
                    a = prev[ear];
                    c = next[ear];
                    clip = true;
                }
                if (clip)
                {
                    triangles.Add(new int3(point[a], point[ear], point[c]));
                    next[a] = c;
                    prev[c] = a;
                    reflexCount -= reflex[ear];
                    reflex[ear] = 0;
                    int turnedA = UpdateReflex(a, point, prev, next, p, sign, reflex);
                    int turnedC = UpdateReflex(c, point, prev, next, p, sign, reflex);
                    reflexCount += turnedA + turnedC;
                    dirty |= turnedA > 0 || turnedC > 0;
                    remaining--;
                    ear = c;
                    stop = c;
                    mode = 0;
                    continue;
                }
                ear = c;
                if (ear == stop)
                    mode++;
            }
            if (remaining == 3)
            {
                // The last triangle closes the ring topologically, so it is kept whatever its shape
                // (a self-intersecting section, from a self-intersecting mesh, may leave it folded); only an
                // exactly flat one is dropped.
                int a = prev[ear], c = next[ear];
                if (Orient(Working(p, point, a, sign), Working(p, point, ear, sign), Working(p, point, c, sign)) != 0)
                    triangles.Add(new int3(point[a], point[ear], point[c]));
            }
            if (remaining > 3 || !Reinsert(ref cap, triangles, firstTriangle))
            {
                triangles.ResizeUninitialized(firstTriangle);
                return false;
            }
            return true;
        }

        // Two different cap points can project to the very same 2D coordinates (a cut point a rounding step
        // from a vertex on the plane). Orientation tests cannot see past a zero-length edge, so such a node is
        // taken out of the ring up front with the (flat) triangle it spans with its neighbours, which keeps
        // the cap's topology closed.
        static int CollapseCoincident(int start, ref int remaining, int* point, int* prev, int* next, float2* p,
            NativeList<int3> triangles)
        {
            int n = start;
            for (int steps = 0; steps < remaining && remaining > 3;)
            {
                int m = next[n];
                if (point[m] != point[n] && p[point[m]].Equals(p[point[n]]))
                {
                    int a = prev[n];
                    triangles.Add(new int3(point[a], point[n], point[m]));
                    next[a] = m;
                    prev[m] = a;
                    remaining--;
                    if (n == start)
                        start = m;
                    n = a;
                    steps = 0;
                    continue;
                }
                n = m;
                steps++;
            }
            return start;
        }

        // A point in the middle of a straight run of the ring can never be an ear tip, and ears that graze it
        // strand it; so straight-run points are taken out before clipping and put back afterwards by
        // splitting the one triangle on the edge they lie on (Reinsert), which keeps the cap watertight
        // without a single flat triangle.
        static int RemoveFlat(int start, ref int remaining, int* point, int* prev, int* next, float2* p, double sign,
            ref NativeList<int3> pending)
        {
            int n = start;
            for (int steps = 0; steps < remaining && remaining > 3;)
            {
                int a = prev[n], c = next[n];
                float2 pa = Working(p, point, a, sign), pn = Working(p, point, n, sign), pc = Working(p, point, c, sign);
                double o = Orient(pa, pn, pc);
                double span = math.lengthsq(pc - pa);
                bool between = math.dot(pn - pa, pc - pn) > 0f;
                if (between && o * o <= 1e-24 * span * span && point[a] != point[c])
                {
                    pending.Add(new int3(point[a], point[c], point[n]));
                    next[a] = c;
                    prev[c] = a;
                    remaining--;
                    if (n == start)
                        start = c;
                    n = a;
                    steps = 0;
                    continue;
                }
                n = c;
                steps++;
            }
            return start;
        }

        // Puts the straight-run points back, last removed first: the triangle holding the ring edge (a, c)
        // a point was removed from becomes (a, point, x) and (point, c, x).
        static bool Reinsert(ref CapScratch cap, NativeList<int3> triangles, int first)
        {
            int count = cap.Pending.Length;
            if (count == 0)
                return true;
            ref var edges = ref cap.FlipEdges;
            edges.Reset((triangles.Length - first + count * 2) * 3);
            int3* t = triangles.GetUnsafePtr();
            for (int i = first; i < triangles.Length; i++)
                IndexTriangle(ref edges, t[i], i);
            for (int k = count - 1; k >= 0; k--)
            {
                int3 e = cap.Pending[k];
                if (!edges.TryGetValue(Directed(e.x, e.y), out int ti) || ti < 0)
                    return false;
                int3 tri = t[ti];
                int x = tri.x == e.x ? tri.z : tri.y == e.x ? tri.x : tri.y;
                var left = new int3(e.x, e.z, x);
                var right = new int3(e.z, e.y, x);
                t[ti] = left;
                edges.Set(Directed(e.x, e.y), -1);
                IndexTriangle(ref edges, left, ti);
                triangles.Add(right);
                t = triangles.GetUnsafePtr();
                IndexTriangle(ref edges, right, triangles.Length - 1);
            }
            return true;
        }

        static void IndexTriangle(ref EdgeMap edges, int3 tri, int index)
        {
            edges.Set(Directed(tri.x, tri.y), index);
            edges.Set(Directed(tri.y, tri.z), index);
            edges.Set(Directed(tri.z, tri.x), index);
        }

        // Whether node n's corner is reflex or flat: the nodes Blocks can count.
        static bool IsReflex(int n, int* point, int* prev, int* next, float2* p, double sign)
        {
            return !(Orient(Working(p, point, prev[n], sign), Working(p, point, n, sign), Working(p, point, next[n], sign)) > 0);
        }

        // Recomputes node n's reflex flag after a neighbour was clipped; returns the change of the reflex count.
        static int UpdateReflex(int n, int* point, int* prev, int* next, float2* p, double sign, byte* reflex)
        {
            byte now = IsReflex(n, point, prev, next, p, sign) ? (byte)1 : (byte)0;
            int change = now - reflex[n];
            reflex[n] = now;
            return change;
        }

        static bool IsEar(int ear, int* point, int* prev, int* next, float2* p, double sign, double areaEpsilon,
            bool relaxed, in CapZOrder z, bool anyReflex, byte* reflex)
        {
            int ia = prev[ear], ic = next[ear];
            float2 a = Working(p, point, ia, sign), b = Working(p, point, ear, sign), c = Working(p, point, ic, sign);
            double o = Orient(a, b, c);
            if (o <= areaEpsilon)
                return false;
            // The strict pass also refuses slivers (height under 1e-6 of the longest side): a nearly flat
            // corner is left for a later, better-shaped triangle instead of a near-zero-area one.
            if (!relaxed)
            {
                double longest = math.max(math.lengthsq(b - a), math.max(math.lengthsq(c - b), math.lengthsq(a - c)));
                if (o * o < 1e-12 * longest * longest)
                    return false;
            }
            if (!anyReflex)
                return true;
            int pa = point[ia], pb = point[ear], pc = point[ic];
            // Only reflex corners inside the ear's bounding box can block it; in z-order their codes lie between
            // those of the box's corners, found by binary search in the sorted reflex corners.
            uint minZ = z.Code(math.min(a, math.min(b, c)));
            uint maxZ = z.Code(math.max(a, math.max(b, c)));
            // Stretches of the z-range outside the box are jumped over (CapZOrder.NextInBox): a corner there lies
            // outside the ear's box, so it cannot lie in the ear.
            for (int i = z.LowerBound(minZ); i < z.Count;)
            {
                ulong key = z.Sorted[i];
                uint code = (uint)(key >> 32);
                if (code > maxZ)
                    break;
                if (!CapZOrder.InBox(code, minZ, maxZ))
                {
                    i = z.LowerBound(CapZOrder.NextInBox(code, minZ, maxZ), i + 1);
                    continue;
                }
                int n = (int)(key & 0xFFFFFFFFu);
                if (reflex[n] != 0 && Blocks(n, a, b, c, pa, pb, pc, point, p, sign, relaxed))
                    return false;
                i++;
            }
            return true;
        }

        // Whether reflex (or flat) node n lies in the ear (a, b, c). Only such corners can lie inside an ear of a
        // simple ring; nodes at the ear's own points (bridge duplicates) do not count.
        static bool Blocks(int n, float2 a, float2 b, float2 c, int pa, int pb, int pc, int* point, float2* p, double sign,
            bool relaxed)
        {
            int pn = point[n];
            if (pn == pa || pn == pb || pn == pc)
                return false;
            float2 q = Working(p, point, n, sign);
            double o1 = Orient(a, b, q), o2 = Orient(b, c, q), o3 = Orient(c, a, q);
            return relaxed ? (o1 > 0 && o2 > 0 && o3 > 0) : (o1 >= 0 && o2 >= 0 && o3 >= 0);
        }

        static int MostConvex(int start, int remaining, int* point, int* prev, int* next, float2* p, double sign)
        {
            int best = start;
            double bestArea = double.NegativeInfinity;
            int n = start;
            for (int i = 0; i < remaining; i++)
            {
                double o = Orient(Working(p, point, prev[n], sign), Working(p, point, n, sign), Working(p, point, next[n], sign));
                if (o > bestArea)
                {
                    bestArea = o;
                    best = n;
                }
                n = next[n];
            }
            return best;
        }
    }
}
