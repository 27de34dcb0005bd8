// Mirrors Unity.Mathematics src/Unity.Mathematics/uint4.gen.cs (members used by the package only).
// GetHashCode is math.hash(this) with the real constants; ToString formats as the real one.
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 4 component vector of uints (stand-in for Unity.Mathematics.uint4).</summary>
    [Serializable]
    public partial struct uint4 : IEquatable<uint4>, IFormattable
    {
        public uint x;
        public uint y;
        public uint z;
        public uint w;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint4(uint x, uint y, uint z, uint w)
        {
            this.x = x;
            this.y = y;
            this.z = z;
            this.w = w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint4(uint x, uint y, uint2 zw)
        {
            this.x = x;
            this.y = y;
            z = zw.x;
            w = zw.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint4(uint x, uint2 yz, uint w)
        {
            this.x = x;
            y = yz.x;
            z = yz.y;
            this.w = w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint4(uint x, uint3 yzw)
        {
            this.x = x;
            y = yzw.x;
            z = yzw.y;
            w = yzw.z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint4(uint2 xy, uint z, uint w)
        {
            x = xy.x;
            y = xy.y;
            this.z = z;
            this.w = w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint4(uint2 xy, uint2 zw)
        {
            x = xy.x;
            y = xy.y;
            z = zw.x;
            w = zw.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint4(uint3 xyz, uint w)
        {
            x = xyz.x;
            y = xyz.y;
            z = xyz.z;
            this.w = w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint4(uint4 xyzw)
        {
            x = xyzw.x;
            y = xyzw.y;
            z = xyzw.z;
            w = xyzw.w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public uint4(uint v)
        {
            x = v;
            y = v;
            z = v;
            w = v;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 operator *(uint4 lhs, uint4 rhs) { return new uint4(lhs.x * rhs.x, lhs.y * rhs.y, lhs.z * rhs.z, lhs.w * rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 operator *(uint4 lhs, uint rhs) { return new uint4(lhs.x * rhs, lhs.y * rhs, lhs.z * rhs, lhs.w * rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 operator *(uint lhs, uint4 rhs) { return new uint4(lhs * rhs.x, lhs * rhs.y, lhs * rhs.z, lhs * rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 operator +(uint4 lhs, uint4 rhs) { return new uint4(lhs.x + rhs.x, lhs.y + rhs.y, lhs.z + rhs.z, lhs.w + rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 operator +(uint4 lhs, uint rhs) { return new uint4(lhs.x + rhs, lhs.y + rhs, lhs.z + rhs, lhs.w + rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 operator +(uint lhs, uint4 rhs) { return new uint4(lhs + rhs.x, lhs + rhs.y, lhs + rhs.z, lhs + rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 operator ^(uint4 lhs, uint4 rhs) { return new uint4(lhs.x ^ rhs.x, lhs.y ^ rhs.y, lhs.z ^ rhs.z, lhs.w ^ rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 operator ^(uint4 lhs, uint rhs) { return new uint4(lhs.x ^ rhs, lhs.y ^ rhs, lhs.z ^ rhs, lhs.w ^ rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 operator ^(uint lhs, uint4 rhs) { return new uint4(lhs ^ rhs.x, lhs ^ rhs.y, lhs ^ rhs.z, lhs ^ rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(uint4 rhs) { return x == rhs.x && y == rhs.y && z == rhs.z && w == rhs.w; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is uint4 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("uint4({0}, {1}, {2}, {3})", x, y, z, w);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("uint4({0}, {1}, {2}, {3})", x.ToString(format, formatProvider), y.ToString(format, formatProvider), z.ToString(format, formatProvider), w.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 uint4(uint x, uint y, uint z, uint w) { return new uint4(x, y, z, w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 uint4(uint x, uint y, uint2 zw) { return new uint4(x, y, zw); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 uint4(uint x, uint2 yz, uint w) { return new uint4(x, yz, w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 uint4(uint x, uint3 yzw) { return new uint4(x, yzw); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 uint4(uint2 xy, uint z, uint w) { return new uint4(xy, z, w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 uint4(uint2 xy, uint2 zw) { return new uint4(xy, zw); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 uint4(uint3 xyz, uint w) { return new uint4(xyz, w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 uint4(uint4 xyzw) { return new uint4(xyzw); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint4 uint4(uint v) { return new uint4(v); }

        /// <summary>Hash of a uint4: csum(v * uint4(0xB492BF15u, 0xD37220E3u, 0x7AA2C2BDu, 0xE16BC89Du)) + 0x7AA07CD3u.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint hash(uint4 v)
        {
            unchecked
            {
                return v.x * 0xB492BF15u + v.y * 0xD37220E3u + v.z * 0x7AA2C2BDu + v.w * 0xE16BC89Du + 0x7AA07CD3u;
            }
        }
    }
}
