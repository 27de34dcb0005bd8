// The z-order (Morton order) of a ring's reflex corners, for the ear test's local search.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;
using static RealtimeDestruction.Core.PolygonMath;

namespace RealtimeDestruction.Core
{
    /// <summary>The ring's reflex corners in z-order (Morton order of their quantised working-frame positions),
    /// sorted, for the ear test's local search (the idea of mapbox's earcut). Entries whose corner has turned
    /// convex or was clipped stay in the array and are skipped.</summary>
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

        // Sorts the ring's reflex corners by (code, node) into cap.ZSort.
        public void SortReflex(ref CapScratch cap, int start, int remaining, int* point, int* next, float2* p,
            double sign, byte* reflex)
        {
            cap.ZSort.Clear();
            int node = start;
            for (int i = 0; i < remaining; i++, node = next[node])
                if (reflex[node] != 0)
                    cap.ZSort.Add(((ulong)Code(Working(p, point, node, sign)) << 32) | (uint)node);
            cap.ZSort.Sort();
            Sorted = cap.ZSort.GetUnsafePtr();
            Count = cap.ZSort.Length;
        }
    }
}
