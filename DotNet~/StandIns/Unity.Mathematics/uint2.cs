// Mirrors Unity.Mathematics src/Unity.Mathematics/uint2.gen.cs (members used by the package only).
// GetHashCode is math.hash(this) with the real constants; ToString formats as the real one.
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 2 component vector of uints (stand-in for Unity.Mathematics.uint2).</summary>
    [Serializable]
    public partial struct uint2 : IEquatable<uint2>, IFormattable
    {
        public uint x;
        public uint y;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint2(uint x, uint y)
        {
            this.x = x;
            this.y = y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint2(uint2 xy)
        {
            x = xy.x;
            y = xy.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint2(uint v)
        {
            x = v;
            y = v;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 operator *(uint2 lhs, uint2 rhs) { return new uint2(lhs.x * rhs.x, lhs.y * rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 operator *(uint2 lhs, uint rhs) { return new uint2(lhs.x * rhs, lhs.y * rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 operator *(uint lhs, uint2 rhs) { return new uint2(lhs * rhs.x, lhs * rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 operator +(uint2 lhs, uint2 rhs) { return new uint2(lhs.x + rhs.x, lhs.y + rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 operator +(uint2 lhs, uint rhs) { return new uint2(lhs.x + rhs, lhs.y + rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 operator +(uint lhs, uint2 rhs) { return new uint2(lhs + rhs.x, lhs + rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 operator ^(uint2 lhs, uint2 rhs) { return new uint2(lhs.x ^ rhs.x, lhs.y ^ rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 operator ^(uint2 lhs, uint rhs) { return new uint2(lhs.x ^ rhs, lhs.y ^ rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 operator ^(uint lhs, uint2 rhs) { return new uint2(lhs ^ rhs.x, lhs ^ rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(uint2 rhs) { return x == rhs.x && y == rhs.y; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is uint2 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("uint2({0}, {1})", x, y);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("uint2({0}, {1})", x.ToString(format, formatProvider), y.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 uint2(uint x, uint y) { return new uint2(x, y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 uint2(uint2 xy) { return new uint2(xy); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint2 uint2(uint v) { return new uint2(v); }

        /// <summary>Hash of a uint2: csum(v * uint2(0x4473BBB1u, 0xCBA11D5Fu)) + 0x685835CFu.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint hash(uint2 v)
        {
            unchecked
            {
                return v.x * 0x4473BBB1u + v.y * 0xCBA11D5Fu + 0x685835CFu;
            }
        }
    }
}
