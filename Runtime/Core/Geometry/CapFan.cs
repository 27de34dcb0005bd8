// The report's cap: a fan from the centroid of a loop, where that point sees every edge.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;
using static RealtimeDestruction.Core.PolygonMath;

namespace RealtimeDestruction.Core
{
    /// <summary>The centroid fan of one loop and the visibility test it shares with <see cref="PlanarRegionMerger"/>'s
    /// kept fans: a centre must see every edge from inside with a margin against slivers.</summary>
    internal static unsafe class CapFan
    {
        // The report's cap: a fan from the mean of the loop's points, valid when that point sees every edge
        // from inside (it lies in the loop's kernel) with some margin against slivers.
        public static bool TryCentroid(ref CapScratch cap, int loop, ref NativeList<float3> positions, ref NativeList<float2> points2,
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

        // Whether point `count` (the centre) sees every edge from inside, with the fan margin of CapTriangulator.
        public static bool CentreSeesEdges(float2* q, int count, int* from, int* to)
        {
            float2 centre = q[count];
            for (int i = 0; i < count; i++)
            {
                float2 a = q[from[i]], b = q[to[i]];
                double o = Orient(a, b, centre);
                double edgeSq = math.lengthsq(b - a);
                double reachSq = math.max(math.lengthsq(a - centre), math.lengthsq(b - centre));
                if (o <= 0 || o * o < 1e-8 * edgeSq * reachSq)
                    return false;
            }
            return true;
        }
    }
}
