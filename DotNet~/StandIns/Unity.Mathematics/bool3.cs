// Mirrors Unity.Mathematics src/Unity.Mathematics/bool3.gen.cs (members used by the package only).
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 3 component vector of bools (stand-in for Unity.Mathematics.bool3).</summary>
    [Serializable]
    public partial struct bool3 : IEquatable<bool3>
    {
        public bool x;
        public bool y;
        public bool z;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool3(bool x, bool y, bool z)
        {
            this.x = x;
            this.y = y;
            this.z = z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool3(bool x, bool2 yz)
        {
            this.x = x;
            y = yz.x;
            z = yz.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool3(bool2 xy, bool z)
        {
            x = xy.x;
            y = xy.y;
            this.z = z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool3(bool3 xyz)
        {
            x = xyz.x;
            y = xyz.y;
            z = xyz.z;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool3(bool v)
        {
            x = v;
            y = v;
            z = v;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator ==(bool3 lhs, bool3 rhs) { return new bool3(lhs.x == rhs.x, lhs.y == rhs.y, lhs.z == rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator ==(bool3 lhs, bool rhs) { return new bool3(lhs.x == rhs, lhs.y == rhs, lhs.z == rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator ==(bool lhs, bool3 rhs) { return new bool3(lhs == rhs.x, lhs == rhs.y, lhs == rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator !=(bool3 lhs, bool3 rhs) { return new bool3(lhs.x != rhs.x, lhs.y != rhs.y, lhs.z != rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator !=(bool3 lhs, bool rhs) { return new bool3(lhs.x != rhs, lhs.y != rhs, lhs.z != rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator !=(bool lhs, bool3 rhs) { return new bool3(lhs != rhs.x, lhs != rhs.y, lhs != rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator !(bool3 val) { return new bool3(!val.x, !val.y, !val.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator &(bool3 lhs, bool3 rhs) { return new bool3(lhs.x & rhs.x, lhs.y & rhs.y, lhs.z & rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator &(bool3 lhs, bool rhs) { return new bool3(lhs.x & rhs, lhs.y & rhs, lhs.z & rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator &(bool lhs, bool3 rhs) { return new bool3(lhs & rhs.x, lhs & rhs.y, lhs & rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator |(bool3 lhs, bool3 rhs) { return new bool3(lhs.x | rhs.x, lhs.y | rhs.y, lhs.z | rhs.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator |(bool3 lhs, bool rhs) { return new bool3(lhs.x | rhs, lhs.y | rhs, lhs.z | rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 operator |(bool lhs, bool3 rhs) { return new bool3(lhs | rhs.x, lhs | rhs.y, lhs | rhs.z); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(bool3 rhs) { return x == rhs.x && y == rhs.y && z == rhs.z; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is bool3 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("bool3({0}, {1}, {2})", x, y, z);
        }
    }

    public static partial class math
    {
        // Needed by bool3.GetHashCode; same constants as the real math.hash(bool3).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static uint hash(bool3 v)
        {
            unchecked
            {
                return (v.x ? 0xAF816615u : 0xA1E92D39u) + (v.y ? 0x9AF8D62Du : 0x4583C801u) + (v.z ? 0xE3600729u : 0x9536A0F5u);
            }
        }
    }
}
