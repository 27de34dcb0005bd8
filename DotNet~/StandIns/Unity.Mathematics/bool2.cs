// Mirrors Unity.Mathematics src/Unity.Mathematics/bool2.gen.cs (members used by the package only).
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 2 component vector of bools (stand-in for Unity.Mathematics.bool2).</summary>
    [Serializable]
    public partial struct bool2 : IEquatable<bool2>
    {
        public bool x;
        public bool y;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool2(bool x, bool y)
        {
            this.x = x;
            this.y = y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool2(bool2 xy)
        {
            x = xy.x;
            y = xy.y;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool2(bool v)
        {
            x = v;
            y = v;
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator ==(bool2 lhs, bool2 rhs) { return new bool2(lhs.x == rhs.x, lhs.y == rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator ==(bool2 lhs, bool rhs) { return new bool2(lhs.x == rhs, lhs.y == rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator ==(bool lhs, bool2 rhs) { return new bool2(lhs == rhs.x, lhs == rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator !=(bool2 lhs, bool2 rhs) { return new bool2(lhs.x != rhs.x, lhs.y != rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator !=(bool2 lhs, bool rhs) { return new bool2(lhs.x != rhs, lhs.y != rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator !=(bool lhs, bool2 rhs) { return new bool2(lhs != rhs.x, lhs != rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator !(bool2 val) { return new bool2(!val.x, !val.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator &(bool2 lhs, bool2 rhs) { return new bool2(lhs.x & rhs.x, lhs.y & rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator &(bool2 lhs, bool rhs) { return new bool2(lhs.x & rhs, lhs.y & rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator &(bool lhs, bool2 rhs) { return new bool2(lhs & rhs.x, lhs & rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator |(bool2 lhs, bool2 rhs) { return new bool2(lhs.x | rhs.x, lhs.y | rhs.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator |(bool2 lhs, bool rhs) { return new bool2(lhs.x | rhs, lhs.y | rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool2 operator |(bool lhs, bool2 rhs) { return new bool2(lhs | rhs.x, lhs | rhs.y); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(bool2 rhs) { return x == rhs.x && y == rhs.y; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is bool2 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("bool2({0}, {1})", x, y);
        }
    }

    public static partial class math
    {
        // Needed by bool2.GetHashCode; same constants as the real math.hash(bool2).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static uint hash(bool2 v)
        {
            unchecked
            {
                return (v.x ? 0xFAAF07DDu : 0x90A285BBu) + (v.y ? 0x625C45BDu : 0x5D19E1D5u);
            }
        }
    }
}
