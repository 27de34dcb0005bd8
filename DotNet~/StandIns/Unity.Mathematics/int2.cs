// Mirrors Unity.Mathematics src/Unity.Mathematics/int2.gen.cs (members used by the package only).
// GetHashCode is math.hash(this) with the real constants; ToString formats as the real one.
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 2 component vector of ints (stand-in for Unity.Mathematics.int2).</summary>
    [Serializable]
    public partial struct int2 : IEquatable<int2>, IFormattable
    {
        public int x;
        public int y;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public int2(int x, int y)
        {
            this.x = x;
            this.y = y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public int2(int2 xy)
        {
            x = xy.x;
            y = xy.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public int2(int v)
        {
            x = v;
            y = v;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 operator *(int2 lhs, int2 rhs) { return new int2(lhs.x * rhs.x, lhs.y * rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 operator *(int2 lhs, int rhs) { return new int2(lhs.x * rhs, lhs.y * rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 operator *(int lhs, int2 rhs) { return new int2(lhs * rhs.x, lhs * rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 operator +(int2 lhs, int2 rhs) { return new int2(lhs.x + rhs.x, lhs.y + rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 operator +(int2 lhs, int rhs) { return new int2(lhs.x + rhs, lhs.y + rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 operator +(int lhs, int2 rhs) { return new int2(lhs + rhs.x, lhs + rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 operator -(int2 lhs, int2 rhs) { return new int2(lhs.x - rhs.x, lhs.y - rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 operator -(int2 lhs, int rhs) { return new int2(lhs.x - rhs, lhs.y - rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 operator -(int lhs, int2 rhs) { return new int2(lhs - rhs.x, lhs - rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator ==(int2 lhs, int2 rhs) { return new bool2(lhs.x == rhs.x, lhs.y == rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator ==(int2 lhs, int rhs) { return new bool2(lhs.x == rhs, lhs.y == rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator ==(int lhs, int2 rhs) { return new bool2(lhs == rhs.x, lhs == rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator !=(int2 lhs, int2 rhs) { return new bool2(lhs.x != rhs.x, lhs.y != rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator !=(int2 lhs, int rhs) { return new bool2(lhs.x != rhs, lhs.y != rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator !=(int lhs, int2 rhs) { return new bool2(lhs != rhs.x, lhs != rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(int2 rhs) { return x == rhs.x && y == rhs.y; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is int2 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("int2({0}, {1})", x, y);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("int2({0}, {1})", x.ToString(format, formatProvider), y.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 int2(int x, int y) { return new int2(x, y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 int2(int2 xy) { return new int2(xy); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int2 int2(int v) { return new int2(v); }

        // Needed by int2.GetHashCode; same constants as the real math.hash(int2).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static uint hash(int2 v)
        {
            unchecked
            {
                return (uint)v.x * 0x83B58237u + (uint)v.y * 0x833E3E29u + 0xA9D919BFu;
            }
        }
    }
}
