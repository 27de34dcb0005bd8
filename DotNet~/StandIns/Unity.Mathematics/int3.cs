// Mirrors Unity.Mathematics src/Unity.Mathematics/int3.gen.cs (members used by the package only).
// GetHashCode is math.hash(this) with the real constants; ToString formats as the real one.
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 3 component vector of ints (stand-in for Unity.Mathematics.int3).</summary>
    [Serializable]
    public partial struct int3 : IEquatable<int3>, IFormattable
    {
        public int x;
        public int y;
        public int z;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public int3(int x, int y, int z)
        {
            this.x = x;
            this.y = y;
            this.z = z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public int3(int x, int2 yz)
        {
            this.x = x;
            y = yz.x;
            z = yz.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public int3(int2 xy, int z)
        {
            x = xy.x;
            y = xy.y;
            this.z = z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public int3(int3 xyz)
        {
            x = xyz.x;
            y = xyz.y;
            z = xyz.z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public int3(int v)
        {
            x = v;
            y = v;
            z = v;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 operator *(int3 lhs, int3 rhs) { return new int3(lhs.x * rhs.x, lhs.y * rhs.y, lhs.z * rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 operator *(int3 lhs, int rhs) { return new int3(lhs.x * rhs, lhs.y * rhs, lhs.z * rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 operator *(int lhs, int3 rhs) { return new int3(lhs * rhs.x, lhs * rhs.y, lhs * rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 operator +(int3 lhs, int3 rhs) { return new int3(lhs.x + rhs.x, lhs.y + rhs.y, lhs.z + rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 operator +(int3 lhs, int rhs) { return new int3(lhs.x + rhs, lhs.y + rhs, lhs.z + rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 operator +(int lhs, int3 rhs) { return new int3(lhs + rhs.x, lhs + rhs.y, lhs + rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 operator -(int3 lhs, int3 rhs) { return new int3(lhs.x - rhs.x, lhs.y - rhs.y, lhs.z - rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 operator -(int3 lhs, int rhs) { return new int3(lhs.x - rhs, lhs.y - rhs, lhs.z - rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 operator -(int lhs, int3 rhs) { return new int3(lhs - rhs.x, lhs - rhs.y, lhs - rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator ==(int3 lhs, int3 rhs) { return new bool3(lhs.x == rhs.x, lhs.y == rhs.y, lhs.z == rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator ==(int3 lhs, int rhs) { return new bool3(lhs.x == rhs, lhs.y == rhs, lhs.z == rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator ==(int lhs, int3 rhs) { return new bool3(lhs == rhs.x, lhs == rhs.y, lhs == rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator !=(int3 lhs, int3 rhs) { return new bool3(lhs.x != rhs.x, lhs.y != rhs.y, lhs.z != rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator !=(int3 lhs, int rhs) { return new bool3(lhs.x != rhs, lhs.y != rhs, lhs.z != rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator !=(int lhs, int3 rhs) { return new bool3(lhs != rhs.x, lhs != rhs.y, lhs != rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(int3 rhs) { return x == rhs.x && y == rhs.y && z == rhs.z; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is int3 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("int3({0}, {1}, {2})", x, y, z);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("int3({0}, {1}, {2})", x.ToString(format, formatProvider), y.ToString(format, formatProvider), z.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 int3(int x, int y, int z) { return new int3(x, y, z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 int3(int x, int2 yz) { return new int3(x, yz); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 int3(int2 xy, int z) { return new int3(xy, z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 int3(int3 xyz) { return new int3(xyz); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int3 int3(int v) { return new int3(v); }

        // Needed by int3.GetHashCode; same constants as the real math.hash(int3).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static uint hash(int3 v)
        {
            unchecked
            {
                return (uint)v.x * 0x4C7F6DD1u + (uint)v.y * 0x4822A3E9u + (uint)v.z * 0xAAC3C25Du + 0xD21D0945u;
            }
        }
    }
}
