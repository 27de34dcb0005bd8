// Mirrors: UnityCsReference 2022.3 Runtime/Export/Geometry/Bounds.cs (centre and extents, constructor from centre and
// size, center, size, extents, min, max, equality).
// Written for the .NET stand-in; only the members the package uses.
using System;
using System.Globalization;

namespace UnityEngine
{
    /// <summary>An axis-aligned box: centre and half size.</summary>
    public partial struct Bounds : IEquatable<Bounds>, IFormattable
    {
        Vector3 m_Center;
        Vector3 m_Extents;

        public Bounds(Vector3 center, Vector3 size)
        {
            m_Center = center;
            m_Extents = size * 0.5F;
        }

        public Vector3 center { get => m_Center; set => m_Center = value; }
        public Vector3 size { get => m_Extents * 2.0F; set => m_Extents = value * 0.5F; }
        public Vector3 extents { get => m_Extents; set => m_Extents = value; }
        public Vector3 min => m_Center - m_Extents;
        public Vector3 max => m_Center + m_Extents;

        public override int GetHashCode() => m_Center.GetHashCode() ^ (m_Extents.GetHashCode() << 2);
        public override bool Equals(object other) => other is Bounds b && Equals(b);
        public bool Equals(Bounds other) => m_Center.Equals(other.m_Center) && m_Extents.Equals(other.m_Extents);
        public static bool operator ==(Bounds lhs, Bounds rhs) => lhs.center == rhs.center && lhs.extents == rhs.extents;
        public static bool operator !=(Bounds lhs, Bounds rhs) => !(lhs == rhs);

        public override string ToString() => ToString(null, null);
        public string ToString(string format) => ToString(format, null);

        public string ToString(string format, IFormatProvider formatProvider)
        {
            if (string.IsNullOrEmpty(format)) format = "F2";
            if (formatProvider == null) formatProvider = CultureInfo.InvariantCulture.NumberFormat;
            return string.Format("Center: {0}, Extents: {1}", m_Center.ToString(format, formatProvider),
                m_Extents.ToString(format, formatProvider));
        }
    }
}
