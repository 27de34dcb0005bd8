// Mirrors Unity.Mathematics src/Unity.Mathematics/int2.gen.cs (members used by the package only).
// GetHashCode is math.hash(this) with the real constants; ToString formats as the real one.
using System;

namespace Unity.Mathematics
{
    /// <summary>A 2 component vector of ints (stand-in for Unity.Mathematics.int2).</summary>
    [Serializable]
    public partial struct int2 : IEquatable<int2>, IFormattable
    {
        public int x;
        public int y;

        public int2(int x, int y)
        {
            this.x = x;
            this.y = y;
        }

        public int2(int2 xy)
        {
            x = xy.x;
            y = xy.y;
        }

        public int2(int v)
        {
            x = v;
            y = v;
        }

        public static int2 operator *(int2 lhs, int2 rhs) { return new int2(lhs.x * rhs.x, lhs.y * rhs.y); }
        public static int2 operator *(int2 lhs, int rhs) { return new int2(lhs.x * rhs, lhs.y * rhs); }
        public static int2 operator *(int lhs, int2 rhs) { return new int2(lhs * rhs.x, lhs * rhs.y); }

        public static int2 operator +(int2 lhs, int2 rhs) { return new int2(lhs.x + rhs.x, lhs.y + rhs.y); }
        public static int2 operator +(int2 lhs, int rhs) { return new int2(lhs.x + rhs, lhs.y + rhs); }
        public static int2 operator +(int lhs, int2 rhs) { return new int2(lhs + rhs.x, lhs + rhs.y); }

        public static int2 operator -(int2 lhs, int2 rhs) { return new int2(lhs.x - rhs.x, lhs.y - rhs.y); }
        public static int2 operator -(int2 lhs, int rhs) { return new int2(lhs.x - rhs, lhs.y - rhs); }
        public static int2 operator -(int lhs, int2 rhs) { return new int2(lhs - rhs.x, lhs - rhs.y); }

        public static bool2 operator ==(int2 lhs, int2 rhs) { return new bool2(lhs.x == rhs.x, lhs.y == rhs.y); }
        public static bool2 operator ==(int2 lhs, int rhs) { return new bool2(lhs.x == rhs, lhs.y == rhs); }
        public static bool2 operator ==(int lhs, int2 rhs) { return new bool2(lhs == rhs.x, lhs == rhs.y); }

        public static bool2 operator !=(int2 lhs, int2 rhs) { return new bool2(lhs.x != rhs.x, lhs.y != rhs.y); }
        public static bool2 operator !=(int2 lhs, int rhs) { return new bool2(lhs.x != rhs, lhs.y != rhs); }
        public static bool2 operator !=(int lhs, int2 rhs) { return new bool2(lhs != rhs.x, lhs != rhs.y); }

        public bool Equals(int2 rhs) { return x == rhs.x && y == rhs.y; }

        public override bool Equals(object o) { return o is int2 other && Equals(other); }

        public override int GetHashCode() { return (int)math.hash(this); }

        public override string ToString()
        {
            return string.Format("int2({0}, {1})", x, y);
        }

        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("int2({0}, {1})", x.ToString(format, formatProvider), y.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        public static int2 int2(int x, int y) { return new int2(x, y); }
        public static int2 int2(int2 xy) { return new int2(xy); }
        public static int2 int2(int v) { return new int2(v); }

        // Needed by int2.GetHashCode; same constants as the real math.hash(int2).
        internal static uint hash(int2 v)
        {
            unchecked
            {
                return (uint)v.x * 0x83B58237u + (uint)v.y * 0x833E3E29u + 0xA9D919BFu;
            }
        }
    }
}
