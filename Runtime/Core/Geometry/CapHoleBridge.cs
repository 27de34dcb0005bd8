// Joins the holes of a cap region to its outer ring through mutually visible vertex pairs (Eberly, "Triangulation
// by Ear Clipping", 2002), so one ring can be ear-clipped.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;
using static RealtimeDestruction.Core.PolygonMath;

namespace RealtimeDestruction.Core
{
    /// <summary>Builds the ring of nodes <see cref="CapEarClipper"/> clips: the outer loop, and each hole spliced in
    /// through a bridge from its leftmost point to a visible ring vertex (the bridge's two ends are duplicated).</summary>
    internal static unsafe class CapHoleBridge
    {
        /// <summary>Joins the region's holes (cap.RegionHoles) to the ring starting at <paramref name="ringStart"/>, in
        /// order of their leftmost point (in the working frame), each bridged to the ring built so far; adds the
        /// nodes it appends to <paramref name="nodeCount"/>. False when a hole finds no bridge.</summary>
        public static bool JoinHoles(ref CapScratch cap, int ringStart, float2* p, double sign, ref int nodeCount)
        {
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
                if (!Bridge(ref cap, ringStart, holeStart, p, sign))
                    return false;
                nodeCount += cap.LoopRanges[holeLoop].y + 2;
            }
            return true;
        }

        // Appends a loop as a circular list of nodes; returns its first node.
        public static int AppendRing(ref CapScratch cap, int2 range)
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
                float2 q = Working(p, point, n, sign), best = Working(p, point, h, sign);
                if (q.x < best.x || (q.x == best.x && q.y < best.y))
                    h = n;
                n = next[n];
            } while (n != holeStart);
            float2 hp = Working(p, point, h, sign);

            // Cast a ray from the hole point towards -x; the nearest ring edge it hits gives a candidate.
            int m = -1;
            double hitX = double.NegativeInfinity;
            n = ringStart;
            do
            {
                float2 a = Working(p, point, n, sign);
                float2 b = Working(p, point, next[n], sign);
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
                float2 mp = Working(p, point, m, sign);
                float2 hit = new float2((float)hitX, hp.y);
                double bestTan = double.PositiveInfinity;
                int stop = m;
                n = next[m];
                while (n != stop)
                {
                    float2 q = Working(p, point, n, sign);
                    if (q.x >= mp.x && q.x <= hp.x && point[n] != point[m] && InTriangle(hp, hit, mp, q))
                    {
                        double tan = System.Math.Abs((double)hp.y - q.y) / System.Math.Max(1e-30, (double)hp.x - q.x);
                        float2 bp = Working(p, point, m, sign);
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
            float2 pa = Working(p, point, a, sign), pb = Working(p, point, b, sign);
            float2 pp = Working(p, point, prev[a], sign), pn = Working(p, point, next[a], sign);
            if (Orient(pp, pa, pn) >= 0)
                return Orient(pa, pn, pb) >= 0 && Orient(pa, pb, pp) >= 0;
            return Orient(pa, pp, pb) <= 0 || Orient(pa, pb, pn) <= 0;
        }
    }
}
