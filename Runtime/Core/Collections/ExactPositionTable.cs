// Open-addressing hash table of exact float3 positions, holding indices into a position array the caller owns.
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// The exact-position lookup shared by <see cref="PositionMap"/>, the exact weld of <see cref="PositionWelder"/>
    /// and the island labelling: a power-of-two array of slots (-1 = empty) holding indices into a caller's position
    /// array, linear probing from <see cref="Hash"/>. Positions are equal when their components compare equal (so -0
    /// equals +0); NaN is never equal to anything, so a NaN position is never found. The caller sizes the table
    /// (<see cref="Capacity"/>: load factor at most 1/2), fills it with -1 and stores the index where
    /// <see cref="Find"/> says.
    /// </summary>
    internal static unsafe class ExactPositionTable
    {
        /// <summary>The slot count for <paramref name="count"/> positions: a power of two, at least 16 and at least
        /// twice the count.</summary>
        public static int Capacity(int count) => math.ceilpow2(math.max(16, count * 2));

        /// <summary>A hash under which positions that compare equal hash alike (+0 turns -0 into +0).</summary>
        public static uint Hash(float3 p)
        {
            uint x = math.asuint(p.x + 0f);
            uint y = math.asuint(p.y + 0f);
            uint z = math.asuint(p.z + 0f);
            uint h = x * 0x8DA6B343u ^ y * 0xD8163841u ^ z * 0xCB1AB31Fu;
            h ^= h >> 15;
            h *= 0x2C1B3C6Du;
            h ^= h >> 12;
            return h;
        }

        /// <summary>The index stored in <paramref name="slots"/> whose position is exactly <paramref name="p"/>, or -1
        /// with <paramref name="slot"/> the empty slot where <paramref name="p"/> goes. <paramref name="mask"/> is the
        /// slot count - 1; the table must have an empty slot.</summary>
        public static int Find(int* slots, int mask, float3* positions, float3 p, out int slot)
        {
            slot = (int)(Hash(p) & (uint)mask);
            // A full table (a broken caller) fails the checks instead of probing forever.
            int probesLeft = mask + 1;
            while (true)
            {
                KernelChecks.Step(ref probesLeft);
                int j = slots[slot];
                if (j < 0)
                    return -1;
                float3 q = positions[j];
                if (q.x == p.x && q.y == p.y && q.z == p.z)
                    return j;
                slot = (slot + 1) & mask;
            }
        }
    }
}
