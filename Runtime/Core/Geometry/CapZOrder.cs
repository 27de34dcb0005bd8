// The z-order (Morton order) of a ring's reflex corners, for the ear test's local search.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;
using static RealtimeDestruction.Core.PolygonMath;

namespace RealtimeDestruction.Core
{
    /// <summary>The ring's reflex corners in z-order (Morton order of their quantised working-frame positions),
    /// sorted, for the ear test's local search (the idea of mapbox's earcut). Entries whose corner has turned
    /// convex or was clipped are skipped, and dropped by <see cref="Compact"/>.</summary>
    internal unsafe struct CapZOrder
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

        // The first entry from `from` on whose code is at least `code`.
        public int LowerBound(uint code, int from = 0)
        {
            return LowerBound((ulong)code << 32, from, Count);
        }

        // The first entry from `from` on whose code is at least `code`, as LowerBound, found by doubling steps from
        // `from` before the binary search: the entry sought is usually a few on.
        public int SearchFrom(uint code, int from)
        {
            ulong key = (ulong)code << 32;
            int lo = from, step = 1;
            int hi = from;
            while (hi < Count && Sorted[hi] < key)
            {
                lo = hi + 1;
                hi += step;
                step <<= 1;
            }
            return LowerBound(key, lo, math.min(hi, Count));
        }

        // The first entry in [lo, hi) whose key is at least `key` (hi when none is), by binary search.
        int LowerBound(ulong key, int lo, int hi)
        {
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

        // Whether a code lies in the box whose corners have codes zMin and zMax (x on the even bits, y on the odd).
        public static bool InBox(uint code, uint zMin, uint zMax)
        {
            const uint xBits = 0x55555555u, yBits = 0xAAAAAAAAu;
            return (code & xBits) >= (zMin & xBits) && (code & xBits) <= (zMax & xBits) &&
                   (code & yBits) >= (zMin & yBits) && (code & yBits) <= (zMax & yBits);
        }

        // The smallest code above `code` that lies in the box [zMin, zMax], for a code between them but outside the
        // box (BIGMIN, Tropf and Herzog 1981): the scan jumps over the stretches of the z-range outside the box.
        public static uint NextInBox(uint code, uint zMin, uint zMax)
        {
            uint next = 0;
            for (int bit = 29; bit >= 0; bit--)
            {
                uint mask = 1u << bit;
                // The lower bits of the same coordinate as this bit.
                uint below = ((bit & 1) == 0 ? 0x55555555u : 0xAAAAAAAAu) & (mask - 1);
                bool c = (code & mask) != 0, lo = (zMin & mask) != 0, hi = (zMax & mask) != 0;
                if (!c && !lo && hi)
                {
                    next = (zMin & ~below) | mask;
                    zMax = (zMax & ~mask) | below;
                }
                else if (!c && lo && hi)
                    return zMin;
                else if (c && !lo && !hi)
                    return next;
                else if (c && !lo && hi)
                    zMin = (zMin & ~below) | mask;
            }
            return next;
        }

        // The quantisation frame of the z-order: the box of the ring's remaining nodes.
        public static CapZOrder Frame(int start, int remaining, int* point, int* next, float2* p, double sign)
        {
            float2 min = new float2(float.PositiveInfinity), max = new float2(float.NegativeInfinity);
            int node = start;
            for (int i = 0; i < remaining; i++, node = next[node])
            {
                float2 q = Working(p, point, node, sign);
                min = math.min(min, q);
                max = math.max(max, q);
            }
            float extent = math.cmax(max - min);
            return new CapZOrder { Min = min, Scale = extent > 0f ? 32767f / extent : 0f };
        }

        /// <summary>Drops the entries whose corner is no longer reflex (turned convex, or clipped), keeping the
        /// order.</summary>
        public void Compact(byte* reflex)
        {
            int kept = 0;
            for (int i = 0; i < Count; i++)
                if (reflex[(int)(Sorted[i] & 0xFFFFFFFFu)] != 0)
                    Sorted[kept++] = Sorted[i];
            Count = kept;
        }

        // Sorts the ring's reflex corners by (code, node) into cap.ZSort.
        public void SortReflex(ref CapScratch cap, int start, int remaining, int* point, int* next, float2* p,
            double sign, byte* reflex)
        {
            cap.ZSort.Clear();
            int node = start;
            for (int i = 0; i < remaining; i++, node = next[node])
                if (reflex[node] != 0)
                    cap.ZSort.Add(((ulong)Code(Working(p, point, node, sign)) << 32) | (uint)node);
            KeySorter.Sort(cap.ZSort, cap.SortTemp, cap.SortCounts);
            Sorted = cap.ZSort.GetUnsafePtr();
            Count = cap.ZSort.Length;
        }
    }
}
