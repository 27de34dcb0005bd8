// Ear clipping of one cap ring (Meisters 1975 for ears), best ear first, with the z-order search of mapbox's earcut
// for blocking corners, straight-run points taken out and put back, and a forced clip as the last resort.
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
            // Only reflex (or flat) corners can block an ear (CapRing.EarLevel), so while the ring has none the ear
            // test needs no search, and the z-order list is built only once some corner is reflex.
            cap.NodeReflex.ResizeUninitialized(cap.NodePoint.Length);
            var ring = new CapRing { Point = point, Prev = prev, Next = next, P = p, Sign = sign, Reflex = cap.NodeReflex.GetUnsafePtr() };
            ring.FlagReflex(start, remaining);
            int ear = cap.BestFirstEars
                ? ClipBestFirst(ref cap, ref ring, start, ref remaining, nodeCount, triangles, areaEpsilon)
                : ClipSweeping(ref cap, ref ring, start, ref remaining, nodeCount, triangles, areaEpsilon);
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

        // Clips ears sweeping the ring: each clip continues at the ear's successor; a sweep that finds no strict
        // ear takes the first relaxed ear it passed (the one a second sweep would stop at, as nothing changed), and one
        // with neither clips the most convex corner, however flat, so the ring still closes topologically: the last
        // resort on a ring the tests reject (rounding, a sliver of nearly collinear points, touching loops). Each clip
        // takes at most one sweep (and, forced, the search for the most convex corner). A node's test result is kept (CapScratch.EarLevels) until a neighbour is clipped, the reflex corner that made it fail
        // (inside its ear) or relaxed (on its edge) is clipped or turns convex, or some corner turns reflex, so a
        // sweep over nodes whose result is known costs no test: the same clips as testing every node it visits.
        // Returns a node still in the ring.
        static int ClipSweeping(ref CapScratch cap, ref CapRing ring, int start, ref int remaining, int nodeCount,
            NativeList<int3> triangles, double areaEpsilon)
        {
            var queue = new CapEarQueue(ref cap, cap.NodePoint.Length, 0);
            cap.EarLevels.ResizeUninitialized(cap.NodePoint.Length);
            byte* known = cap.EarLevels.GetUnsafePtr();
            int turns = 0;
            int node = start;
            for (int i = 0; i < remaining; i++, node = ring.Next[node])
                queue.Stamp[node] = -1;
            int ear = start;
            int stop = ear;
            int mode = 0;
            // The first node of this sweep (from stop) whose ear only the relaxed test takes.
            int relaxed = -1;
            long guard = 3L * nodeCount * nodeCount + 16;
            while (remaining > 3 && guard-- > 0)
            {
                bool clip = false;
                if (mode < 2)
                {
                    if (queue.Stamp[ear] != turns)
                    {
                        queue.Unwait(ear);
                        ring.EnsureZOrder(ref cap, ear, remaining);
                        int tested = ring.EarLevel(ear, areaEpsilon, out int blocker);
                        known[ear] = (byte)tested;
                        queue.Stamp[ear] = turns;
                        if (blocker >= 0)
                            queue.Wait(ear, blocker);
                    }
                    int level = known[ear];
                    clip = mode == 0 ? level == CapRing.Strict : level != CapRing.None;
                    if (!clip && relaxed < 0 && level == CapRing.Relaxed)
                        relaxed = ear;
                }
                else
                {
                    ear = ring.MostConvex(ear, remaining);
                    clip = true;
                }
                if (clip)
                {
                    int a = ring.Prev[ear], c = ring.Next[ear];
                    queue.Unwait(ear);
                    int turned = ring.ClipEar(ear, triangles);
                    if ((turned & 3) != 0)
                        turns++;
                    remaining--;
                    Forget(ref queue, a);
                    Forget(ref queue, c);
                    ForgetWaiters(ref queue, ear);
                    if ((turned & 4) != 0)
                        ForgetWaiters(ref queue, a);
                    if ((turned & 8) != 0)
                        ForgetWaiters(ref queue, c);
                    ear = c;
                    stop = c;
                    mode = 0;
                    relaxed = -1;
                    continue;
                }
                ear = ring.Next[ear];
                if (ear == stop)
                {
                    // Nothing was clipped, so the next sweep would find the same results: a sweep for relaxed ears
                    // would stop at this sweep's first relaxed one, and with none it would find none either.
                    if (mode == 0 && relaxed >= 0)
                    {
                        ear = relaxed;
                        mode = 1;
                    }
                    else
                        mode = 2;
                }
            }
            return ear;
        }

        // Node n's test result is no longer known.
        static void Forget(ref CapEarQueue queue, int n)
        {
            queue.Unwait(n);
            queue.Stamp[n] = -1;
        }

        // The test results that waited on a corner that was clipped or turned convex are no longer known.
        static void ForgetWaiters(ref CapEarQueue queue, int corner)
        {
            for (int w = queue.TakeWaiters(corner); w >= 0;)
            {
                int after = queue.NextWaiter(w);
                queue.Stamp[w] = -1;
                w = after;
            }
        }

        // Clips the ears best first: strict ears before relaxed-only ones (slivers, or a reflex corner on an edge),
        // and among them the one whose new edge (from its previous node to its next) is shortest, so the triangles
        // stay small and fat. (Clipping on at the last ear's successor makes a fan from one node: the worst start
        // for the Lawson flips, and ears whose boxes hold most of the ring's reflex corners.) A node is queued as a
        // candidate when the ring is set up, when a neighbour is clipped and when the reflex corner found inside its
        // ear is clipped or turns convex; it is tested when it comes up (again if some corner has turned reflex
        // since), so the first candidate that passes is the best ear. With no candidate left the most convex corner
        // is clipped, however flat, so the ring still closes topologically: the last resort on a ring the tests
        // reject (rounding, a sliver of nearly collinear points, touching loops). Returns a node still in the ring.
        static int ClipBestFirst(ref CapScratch cap, ref CapRing ring, int start, ref int remaining, int nodeCount,
            NativeList<int3> triangles, double areaEpsilon)
        {
            if (remaining <= 3)
                return start;
            var queue = new CapEarQueue(ref cap, cap.NodePoint.Length, remaining);
            int turns = 0;
            int node = start;
            for (int i = 0; i < remaining; i++, node = ring.Next[node])
                Enqueue(ref cap, ref ring, ref queue, node);
            int last = start;
            long guard = 3L * nodeCount * nodeCount + 16;
            while (remaining > 3 && guard-- > 0)
            {
                int ear;
                if (queue.Count > 0)
                {
                    ulong top = queue.Pop();
                    ear = (int)(uint)top;
                    if (queue.Key[ear] != top)
                        continue; // clipped, or queued again since
                    queue.Key[ear] = CapEarQueue.NoKey;
                    if (queue.Stamp[ear] != turns)
                    {
                        ring.EnsureZOrder(ref cap, ear, remaining);
                        int level = ring.EarLevel(ear, areaEpsilon, out int blocker);
                        if (level == CapRing.None)
                        {
                            // It waits on the corner inside it, or (a corner that is not convex) for a neighbour.
                            if (blocker >= 0)
                                queue.Wait(ear, blocker);
                            continue;
                        }
                        if (level == CapRing.Relaxed && !CapEarQueue.IsRelaxed(top))
                        {
                            // Behind every strict ear, tested as of now.
                            ulong relaxed = CapEarQueue.MakeKey(ear, Score(ref ring, ear), true);
                            queue.Key[ear] = relaxed;
                            queue.Stamp[ear] = turns;
                            queue.Push(ref cap, relaxed);
                            continue;
                        }
                    }
                }
                else
                {
                    ear = ring.MostConvex(last, remaining);
                    queue.Unwait(ear);
                }
                int a = ring.Prev[ear], c = ring.Next[ear];
                int turned = ring.ClipEar(ear, triangles);
                if ((turned & 3) != 0)
                    turns++;
                remaining--;
                last = c;
                if (remaining <= 3)
                    break;
                Enqueue(ref cap, ref ring, ref queue, a);
                Enqueue(ref cap, ref ring, ref queue, c);
                Release(ref cap, ref ring, ref queue, ear);
                if ((turned & 4) != 0)
                    Release(ref cap, ref ring, ref queue, a);
                if ((turned & 8) != 0)
                    Release(ref cap, ref ring, ref queue, c);
            }
            return last;
        }

        // The squared length of the edge that clipping node n would add.
        static float Score(ref CapRing ring, int n) => math.lengthsq(ring.At(ring.Next[n]) - ring.At(ring.Prev[n]));

        // Queues node n as an untested candidate (stamp -1), off any list it waited on.
        static void Enqueue(ref CapScratch cap, ref CapRing ring, ref CapEarQueue queue, int n)
        {
            queue.Unwait(n);
            ulong key = CapEarQueue.MakeKey(n, Score(ref ring, n), false);
            queue.Key[n] = key;
            queue.Stamp[n] = -1;
            queue.Push(ref cap, key);
        }

        // Queues again the ears that waited on a corner that was clipped or turned convex.
        static void Release(ref CapScratch cap, ref CapRing ring, ref CapEarQueue queue, int corner)
        {
            for (int w = queue.TakeWaiters(corner); w >= 0;)
            {
                int after = queue.NextWaiter(w);
                Enqueue(ref cap, ref ring, ref queue, w);
                w = after;
            }
        }
    }
}
