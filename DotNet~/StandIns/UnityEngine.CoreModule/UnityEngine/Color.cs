// Mirrors: UnityCsReference 2022.3 Runtime/Export/Math/Color.cs (r, g, b, a; constructors; white;
// conversion to and from Vector4; equality through Vector4's approximate ==).
// Written for the .NET stand-in; only the members the package uses.
using System;
using System.Globalization;

namespace UnityEngine
{
    /// <summary>An RGBA colour of floats (sRGB-encoded by convention for colours set in the Inspector).</summary>
    public struct Color : IEquatable<Color>, IFormattable
    {
        public float r;
        public float g;
        public float b;
        public float a;

        public Color(float r, float g, float b, float a) { this.r = r; this.g = g; this.b = b; this.a = a; }
        public Color(float r, float g, float b) { this.r = r; this.g = g; this.b = b; a = 1F; }

        public static Color white => new Color(1F, 1F, 1F, 1F);

        public static implicit operator Vector4(Color c) => new Vector4(c.r, c.g, c.b, c.a);
        public static implicit operator Color(Vector4 v) => new Color(v.x, v.y, v.z, v.w);

        public static bool operator ==(Color lhs, Color rhs) => (Vector4)lhs == (Vector4)rhs;
        public static bool operator !=(Color lhs, Color rhs) => !(lhs == rhs);

        public override int GetHashCode() => ((Vector4)this).GetHashCode();
        public override bool Equals(object other) => other is Color c && Equals(c);
        public bool Equals(Color other) => r.Equals(other.r) && g.Equals(other.g) && b.Equals(other.b) && a.Equals(other.a);

        public override string ToString() => ToString(null, null);
        public string ToString(string format) => ToString(format, null);

        public string ToString(string format, IFormatProvider formatProvider)
        {
            if (string.IsNullOrEmpty(format)) format = "F3";
            if (formatProvider == null) formatProvider = CultureInfo.InvariantCulture.NumberFormat;
            return string.Format("RGBA({0}, {1}, {2}, {3})", r.ToString(format, formatProvider), g.ToString(format, formatProvider),
                b.ToString(format, formatProvider), a.ToString(format, formatProvider));
        }
    }
}
