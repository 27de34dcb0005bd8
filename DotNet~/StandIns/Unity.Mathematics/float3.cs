// Mirrors Unity.Mathematics src/Unity.Mathematics/float3.gen.cs (members used by the package only).
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 3 component vector of floats (stand-in for Unity.Mathematics.float3).</summary>
    [Serializable]
    public partial struct float3 : IEquatable<float3>, IFormattable
    {
        public float x;
        public float y;
        public float z;

        /// <summary>float3 zero value.</summary>
        public static readonly float3 zero;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float3(float x, float y, float z)
        {
            this.x = x;
            this.y = y;
            this.z = z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float3(float x, float2 yz)
        {
            this.x = x;
            y = yz.x;
            z = yz.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float3(float2 xy, float z)
        {
            x = xy.x;
            y = xy.y;
            this.z = z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float3(float3 xyz)
        {
            x = xyz.x;
            y = xyz.y;
            z = xyz.z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float3(float v)
        {
            x = v;
            y = v;
            z = v;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static implicit operator float3(float v) { return new float3(v); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator *(float3 lhs, float3 rhs) { return new float3(lhs.x * rhs.x, lhs.y * rhs.y, lhs.z * rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator *(float3 lhs, float rhs) { return new float3(lhs.x * rhs, lhs.y * rhs, lhs.z * rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator *(float lhs, float3 rhs) { return new float3(lhs * rhs.x, lhs * rhs.y, lhs * rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator +(float3 lhs, float3 rhs) { return new float3(lhs.x + rhs.x, lhs.y + rhs.y, lhs.z + rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator +(float3 lhs, float rhs) { return new float3(lhs.x + rhs, lhs.y + rhs, lhs.z + rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator +(float lhs, float3 rhs) { return new float3(lhs + rhs.x, lhs + rhs.y, lhs + rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator -(float3 lhs, float3 rhs) { return new float3(lhs.x - rhs.x, lhs.y - rhs.y, lhs.z - rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator -(float3 lhs, float rhs) { return new float3(lhs.x - rhs, lhs.y - rhs, lhs.z - rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator -(float lhs, float3 rhs) { return new float3(lhs - rhs.x, lhs - rhs.y, lhs - rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator /(float3 lhs, float3 rhs) { return new float3(lhs.x / rhs.x, lhs.y / rhs.y, lhs.z / rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator /(float3 lhs, float rhs) { return new float3(lhs.x / rhs, lhs.y / rhs, lhs.z / rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator /(float lhs, float3 rhs) { return new float3(lhs / rhs.x, lhs / rhs.y, lhs / rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 operator -(float3 val) { return new float3(-val.x, -val.y, -val.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator <(float3 lhs, float3 rhs) { return new bool3(lhs.x < rhs.x, lhs.y < rhs.y, lhs.z < rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator <(float3 lhs, float rhs) { return new bool3(lhs.x < rhs, lhs.y < rhs, lhs.z < rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator <(float lhs, float3 rhs) { return new bool3(lhs < rhs.x, lhs < rhs.y, lhs < rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator <=(float3 lhs, float3 rhs) { return new bool3(lhs.x <= rhs.x, lhs.y <= rhs.y, lhs.z <= rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator <=(float3 lhs, float rhs) { return new bool3(lhs.x <= rhs, lhs.y <= rhs, lhs.z <= rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator <=(float lhs, float3 rhs) { return new bool3(lhs <= rhs.x, lhs <= rhs.y, lhs <= rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator >(float3 lhs, float3 rhs) { return new bool3(lhs.x > rhs.x, lhs.y > rhs.y, lhs.z > rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator >(float3 lhs, float rhs) { return new bool3(lhs.x > rhs, lhs.y > rhs, lhs.z > rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator >(float lhs, float3 rhs) { return new bool3(lhs > rhs.x, lhs > rhs.y, lhs > rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator >=(float3 lhs, float3 rhs) { return new bool3(lhs.x >= rhs.x, lhs.y >= rhs.y, lhs.z >= rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator >=(float3 lhs, float rhs) { return new bool3(lhs.x >= rhs, lhs.y >= rhs, lhs.z >= rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator >=(float lhs, float3 rhs) { return new bool3(lhs >= rhs.x, lhs >= rhs.y, lhs >= rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator ==(float3 lhs, float3 rhs) { return new bool3(lhs.x == rhs.x, lhs.y == rhs.y, lhs.z == rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator ==(float3 lhs, float rhs) { return new bool3(lhs.x == rhs, lhs.y == rhs, lhs.z == rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator ==(float lhs, float3 rhs) { return new bool3(lhs == rhs.x, lhs == rhs.y, lhs == rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator !=(float3 lhs, float3 rhs) { return new bool3(lhs.x != rhs.x, lhs.y != rhs.y, lhs.z != rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator !=(float3 lhs, float rhs) { return new bool3(lhs.x != rhs, lhs.y != rhs, lhs.z != rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator !=(float lhs, float3 rhs) { return new bool3(lhs != rhs.x, lhs != rhs.y, lhs != rhs.z); }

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

        /// <summary>Swizzle: (x, z).</summary>
        public float2 xz
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get { return new float2(x, z); }
            set { x = value.x; z = value.y; }
        }

        /// <summary>Swizzle: (y, x).</summary>
        public float2 yx
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get { return new float2(y, x); }
            set { y = value.x; x = value.y; }
        }

        /// <summary>Swizzle: (y, z).</summary>
        public float2 yz
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get { return new float2(y, z); }
            set { y = value.x; z = value.y; }
        }

        /// <summary>Swizzle: (z, x).</summary>
        public float2 zx
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get { return new float2(z, x); }
            set { z = value.x; x = value.y; }
        }

        /// <summary>Swizzle: (z, y).</summary>
        public float2 zy
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get { return new float2(z, y); }
            set { z = value.x; y = value.y; }
        }

        /// <summary>Component by index 0..2; out of range throws ArgumentException under collection checks.</summary>
        public unsafe float this[int index]
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get
            {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
                if ((uint)index >= 3)
                    throw new ArgumentException("index must be between[0...2]");
#endif
                fixed (float* p = &x) { return p[index]; }
            }
            set
            {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
                if ((uint)index >= 3)
                    throw new ArgumentException("index must be between[0...2]");
#endif
                fixed (float* p = &x) { p[index] = value; }
            }
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(float3 rhs) { return x == rhs.x && y == rhs.y && z == rhs.z; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is float3 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("float3({0}f, {1}f, {2}f)", x, y, z);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("float3({0}f, {1}f, {2}f)",
                x.ToString(format, formatProvider), y.ToString(format, formatProvider), z.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 float3(float x, float y, float z) { return new float3(x, y, z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 float3(float x, float2 yz) { return new float3(x, yz); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 float3(float2 xy, float z) { return new float3(xy, z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 float3(float3 xyz) { return new float3(xyz); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 float3(float v) { return new float3(v); }

        /// <summary>Hash of a float3: csum(asuint(v) * uint3(0x9B13B92D, 0x4ABF0813, 0x86068063)) + 0xD75513F9.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint hash(float3 v)
        {
            return hash_dot(asuint(v), 0x9B13B92Du, 0x4ABF0813u, 0x86068063u) + 0xD75513F9u;
        }
    }
}
