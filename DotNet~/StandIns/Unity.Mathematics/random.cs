// Mirrors Unity.Mathematics src/Unity.Mathematics/random.cs (members used by the package only).
// The generator must match the real one bit for bit: a seed gives the same fracture in Unity and here.
using System;
using System.Diagnostics;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>
    /// 32-bit xorshift random number generator (shifts 13, 17, 5); stand-in for Unity.Mathematics.Random.
    /// Every draw returns the current state and then advances it.
    /// </summary>
    [Serializable]
    public partial struct Random
    {
        /// <summary>The generator state. It must not be zero.</summary>
        public uint state;

        /// <summary>Seeds the generator (seed must be non-zero) and advances it once.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public Random(uint seed)
        {
            state = seed;
            CheckInitState();
            NextState();
        }

        /// <summary>
        /// Creates a generator seeded from a hashed index (index must not be uint.MaxValue): the seed is the
        /// Wang hash of index + 62, so that uint.MaxValue is the one index hashing to the forbidden seed 0.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Random CreateFromIndex(uint index)
        {
            CheckIndexForHash(index);
            return new Random(WangHash(unchecked(index + 62u)));
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static uint WangHash(uint n)
        {
            unchecked
            {
                n = (n ^ 61u) ^ (n >> 16);
                n *= 9u;
                n ^= n >> 4;
                n *= 0x27d4eb2du;
                n ^= n >> 15;
                return n;
            }
        }

        /// <summary>Re-seeds the generator and advances it once (a zero seed throws on that advance).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public void InitState(uint seed = 0x6E624EB7u)
        {
            state = seed;
            NextState();
        }

        /// <summary>Uniform uint in [0, 4294967294]: the drawn state minus one.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint NextUInt()
        {
            return unchecked(NextState() - 1u);
        }

        /// <summary>Uniform int in [min, max): the high 32 bits of state * (max - min), plus min.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public int NextInt(int min, int max)
        {
            CheckNextIntMinMax(min, max);
            unchecked
            {
                uint range = (uint)(max - min);
                return (int)(((ulong)NextState() * range) >> 32) + min;
            }
        }

        /// <summary>Uniform float in [0, 1): 23 high state bits as the mantissa of a float in [1, 2), minus 1.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float NextFloat()
        {
            return ToUnitFloat(NextState());
        }

        /// <summary>Uniform float2 in [0, 1) per component (x drawn first).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float2 NextFloat2()
        {
            uint sx = NextState();
            uint sy = NextState();
            return new float2(ToUnitFloat(sx), ToUnitFloat(sy));
        }

        /// <summary>Uniform float3 in [0, 1) per component (x drawn first).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float3 NextFloat3()
        {
            uint sx = NextState();
            uint sy = NextState();
            uint sz = NextState();
            return new float3(ToUnitFloat(sx), ToUnitFloat(sy), ToUnitFloat(sz));
        }

        /// <summary>NextFloat() * (max - min) + min.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float NextFloat(float min, float max) { return NextFloat() * (max - min) + min; }

        /// <summary>NextFloat2() * (max - min) + min.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float2 NextFloat2(float2 min, float2 max) { return NextFloat2() * (max - min) + min; }

        /// <summary>NextFloat3() * (max - min) + min.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float3 NextFloat3(float3 min, float3 max) { return NextFloat3() * (max - min) + min; }

        /// <summary>Unit 2D direction at angle NextFloat() * PI * 2: (cos, sin).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float2 NextFloat2Direction()
        {
            float angle = NextFloat() * math.PI * 2.0f;
            float s, c;
            math.sincos(angle, out s, out c);
            return new float2(c, s);
        }

        /// <summary>
        /// Uniform unit 3D direction: z uniform in [-1, 1), azimuth uniform in [0, 2 PI), from one NextFloat2().
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float3 NextFloat3Direction()
        {
            float2 rnd = NextFloat2();
            float z = rnd.x * 2.0f - 1.0f;
            float r = math.sqrt(math.max(1.0f - z * z, 0.0f));
            float angle = rnd.y * math.PI * 2.0f;
            float s, c;
            math.sincos(angle, out s, out c);
            return new float3(c * r, s * r, z);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static float ToUnitFloat(uint bits)
        {
            return math.asfloat(0x3f800000u | (bits >> 9)) - 1.0f;
        }

        // Returns the current state, then advances it by one xorshift step.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private uint NextState()
        {
            CheckState();
            uint previous = state;
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            return previous;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private void CheckInitState()
        {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            if (state == 0)
                throw new ArgumentException("Seed must be non-zero");
#endif
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static void CheckIndexForHash(uint index)
        {
            if (index == uint.MaxValue)
                throw new ArgumentException("Index must not be uint.MaxValue");
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private void CheckState()
        {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            if (state == 0)
                throw new ArgumentException("Invalid state 0. Random object has not been properly initialized");
#endif
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private void CheckNextIntMinMax(int min, int max)
        {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            if (min > max)
                throw new ArgumentException("min must be less than or equal to max");
#endif
        }
    }
}
