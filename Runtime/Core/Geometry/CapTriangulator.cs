// Fills the closed loops of a cross-section: sorts them into outer loops and holes, then gives each outer loop the
// report's centroid fan where it is valid (CapFan), ear clipping with hole bridging everywhere else (CapEarClipper).
//
// Ear clipping and hole bridging follow the classic construction (Meisters 1975 for ears; Eberly,
// "Triangulation by Ear Clipping", 2002, for joining a hole to its outer loop through a mutually visible
// vertex pair). Orientation tests run in double precision on float inputs.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;
using static RealtimeDestruction.Core.PolygonMath;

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

                if (allowFan && cap.RegionHoles.Length == 0 && CapFan.TryCentroid(ref cap, l, ref positions, ref points2, triangles, inverted))
                {
                    counts.Fans++;
                    continue;
                }
                int firstTriangle = triangles.Length;
                if (CapEarClipper.Clip(ref cap, l, points2.GetUnsafePtr(), triangles, sign, areaEpsilon))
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
    }
}
