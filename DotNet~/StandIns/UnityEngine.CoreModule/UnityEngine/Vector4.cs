// Mirrors: UnityCsReference 2022.3 Runtime/Export/Math/Vector4.cs (fields, constructor, equality, formatting).
// Written for the .NET stand-in; only the members the package uses.
using System;
using System.Globalization;

namespace UnityEngine
{
    /// <summary>A 4D vector of floats.</summary>
    public partial struct Vector4 : IEquatable<Vector4>, IFormattable
    {
        public const float kEpsilon = 0.00001F;

        public float x;
        public float y;
        public float z;
        public float w;

        public Vector4(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }

        public override int GetHashCode() => x.GetHashCode() ^ (y.GetHashCode() << 2) ^ (z.GetHashCode() >> 2) ^ (w.GetHashCode() >> 1);
        public override bool Equals(object other) => other is Vector4 v && Equals(v);
        public bool Equals(Vector4 other) => x == other.x && y == other.y && z == other.z && w == other.w;

        /// <summary>Approximate equality, as Unity's: squared distance below kEpsilon^2 (false with NaN).</summary>
        public static bool operator ==(Vector4 lhs, Vector4 rhs)
        {
            float dx = lhs.x - rhs.x, dy = lhs.y - rhs.y, dz = lhs.z - rhs.z, dw = lhs.w - rhs.w;
            return dx * dx + dy * dy + dz * dz + dw * dw < kEpsilon * kEpsilon;
        }

        public static bool operator !=(Vector4 lhs, Vector4 rhs) => !(lhs == rhs);

        public override string ToString() => ToString(null, null);
        public string ToString(string format) => ToString(format, null);

        public string ToString(string format, IFormatProvider formatProvider)
        {
            if (string.IsNullOrEmpty(format)) format = "F2";
            if (formatProvider == null) formatProvider = CultureInfo.InvariantCulture.NumberFormat;
            return string.Format("({0}, {1}, {2}, {3})", x.ToString(format, formatProvider), y.ToString(format, formatProvider),
                z.ToString(format, formatProvider), w.ToString(format, formatProvider));
        }
    }
}
