// Mirrors Unity.Mathematics src/Unity.Mathematics/uint3.gen.cs (members used by the package only).
// GetHashCode is math.hash(this) with the real constants; ToString formats as the real one.
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 3 component vector of uints (stand-in for Unity.Mathematics.uint3).</summary>
    [Serializable]
    public partial struct uint3 : IEquatable<uint3>, IFormattable
    {
        public uint x;
        public uint y;
        public uint z;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint3(uint x, uint y, uint z)
        {
            this.x = x;
            this.y = y;
            this.z = z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint3(uint x, uint2 yz)
        {
            this.x = x;
            y = yz.x;
            z = yz.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint3(uint2 xy, uint z)
        {
            x = xy.x;
            y = xy.y;
            this.z = z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint3(uint3 xyz)
        {
            x = xyz.x;
            y = xyz.y;
            z = xyz.z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint3(uint v)
        {
            x = v;
            y = v;
            z = v;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 operator *(uint3 lhs, uint3 rhs) { return new uint3(lhs.x * rhs.x, lhs.y * rhs.y, lhs.z * rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 operator *(uint3 lhs, uint rhs) { return new uint3(lhs.x * rhs, lhs.y * rhs, lhs.z * rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 operator *(uint lhs, uint3 rhs) { return new uint3(lhs * rhs.x, lhs * rhs.y, lhs * rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 operator +(uint3 lhs, uint3 rhs) { return new uint3(lhs.x + rhs.x, lhs.y + rhs.y, lhs.z + rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 operator +(uint3 lhs, uint rhs) { return new uint3(lhs.x + rhs, lhs.y + rhs, lhs.z + rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 operator +(uint lhs, uint3 rhs) { return new uint3(lhs + rhs.x, lhs + rhs.y, lhs + rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 operator ^(uint3 lhs, uint3 rhs) { return new uint3(lhs.x ^ rhs.x, lhs.y ^ rhs.y, lhs.z ^ rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 operator ^(uint3 lhs, uint rhs) { return new uint3(lhs.x ^ rhs, lhs.y ^ rhs, lhs.z ^ rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 operator ^(uint lhs, uint3 rhs) { return new uint3(lhs ^ rhs.x, lhs ^ rhs.y, lhs ^ rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(uint3 rhs) { return x == rhs.x && y == rhs.y && z == rhs.z; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is uint3 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("uint3({0}, {1}, {2})", x, y, z);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("uint3({0}, {1}, {2})", x.ToString(format, formatProvider), y.ToString(format, formatProvider), z.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 uint3(uint x, uint y, uint z) { return new uint3(x, y, z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 uint3(uint x, uint2 yz) { return new uint3(x, yz); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 uint3(uint2 xy, uint z) { return new uint3(xy, z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 uint3(uint3 xyz) { return new uint3(xyz); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 uint3(uint v) { return new uint3(v); }

        /// <summary>Hash of a uint3: csum(v * uint3(0xCD266C89u, 0xF1852A33u, 0x77E35E77u)) + 0x863E3729u.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint hash(uint3 v)
        {
            unchecked
            {
                return v.x * 0xCD266C89u + v.y * 0xF1852A33u + v.z * 0x77E35E77u + 0x863E3729u;
            }
        }
    }
}
