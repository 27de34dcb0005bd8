// Fills the closed loops of a cross-section: the report's centroid fan where it is valid, ear clipping
// with hole bridging everywhere else.
//
// Ear clipping and hole bridging follow the classic construction (Meisters 1975 for ears; Eberly,
// "Triangulation by Ear Clipping", 2002, for joining a hole to its outer loop through a mutually visible
// vertex pair). Orientation tests run in double precision on float inputs.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Triangulates the loops of <see cref="CapScratch"/>: loops whose signed area has the majority sign are
    /// outer boundaries, the others holes, each hole belonging to the smallest outer loop around it.
    /// Emitted triangles keep the winding of their outer loop, so they close the surface the loops came from;
    /// an inside-out mesh (loops summing to a negative area) is handled by mirroring the working frame.
    /// </summary>
    internal static unsafe class CapTriangulator
    {
        public struct Counts
        {
            public int Outer;
            public int Holes;
            public int Fans;
            public int Uncapped;
        }

        /// <summary>
        /// Fills <paramref name="triangles"/> with cap triangles (point ids). May append fan centres to
        /// <paramref name="positions"/>/<paramref name="points2"/>. <paramref name="lengthScale"/> is the mesh size,
        /// for tolerances. Returns the loop counts; sets <paramref name="inverted"/> when the loops are wound
        /// the other way (an inside-out mesh).
        /// </summary>
        public static Counts Triangulate(ref CapScratch cap, ref NativeList<float3> positions,
            ref NativeList<float2> points2, NativeList<int3> triangles, float lengthScale, out bool inverted)
        {
            return Triangulate(ref cap, ref positions, ref points2, triangles, lengthScale, true, out inverted);
        }

        /// <summary>
        /// As above; with <paramref name="allowFan"/> false every loop is ear-clipped, so the triangles use the
        /// loops' points only (no centre point is appended): a loop of n points with h holes of m_i points gives
        /// n + sum m_i + 2h - 2 triangles.
        /// </summary>
        public static Counts Triangulate(ref CapScratch cap, ref NativeList<float3> positions,
            ref NativeList<float2> points2, NativeList<int3> triangles, float lengthScale, bool allowFan, out bool inverted)
        {
            var counts = new Counts();
            inverted = false;
            int loopCount = cap.LoopRanges.Length;
            if (loopCount == 0)
                return counts;

            double areaEpsilon = 1e-12 * (double)lengthScale * lengthScale;
            cap.LoopArea.ResizeUninitialized(loopCount);
            cap.LoopParent.ResizeUninitialized(loopCount);
            double total = 0;
            for (int l = 0; l < loopCount; l++)
            {
                double a = SignedArea(cap.LoopRanges[l], cap.LoopPoints.GetUnsafePtr(), points2.GetUnsafePtr());
                cap.LoopArea[l] = a;
                total += a;
            }
            inverted = total < 0;
            double sign = inverted ? -1 : 1;

            // Classify: outer (-1 parent marker = itself), hole (parent found later), or dropped (-2).
            for (int l = 0; l < loopCount; l++)
            {
                double a = cap.LoopArea[l] * sign;
                int count = cap.LoopRanges[l].y;
                if (count < 3 || System.Math.Abs(a) <= areaEpsilon)
                {
                    cap.LoopParent[l] = -2;
                    counts.Uncapped++;
                }
                else
                    cap.LoopParent[l] = a > 0 ? -1 : -3;
            }
            for (int l = 0; l < loopCount; l++)
            {
                if (cap.LoopParent[l] != -3)
                    continue;
                int parent = FindParent(ref cap, l, points2.GetUnsafePtr(), sign);
                cap.LoopParent[l] = parent >= 0 ? parent : -2;
                if (parent < 0)
                    counts.Uncapped++;
            }

            for (int l = 0; l < loopCount; l++)
            {
                if (cap.LoopParent[l] != -1)
                    continue;
                counts.Outer++;
                cap.RegionHoles.Clear();
                for (int h = 0; h < loopCount; h++)
                    if (cap.LoopParent[h] == l)
                        cap.RegionHoles.Add(h);
                counts.Holes += cap.RegionHoles.Length;

                if (allowFan && cap.RegionHoles.Length == 0 && TryFan(ref cap, l, ref positions, ref points2, triangles, inverted))
                {
                    counts.Fans++;
                    continue;
                }
                int firstTriangle = triangles.Length;
                if (EarClip(ref cap, l, points2.GetUnsafePtr(), triangles, sign, areaEpsilon))
                    CapEdgeFlipper.Improve(triangles, firstTriangle, points2.GetUnsafePtr(), sign, ref cap.FlipEdges, ref cap.FlipStack,
                        ref cap.FlipNeighbours);
                else
                    counts.Uncapped++;
            }
            return counts;
        }

        static double SignedArea(int2 range, int* loopPoints, float2* p)
        {
            double sum = 0;
            int start = range.x, count = range.y;
            float2 o = p[loopPoints[start]];
            for (int i = 1; i + 1 < count; i++)
            {
                float2 a = p[loopPoints[start + i]];
                float2 b = p[loopPoints[start + i + 1]];
                sum += ((double)a.x - o.x) * ((double)b.y - o.y) - ((double)a.y - o.y) * ((double)b.x - o.x);
            }
            return sum * 0.5;
        }

        /// <summary>Twice the signed area of (a, b, c): positive when c is left of a to b.</summary>
        internal static double Orient(float2 a, float2 b, float2 c)
        {
            return ((double)b.x - a.x) * ((double)c.y - a.y) - ((double)b.y - a.y) * ((double)c.x - a.x);
        }

        // The smallest outer loop containing a point just inside the material next to the hole's first edge.
        static int FindParent(ref CapScratch cap, int hole, float2* p, double sign)
        {
            int2 range = cap.LoopRanges[hole];
            int* lp = cap.LoopPoints.GetUnsafePtr();
            float2 a = p[lp[range.x]];
            float2 b = p[lp[range.x + 1]];
            float2 edge = b - a;
            // A hole runs against its outer loop, so the material around it lies left of its edges once the
            // orientation sign is folded in: probe just there.
            float2 left = new float2(-edge.y, edge.x) * (float)sign;
            float2 probe = (a + b) * 0.5f + left * 1e-3f;
            int best = -1;
            double bestArea = double.PositiveInfinity;
            for (int l = 0; l < cap.LoopRanges.Length; l++)
            {
                if (cap.LoopParent[l] != -1)
                    continue;
                double area = System.Math.Abs(cap.LoopArea[l]);
                if (area >= bestArea || area <= System.Math.Abs(cap.LoopArea[hole]))
                    continue;
                if (Contains(cap.LoopRanges[l], lp, p, probe))
                {
                    best = l;
                    bestArea = area;
                }
            }
            return best;
        }

        static bool Contains(int2 range, int* lp, float2* p, float2 q)
        {
            bool inside = false;
            int start = range.x, count = range.y;
            for (int i = 0, j = count - 1; i < count; j = i++)
            {
                float2 a = p[lp[start + i]];
                float2 b = p[lp[start + j]];
                if ((a.y > q.y) != (b.y > q.y))
                {
                    double x = a.x + ((double)q.y - a.y) * ((double)b.x - a.x) / ((double)b.y - a.y);
                    if (q.x < x)
                        inside = !inside;
                }
            }
            return inside;
        }

        // The report's cap: a fan from the mean of the loop's points, valid when that point sees every edge
        // from inside (it lies in the loop's kernel) with some margin against slivers.
        static bool TryFan(ref CapScratch cap, int loop, ref NativeList<float3> positions, ref NativeList<float2> points2,
            NativeList<int3> triangles, bool inverted)
        {
            int2 range = cap.LoopRanges[loop];
            int* lp = cap.LoopPoints.GetUnsafePtr();
            float2* p = points2.GetUnsafePtr();
            float3* pos = positions.GetUnsafePtr();
            double sx = 0, sy = 0, sz = 0, su = 0, sv = 0;
            for (int i = 0; i < range.y; i++)
            {
                float3 q = pos[lp[range.x + i]];
                sx += q.x;
                sy += q.y;
                sz += q.z;
                float2 r = p[lp[range.x + i]];
                su += r.x;
                sv += r.y;
            }
            double inv = 1.0 / range.y;
            float2 centre = new float2((float)(su * inv), (float)(sv * inv));
            double sign = inverted ? -1 : 1;
            for (int i = 0; i < range.y; i++)
            {
                float2 a = p[lp[range.x + i]];
                float2 b = p[lp[range.x + (i + 1) % range.y]];
                double o = Orient(a, b, centre) * sign;
                double edgeSq = math.lengthsq(b - a);
                double reachSq = math.max(math.lengthsq(a - centre), math.lengthsq(b - centre));
                // Height of the fan triangle over its base must be a visible fraction of its reach.
                if (o <= 0 || o * o < 1e-8 * edgeSq * reachSq)
                    return false;
            }
            int centreId = positions.Length;
            positions.Add(new float3((float)(sx * inv), (float)(sy * inv), (float)(sz * inv)));
            points2.Add(centre);
            for (int i = 0; i < range.y; i++)
                triangles.Add(new int3(centreId, lp[range.x + i], lp[range.x + (i + 1) % range.y]));
            return true;
        }

        // Ear clipping of one outer loop and its holes. It works in a frame mirrored in y for inverted loops,
        // where the outer ring runs counter-clockwise; rings keep the loops' own order, so triangles taken as
        // (previous, ear, next) keep the outer loop's winding in the real frame. On failure the triangles
        // of this region are taken back, so no partial cap is left.
        static bool EarClip(ref CapScratch cap, int outer, float2* p, NativeList<int3> triangles, double sign,
            double areaEpsilon)
        {
            int firstTriangle = triangles.Length;
            cap.NodePoint.Clear();
            cap.NodePrev.Clear();
            cap.NodeNext.Clear();
            int start = AppendRing(ref cap, cap.LoopRanges[outer]);
            int nodeCount = cap.LoopRanges[outer].y;

            // Holes join in order of their leftmost point (in the working frame), each bridged to the
            // ring built so far.
            int holeCount = cap.RegionHoles.Length;
            for (int pass = 0; pass < holeCount; pass++)
            {
                int bestHole = -1;
                float bestX = float.PositiveInfinity;
                for (int h = 0; h < holeCount; h++)
                {
                    int hole = cap.RegionHoles[h];
                    if (hole < 0)
                        continue;
                    float x = LeftmostX(cap.LoopRanges[hole], cap.LoopPoints.GetUnsafePtr(), p);
                    if (x < bestX)
                    {
                        bestX = x;
                        bestHole = h;
                    }
                }
                int holeLoop = cap.RegionHoles[bestHole];
                cap.RegionHoles[bestHole] = -1;
                int holeStart = AppendRing(ref cap, cap.LoopRanges[holeLoop]);
                if (!Bridge(ref cap, start, holeStart, p, sign))
                    return false;
                nodeCount += cap.LoopRanges[holeLoop].y + 2;
            }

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
            var z = default(ZOrder);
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
                        z = ZFrame(ear, remaining, point, next, p, sign);
                    SortReflex(ref cap, ref z, ear, remaining, point, next, p, sign, reflex);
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
                if (Orient(P(p, point, a, sign), P(p, point, ear, sign), P(p, point, c, sign)) != 0)
                    triangles.Add(new int3(point[a], point[ear], point[c]));
            }
            if (remaining > 3 || !Reinsert(ref cap, triangles, firstTriangle))
            {
                triangles.ResizeUninitialized(firstTriangle);
                return false;
            }
            return true;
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
                float2 pa = P(p, point, a, sign), pn = P(p, point, n, sign), pc = P(p, point, c, sign);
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

        static ulong Directed(int a, int b) => ((ulong)(uint)a << 32) | (uint)b;

        static void IndexTriangle(ref EdgeMap edges, int3 tri, int index)
        {
            edges.Set(Directed(tri.x, tri.y), index);
            edges.Set(Directed(tri.y, tri.z), index);
            edges.Set(Directed(tri.z, tri.x), index);
        }

        // Appends a loop as a circular list of nodes; returns its first node.
        static int AppendRing(ref CapScratch cap, int2 range)
        {
            int first = cap.NodePoint.Length;
            int count = range.y;
            for (int i = 0; i < count; i++)
            {
                cap.NodePoint.Add(cap.LoopPoints[range.x + i]);
                cap.NodePrev.Add(first + (i + count - 1) % count);
                cap.NodeNext.Add(first + (i + 1) % count);
            }
            return first;
        }

        static float LeftmostX(int2 range, int* lp, float2* p)
        {
            float best = float.PositiveInfinity;
            for (int i = 0; i < range.y; i++)
                best = math.min(best, p[lp[range.x + i]].x);
            return best;
        }

        // In the working frame the outer ring is counter-clockwise and holes clockwise. Joins the hole to the
        // ring through a bridge from the hole's leftmost point to a visible ring vertex.
        static bool Bridge(ref CapScratch cap, int ringStart, int holeStart, float2* p, double sign)
        {
            int* point = cap.NodePoint.GetUnsafePtr();
            int* prev = cap.NodePrev.GetUnsafePtr();
            int* next = cap.NodeNext.GetUnsafePtr();

            // The hole's leftmost node (lowest y on ties).
            int h = holeStart;
            int n = holeStart;
            do
            {
                float2 q = P(p, point, n, sign), best = P(p, point, h, sign);
                if (q.x < best.x || (q.x == best.x && q.y < best.y))
                    h = n;
                n = next[n];
            } while (n != holeStart);
            float2 hp = P(p, point, h, sign);

            // Cast a ray from the hole point towards -x; the nearest ring edge it hits gives a candidate.
            int m = -1;
            double hitX = double.NegativeInfinity;
            n = ringStart;
            do
            {
                float2 a = P(p, point, n, sign);
                float2 b = P(p, point, next[n], sign);
                if (a.y != b.y && ((a.y <= hp.y && b.y >= hp.y) || (a.y >= hp.y && b.y <= hp.y)))
                {
                    double x = a.x + ((double)hp.y - a.y) * ((double)b.x - a.x) / ((double)b.y - a.y);
                    if (x <= hp.x && x > hitX)
                    {
                        hitX = x;
                        m = a.x < b.x ? n : next[n];
                    }
                }
                n = next[n];
            } while (n != ringStart);
            if (m < 0)
                return false;

            // A ring vertex inside the triangle (hole point, hit point, candidate) would block the bridge;
            // the blocking vertex with the smallest angle to the ray is visible instead.
            if (hitX != hp.x)
            {
                float2 mp = P(p, point, m, sign);
                float2 hit = new float2((float)hitX, hp.y);
                double bestTan = double.PositiveInfinity;
                int stop = m;
                n = next[m];
                while (n != stop)
                {
                    float2 q = P(p, point, n, sign);
                    if (q.x >= mp.x && q.x <= hp.x && point[n] != point[m] && InTriangle(hp, hit, mp, q))
                    {
                        double tan = System.Math.Abs((double)hp.y - q.y) / System.Math.Max(1e-30, (double)hp.x - q.x);
                        float2 bp = P(p, point, m, sign);
                        if ((tan < bestTan || (tan == bestTan && q.x > bp.x)) && LocallyInside(n, h, point, prev, next, p, sign))
                        {
                            m = n;
                            bestTan = tan;
                        }
                    }
                    n = next[n];
                }
            }

            // Splice: ... m -> h -> (hole) -> h' -> m' -> next(m) ...
            int mNext = next[m];
            int hPrev = prev[h];
            int h2 = cap.NodePoint.Length;
            cap.NodePoint.Add(point[h]);
            cap.NodePrev.Add(0);
            cap.NodeNext.Add(0);
            int m2 = cap.NodePoint.Length;
            cap.NodePoint.Add(point[m]);
            cap.NodePrev.Add(0);
            cap.NodeNext.Add(0);
            point = cap.NodePoint.GetUnsafePtr();
            prev = cap.NodePrev.GetUnsafePtr();
            next = cap.NodeNext.GetUnsafePtr();
            next[m] = h;
            prev[h] = m;
            next[hPrev] = h2;
            prev[h2] = hPrev;
            next[h2] = m2;
            prev[m2] = h2;
            next[m2] = mNext;
            prev[mNext] = m2;
            return true;
        }

        // A point in the working frame: y mirrored for inverted loops, so the outer ring is counter-clockwise.
        static float2 P(float2* p, int* point, int node, double sign)
        {
            float2 q = p[point[node]];
            return sign < 0 ? new float2(q.x, -q.y) : q;
        }

        static bool InTriangle(float2 a, float2 b, float2 c, float2 q)
        {
            double o1 = Orient(a, b, q), o2 = Orient(b, c, q), o3 = Orient(c, a, q);
            bool hasNeg = o1 < 0 || o2 < 0 || o3 < 0;
            bool hasPos = o1 > 0 || o2 > 0 || o3 > 0;
            return !(hasNeg && hasPos);
        }

        // Whether the diagonal from node a towards node b starts inside the ring's interior at a.
        static bool LocallyInside(int a, int b, int* point, int* prev, int* next, float2* p, double sign)
        {
            float2 pa = P(p, point, a, sign), pb = P(p, point, b, sign);
            float2 pp = P(p, point, prev[a], sign), pn = P(p, point, next[a], sign);
            if (Orient(pp, pa, pn) >= 0)
                return Orient(pa, pn, pb) >= 0 && Orient(pa, pb, pp) >= 0;
            return Orient(pa, pp, pb) <= 0 || Orient(pa, pb, pn) <= 0;
        }

        // Whether node n's corner is reflex or flat: the nodes Blocks can count.
        static bool IsReflex(int n, int* point, int* prev, int* next, float2* p, double sign)
        {
            return !(Orient(P(p, point, prev[n], sign), P(p, point, n, sign), P(p, point, next[n], sign)) > 0);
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
            bool relaxed, in ZOrder z, bool anyReflex, byte* reflex)
        {
            int ia = prev[ear], ic = next[ear];
            float2 a = P(p, point, ia, sign), b = P(p, point, ear, sign), c = P(p, point, ic, sign);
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
            for (int i = z.LowerBound(minZ); i < z.Count; i++)
            {
                ulong key = z.Sorted[i];
                if ((uint)(key >> 32) > maxZ)
                    break;
                int n = (int)(key & 0xFFFFFFFFu);
                if (reflex[n] != 0 && Blocks(n, a, b, c, pa, pb, pc, point, p, sign, relaxed))
                    return false;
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
            float2 q = P(p, point, n, sign);
            double o1 = Orient(a, b, q), o2 = Orient(b, c, q), o3 = Orient(c, a, q);
            return relaxed ? (o1 > 0 && o2 > 0 && o3 > 0) : (o1 >= 0 && o2 >= 0 && o3 >= 0);
        }

        /// <summary>The ring's reflex corners in z-order (Morton order of their quantised working-frame positions),
        /// sorted, for the ear test's local search (the idea of mapbox's earcut). Entries whose corner has turned
        /// convex or was clipped stay in the array and are skipped.</summary>
        struct ZOrder
        {
            public ulong* Sorted;
            public int Count;
            public float2 Min;
            public float Scale;

            public uint Code(float2 q)
            {
                float2 t = math.clamp((q - Min) * Scale, 0f, 32767f);
                return Interleave((uint)t.x) | (Interleave((uint)t.y) << 1);
            }

            static uint Interleave(uint v)
            {
                v = (v | (v << 8)) & 0x00FF00FFu;
                v = (v | (v << 4)) & 0x0F0F0F0Fu;
                v = (v | (v << 2)) & 0x33333333u;
                v = (v | (v << 1)) & 0x55555555u;
                return v;
            }

            // The first entry whose code is at least `code`.
            public int LowerBound(uint code)
            {
                ulong key = (ulong)code << 32;
                int lo = 0, hi = Count;
                while (lo < hi)
                {
                    int mid = (lo + hi) >> 1;
                    if (Sorted[mid] < key)
                        lo = mid + 1;
                    else
                        hi = mid;
                }
                return lo;
            }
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

        // The quantisation frame of the z-order: the box of the ring's remaining nodes.
        static ZOrder ZFrame(int start, int remaining, int* point, int* next, float2* p, double sign)
        {
            float2 min = new float2(float.PositiveInfinity), max = new float2(float.NegativeInfinity);
            int node = start;
            for (int i = 0; i < remaining; i++, node = next[node])
            {
                float2 q = P(p, point, node, sign);
                min = math.min(min, q);
                max = math.max(max, q);
            }
            float extent = math.cmax(max - min);
            return new ZOrder { Min = min, Scale = extent > 0f ? 32767f / extent : 0f };
        }

        // Sorts the ring's reflex corners by (code, node) into cap.ZSort.
        static void SortReflex(ref CapScratch cap, ref ZOrder z, int start, int remaining, int* point, int* next, float2* p,
            double sign, byte* reflex)
        {
            cap.ZSort.Clear();
            int node = start;
            for (int i = 0; i < remaining; i++, node = next[node])
                if (reflex[node] != 0)
                    cap.ZSort.Add(((ulong)z.Code(P(p, point, node, sign)) << 32) | (uint)node);
            cap.ZSort.Sort();
            z.Sorted = cap.ZSort.GetUnsafePtr();
            z.Count = cap.ZSort.Length;
        }

        static int MostConvex(int start, int remaining, int* point, int* prev, int* next, float2* p, double sign)
        {
            int best = start;
            double bestArea = double.NegativeInfinity;
            int n = start;
            for (int i = 0; i < remaining; i++)
            {
                double o = Orient(P(p, point, prev[n], sign), P(p, point, n, sign), P(p, point, next[n], sign));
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
