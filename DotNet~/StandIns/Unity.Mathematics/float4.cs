// Mirrors Unity.Mathematics src/Unity.Mathematics/float4.gen.cs (members used by the package only).
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 4 component vector of floats (stand-in for Unity.Mathematics.float4).</summary>
    [Serializable]
    public partial struct float4 : IEquatable<float4>, IFormattable
    {
        public float x;
        public float y;
        public float z;
        public float w;

        /// <summary>float4 zero value.</summary>
        public static readonly float4 zero;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float4(float x, float y, float z, float w)
        {
            this.x = x;
            this.y = y;
            this.z = z;
            this.w = w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float4(float x, float y, float2 zw)
        {
            this.x = x;
            this.y = y;
            z = zw.x;
            w = zw.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float4(float x, float2 yz, float w)
        {
            this.x = x;
            y = yz.x;
            z = yz.y;
            this.w = w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float4(float x, float3 yzw)
        {
            this.x = x;
            y = yzw.x;
            z = yzw.y;
            w = yzw.z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float4(float2 xy, float z, float w)
        {
            x = xy.x;
            y = xy.y;
            this.z = z;
            this.w = w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float4(float2 xy, float2 zw)
        {
            x = xy.x;
            y = xy.y;
            z = zw.x;
            w = zw.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float4(float3 xyz, float w)
        {
            x = xyz.x;
            y = xyz.y;
            z = xyz.z;
            this.w = w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float4(float4 xyzw)
        {
            x = xyzw.x;
            y = xyzw.y;
            z = xyzw.z;
            w = xyzw.w;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float4(float v)
        {
            x = v;
            y = v;
            z = v;
            w = v;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static implicit operator float4(float v) { return new float4(v); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator *(float4 lhs, float4 rhs) { return new float4(lhs.x * rhs.x, lhs.y * rhs.y, lhs.z * rhs.z, lhs.w * rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator *(float4 lhs, float rhs) { return new float4(lhs.x * rhs, lhs.y * rhs, lhs.z * rhs, lhs.w * rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator *(float lhs, float4 rhs) { return new float4(lhs * rhs.x, lhs * rhs.y, lhs * rhs.z, lhs * rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator +(float4 lhs, float4 rhs) { return new float4(lhs.x + rhs.x, lhs.y + rhs.y, lhs.z + rhs.z, lhs.w + rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator +(float4 lhs, float rhs) { return new float4(lhs.x + rhs, lhs.y + rhs, lhs.z + rhs, lhs.w + rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator +(float lhs, float4 rhs) { return new float4(lhs + rhs.x, lhs + rhs.y, lhs + rhs.z, lhs + rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator -(float4 lhs, float4 rhs) { return new float4(lhs.x - rhs.x, lhs.y - rhs.y, lhs.z - rhs.z, lhs.w - rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator -(float4 lhs, float rhs) { return new float4(lhs.x - rhs, lhs.y - rhs, lhs.z - rhs, lhs.w - rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator -(float lhs, float4 rhs) { return new float4(lhs - rhs.x, lhs - rhs.y, lhs - rhs.z, lhs - rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator /(float4 lhs, float4 rhs) { return new float4(lhs.x / rhs.x, lhs.y / rhs.y, lhs.z / rhs.z, lhs.w / rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator /(float4 lhs, float rhs) { return new float4(lhs.x / rhs, lhs.y / rhs, lhs.z / rhs, lhs.w / rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator /(float lhs, float4 rhs) { return new float4(lhs / rhs.x, lhs / rhs.y, lhs / rhs.z, lhs / rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 operator -(float4 val) { return new float4(-val.x, -val.y, -val.z, -val.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator <(float4 lhs, float4 rhs) { return new bool4(lhs.x < rhs.x, lhs.y < rhs.y, lhs.z < rhs.z, lhs.w < rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator <(float4 lhs, float rhs) { return new bool4(lhs.x < rhs, lhs.y < rhs, lhs.z < rhs, lhs.w < rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator <(float lhs, float4 rhs) { return new bool4(lhs < rhs.x, lhs < rhs.y, lhs < rhs.z, lhs < rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator <=(float4 lhs, float4 rhs) { return new bool4(lhs.x <= rhs.x, lhs.y <= rhs.y, lhs.z <= rhs.z, lhs.w <= rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator <=(float4 lhs, float rhs) { return new bool4(lhs.x <= rhs, lhs.y <= rhs, lhs.z <= rhs, lhs.w <= rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator <=(float lhs, float4 rhs) { return new bool4(lhs <= rhs.x, lhs <= rhs.y, lhs <= rhs.z, lhs <= rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator >(float4 lhs, float4 rhs) { return new bool4(lhs.x > rhs.x, lhs.y > rhs.y, lhs.z > rhs.z, lhs.w > rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator >(float4 lhs, float rhs) { return new bool4(lhs.x > rhs, lhs.y > rhs, lhs.z > rhs, lhs.w > rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator >(float lhs, float4 rhs) { return new bool4(lhs > rhs.x, lhs > rhs.y, lhs > rhs.z, lhs > rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator >=(float4 lhs, float4 rhs) { return new bool4(lhs.x >= rhs.x, lhs.y >= rhs.y, lhs.z >= rhs.z, lhs.w >= rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator >=(float4 lhs, float rhs) { return new bool4(lhs.x >= rhs, lhs.y >= rhs, lhs.z >= rhs, lhs.w >= rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator >=(float lhs, float4 rhs) { return new bool4(lhs >= rhs.x, lhs >= rhs.y, lhs >= rhs.z, lhs >= rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator ==(float4 lhs, float4 rhs) { return new bool4(lhs.x == rhs.x, lhs.y == rhs.y, lhs.z == rhs.z, lhs.w == rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator ==(float4 lhs, float rhs) { return new bool4(lhs.x == rhs, lhs.y == rhs, lhs.z == rhs, lhs.w == rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator ==(float lhs, float4 rhs) { return new bool4(lhs == rhs.x, lhs == rhs.y, lhs == rhs.z, lhs == rhs.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator !=(float4 lhs, float4 rhs) { return new bool4(lhs.x != rhs.x, lhs.y != rhs.y, lhs.z != rhs.z, lhs.w != rhs.w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator !=(float4 lhs, float rhs) { return new bool4(lhs.x != rhs, lhs.y != rhs, lhs.z != rhs, lhs.w != rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool4 operator !=(float lhs, float4 rhs) { return new bool4(lhs != rhs.x, lhs != rhs.y, lhs != rhs.z, lhs != rhs.w); }

        /// <summary>Swizzle: (x, y, z).</summary>
        public float3 xyz
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get { return new float3(x, y, z); }
            set { x = value.x; y = value.y; z = value.z; }
        }

        /// <summary>Swizzle: (x, y).</summary>
        public float2 xy
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get { return new float2(x, y); }
            set { x = value.x; y = value.y; }
        }

        /// <summary>Swizzle: (z, w).</summary>
        public float2 zw
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get { return new float2(z, w); }
            set { z = value.x; w = value.y; }
        }

        /// <summary>Component by index 0..3; out of range throws ArgumentException under collection checks.</summary>
        public unsafe float this[int index]
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get
            {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
                if ((uint)index >= 4)
                    throw new ArgumentException("index must be between[0...3]");
#endif
                fixed (float* p = &x) { return p[index]; }
            }
            set
            {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
                if ((uint)index >= 4)
                    throw new ArgumentException("index must be between[0...3]");
#endif
                fixed (float* p = &x) { p[index] = value; }
            }
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(float4 rhs) { return x == rhs.x && y == rhs.y && z == rhs.z && w == rhs.w; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is float4 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("float4({0}f, {1}f, {2}f, {3}f)", x, y, z, w);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("float4({0}f, {1}f, {2}f, {3}f)",
                x.ToString(format, formatProvider), y.ToString(format, formatProvider),
                z.ToString(format, formatProvider), w.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 float4(float x, float y, float z, float w) { return new float4(x, y, z, w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 float4(float x, float y, float2 zw) { return new float4(x, y, zw); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 float4(float x, float2 yz, float w) { return new float4(x, yz, w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 float4(float x, float3 yzw) { return new float4(x, yzw); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 float4(float2 xy, float z, float w) { return new float4(xy, z, w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 float4(float2 xy, float2 zw) { return new float4(xy, zw); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 float4(float3 xyz, float w) { return new float4(xyz, w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 float4(float4 xyzw) { return new float4(xyzw); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 float4(float v) { return new float4(v); }

        // Needed by float4.GetHashCode (and quaternion's); same constants as the real math.hash(float4).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static uint hash(float4 v)
        {
            unchecked
            {
                return asuint(v.x) * 0xE69626FFu + asuint(v.y) * 0xBD010EEBu
                     + asuint(v.z) * 0x9CEDE1D1u + asuint(v.w) * 0x43BE0B51u + 0xAF836EE1u;
            }
        }
    }
}
