// Mirrors: UnityCsReference 2022.3 Runtime/Export/Math/Vector2.cs (fields, constructor, equality, formatting).
// Written for the .NET stand-in; only the members the package uses.
using System;
using System.Globalization;

namespace UnityEngine
{
    /// <summary>A 2D vector of floats.</summary>
    public struct Vector2 : IEquatable<Vector2>, IFormattable
    {
        public const float kEpsilon = 0.00001F;

        public float x;
        public float y;

        public Vector2(float x, float y) { this.x = x; this.y = y; }

        public override int GetHashCode() => x.GetHashCode() ^ (y.GetHashCode() << 2);
        public override bool Equals(object other) => other is Vector2 v && Equals(v);
        public bool Equals(Vector2 other) => x == other.x && y == other.y;

        /// <summary>Approximate equality, as Unity's: squared distance below kEpsilon^2 (false with NaN).</summary>
        public static bool operator ==(Vector2 lhs, Vector2 rhs)
        {
            float dx = lhs.x - rhs.x, dy = lhs.y - rhs.y;
            return dx * dx + dy * dy < kEpsilon * kEpsilon;
        }

        public static bool operator !=(Vector2 lhs, Vector2 rhs) => !(lhs == rhs);

        public override string ToString() => ToString(null, null);
        public string ToString(string format) => ToString(format, null);

        public string ToString(string format, IFormatProvider formatProvider)
        {
            if (string.IsNullOrEmpty(format)) format = "F2";
            if (formatProvider == null) formatProvider = CultureInfo.InvariantCulture.NumberFormat;
            return string.Format("({0}, {1})", x.ToString(format, formatProvider), y.ToString(format, formatProvider));
        }
    }
}
