// The boundary points two planar regions share on a straight run (the line where two planes meet), dropped
// from both boundaries by PlanarRegionMerger.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>Position ids of a piece's vertices, and the shared straight-run points of its valid regions
    /// (flag 2 in the merge scratch).</summary>
    internal static unsafe class PlanarSharedRuns
    {
        // Marks (flag 2) the boundary points of valid regions that exactly one other vertex of the piece shares,
        // that vertex being a boundary point of another valid region running the other way through the same
        // neighbours, with the point in the middle of a straight run. Returns how many were marked. Needs the position
        // ids (ComputePositionIds).
        public static int Drop(float3* p, ref PlanarMergeScratch s)
        {
            int* id = s.PositionId.GetUnsafePtr();
            int* next = s.Next.GetUnsafePtr();
            int* prev = s.Prev.GetUnsafePtr();
            int* regionOf = s.RegionOf.GetUnsafePtr();
            byte* flags = s.Flags.GetUnsafePtr();
            int marked = 0;
            for (int r = 0; r < s.Regions.Length; r++)
            {
                ref PlanarRegion region = ref s.Regions.ElementAt(r);
                if (!region.Valid)
                    continue;
                for (int i = 0; i < region.BoundaryCount; i++)
                {
                    int v = s.Boundary[region.BoundaryStart + i];
                    int k = id[v];
                    if (s.PositionCount[k] != 2)
                        continue;
                    int2 holders = s.PositionHolders[k];
                    int w = holders.x == v ? holders.y : holders.x;
                    if (w < s.SearchFirst || regionOf[w] < 0 || regionOf[w] == r)
                        continue;
                    float3 a = p[prev[v]], b = p[next[v]];
                    if (!a.Equals(p[next[w]]) || !b.Equals(p[prev[w]]) || !InStraightRun(a, p[v], b))
                        continue;
                    flags[v] |= 2;
                    marked++;
                }
            }
            // Both of a pair or neither, whatever the rounding of the run test from either side.
            for (int r = 0; r < s.Regions.Length; r++)
            {
                ref PlanarRegion region = ref s.Regions.ElementAt(r);
                for (int i = 0; i < region.BoundaryCount; i++)
                {
                    int v = s.Boundary[region.BoundaryStart + i];
                    if ((flags[v] & 2) == 0)
                        continue;
                    int2 holders = s.PositionHolders[id[v]];
                    int w = holders.x == v ? holders.y : holders.x;
                    if ((flags[w] & 2) == 0)
                    {
                        flags[v] &= 0xFD;
                        marked--;
                    }
                }
            }
            return marked;
        }

        // One id per distinct position of the piece's vertices from s.SearchFirst on (s.PositionId), with how many
        // vertices of the piece have it and the first two. A vertex before s.SearchFirst (not searched) gets the id
        // of its position when a searched vertex has it and -1 otherwise: only the searched vertices' positions are
        // ever looked at (their holders and the new edges' ends), so hashing the others would be wasted. Those that get
        // an id are listed in s.SharedBefore. A vertex before s.SearchFirst is looked up only when some searched vertex
        // has its x coordinate by a bit filter of theirs (s.PositionFilter): one whose x no searched vertex has cannot
        // share a position with one (positions are equal when their coordinates compare equal), and gets -1 as the
        // lookup would give.
        public static void ComputePositionIds(float3* p, int vertexCount, ref PlanarMergeScratch s)
        {
            int first = s.SearchFirst;
            s.PositionIds.Reset(vertexCount - first);
            int bits = math.ceilpow2(math.max(1024, 16 * (vertexCount - first)));
            uint bitMask = (uint)bits - 1;
            s.PositionFilter.ResizeUninitialized(bits >> 6);
            ulong* filter = s.PositionFilter.GetUnsafePtr();
            if (first > 0)
            {
                UnsafeUtility.MemClear(filter, (long)(bits >> 6) * sizeof(ulong));
                for (int v = first; v < vertexCount; v++)
                {
                    uint h = FilterHash(p[v].x) & bitMask;
                    filter[h >> 6] |= 1ul << (int)(h & 63);
                }
            }
            s.PositionId.ResizeUninitialized(vertexCount);
            int* id = s.PositionId.GetUnsafePtr();
            s.PositionCount.Clear();
            s.PositionHolders.Clear();
            s.SharedBefore.Clear();
            for (int v = first; v < vertexCount; v++)
            {
                int k = s.PositionIds.GetOrAdd(p[v]);
                id[v] = k;
                if (k == s.PositionCount.Length)
                {
                    s.PositionCount.Add(0);
                    s.PositionHolders.Add(new int2(v, -1));
                }
                Hold(k, v, ref s);
            }
            for (int v = 0; v < first; v++)
            {
                uint h = FilterHash(p[v].x) & bitMask;
                if ((filter[h >> 6] & (1ul << (int)(h & 63))) == 0)
                {
                    id[v] = -1;
                    continue;
                }
                int k = s.PositionIds.Find(p[v]);
                id[v] = k;
                if (k >= 0)
                {
                    Hold(k, v, ref s);
                    s.SharedBefore.Add(v);
                }
            }
        }

        // A hash of a coordinate under which values that compare equal hash alike (+0 turns -0 into +0).
        static uint FilterHash(float x)
        {
            uint h = math.asuint(x + 0f) * 0x9E3779B1u;
            return h ^ (h >> 16);
        }

        static void Hold(int k, int v, ref PlanarMergeScratch s)
        {
            int c = ++s.PositionCount.ElementAt(k);
            if (c == 2)
                s.PositionHolders.ElementAt(k).y = v;
        }

        // Whether q lies between a and b on the segment from a to b, within float rounding of the coordinates.
        static bool InStraightRun(float3 a, float3 q, float3 b)
        {
            double dx = (double)b.x - a.x, dy = (double)b.y - a.y, dz = (double)b.z - a.z;
            double qx = (double)q.x - a.x, qy = (double)q.y - a.y, qz = (double)q.z - a.z;
            double ll = dx * dx + dy * dy + dz * dz;
            if (!(ll > 0))
                return false;
            double t = (qx * dx + qy * dy + qz * dz) / ll;
            if (!(t > 0 && t < 1))
                return false;
            double ex = qx - t * dx, ey = qy - t * dy, ez = qz - t * dz;
            double magnitude = math.cmax(math.max(math.abs(a), math.abs(b)));
            double tolerance = 1e-6 * magnitude + 1e-5 * System.Math.Sqrt(ll);
            return ex * ex + ey * ey + ez * ez <= tolerance * tolerance;
        }
    }
}
