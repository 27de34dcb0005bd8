// Mirrors Unity.Mathematics src/Unity.Mathematics/float2.gen.cs (members used by the package only).
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 2 component vector of floats (stand-in for Unity.Mathematics.float2).</summary>
    [Serializable]
    public partial struct float2 : IEquatable<float2>, IFormattable
    {
        public float x;
        public float y;

        /// <summary>float2 zero value.</summary>
        public static readonly float2 zero;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float2(float x, float y)
        {
            this.x = x;
            this.y = y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float2(float2 xy)
        {
            x = xy.x;
            y = xy.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float2(float v)
        {
            x = v;
            y = v;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static implicit operator float2(float v) { return new float2(v); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator *(float2 lhs, float2 rhs) { return new float2(lhs.x * rhs.x, lhs.y * rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator *(float2 lhs, float rhs) { return new float2(lhs.x * rhs, lhs.y * rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator *(float lhs, float2 rhs) { return new float2(lhs * rhs.x, lhs * rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator +(float2 lhs, float2 rhs) { return new float2(lhs.x + rhs.x, lhs.y + rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator +(float2 lhs, float rhs) { return new float2(lhs.x + rhs, lhs.y + rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator +(float lhs, float2 rhs) { return new float2(lhs + rhs.x, lhs + rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator -(float2 lhs, float2 rhs) { return new float2(lhs.x - rhs.x, lhs.y - rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator -(float2 lhs, float rhs) { return new float2(lhs.x - rhs, lhs.y - rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator -(float lhs, float2 rhs) { return new float2(lhs - rhs.x, lhs - rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator /(float2 lhs, float2 rhs) { return new float2(lhs.x / rhs.x, lhs.y / rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator /(float2 lhs, float rhs) { return new float2(lhs.x / rhs, lhs.y / rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator /(float lhs, float2 rhs) { return new float2(lhs / rhs.x, lhs / rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 operator -(float2 val) { return new float2(-val.x, -val.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator <(float2 lhs, float2 rhs) { return new bool2(lhs.x < rhs.x, lhs.y < rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator <(float2 lhs, float rhs) { return new bool2(lhs.x < rhs, lhs.y < rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator <(float lhs, float2 rhs) { return new bool2(lhs < rhs.x, lhs < rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator <=(float2 lhs, float2 rhs) { return new bool2(lhs.x <= rhs.x, lhs.y <= rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator <=(float2 lhs, float rhs) { return new bool2(lhs.x <= rhs, lhs.y <= rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator <=(float lhs, float2 rhs) { return new bool2(lhs <= rhs.x, lhs <= rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator >(float2 lhs, float2 rhs) { return new bool2(lhs.x > rhs.x, lhs.y > rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator >(float2 lhs, float rhs) { return new bool2(lhs.x > rhs, lhs.y > rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator >(float lhs, float2 rhs) { return new bool2(lhs > rhs.x, lhs > rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator >=(float2 lhs, float2 rhs) { return new bool2(lhs.x >= rhs.x, lhs.y >= rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator >=(float2 lhs, float rhs) { return new bool2(lhs.x >= rhs, lhs.y >= rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator >=(float lhs, float2 rhs) { return new bool2(lhs >= rhs.x, lhs >= rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator ==(float2 lhs, float2 rhs) { return new bool2(lhs.x == rhs.x, lhs.y == rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator ==(float2 lhs, float rhs) { return new bool2(lhs.x == rhs, lhs.y == rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator ==(float lhs, float2 rhs) { return new bool2(lhs == rhs.x, lhs == rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator !=(float2 lhs, float2 rhs) { return new bool2(lhs.x != rhs.x, lhs.y != rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator !=(float2 lhs, float rhs) { return new bool2(lhs.x != rhs, lhs.y != rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator !=(float lhs, float2 rhs) { return new bool2(lhs != rhs.x, lhs != rhs.y); }

        /// <summary>Swizzle: (y, x).</summary>
        public float2 yx
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get { return new float2(y, x); }
            set { y = value.x; x = value.y; }
        }

        /// <summary>Component by index 0..1; out of range throws ArgumentException under collection checks.</summary>
        public unsafe float this[int index]
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get
            {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
                if ((uint)index >= 2)
                    throw new ArgumentException("index must be between[0...1]");
#endif
                fixed (float* p = &x) { return p[index]; }
            }
            set
            {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
                if ((uint)index >= 2)
                    throw new ArgumentException("index must be between[0...1]");
#endif
                fixed (float* p = &x) { p[index] = value; }
            }
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(float2 rhs) { return x == rhs.x && y == rhs.y; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is float2 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("float2({0}f, {1}f)", x, y);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("float2({0}f, {1}f)", x.ToString(format, formatProvider), y.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 float2(float x, float y) { return new float2(x, y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 float2(float2 xy) { return new float2(xy); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 float2(float v) { return new float2(v); }

        // Needed by float2.GetHashCode; same constants as the real math.hash(float2).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static uint hash(float2 v)
        {
            unchecked
            {
                return asuint(v.x) * 0xFA3A3285u + asuint(v.y) * 0xAD55999Du + 0xDCDD5341u;
            }
        }
    }
}
