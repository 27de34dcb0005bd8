// Mirrors: UnityCsReference 2022.3 Runtime/Export/Geometry/Rect.cs (constructor from x, y, width, height; x, y,
// width, height).
// Written for the .NET stand-in; only the members the package uses.
using System;

namespace UnityEngine
{
    /// <summary>A 2D rectangle: position of its minimum corner and size.</summary>
    public partial struct Rect : IEquatable<Rect>
    {
        float m_XMin;
        float m_YMin;
        float m_Width;
        float m_Height;

        public Rect(float x, float y, float width, float height)
        {
            m_XMin = x;
            m_YMin = y;
            m_Width = width;
            m_Height = height;
        }

        public float x { get => m_XMin; set => m_XMin = value; }
        public float y { get => m_YMin; set => m_YMin = value; }
        public float width { get => m_Width; set => m_Width = value; }
        public float height { get => m_Height; set => m_Height = value; }

        public override int GetHashCode() => x.GetHashCode() ^ (width.GetHashCode() << 2) ^ (y.GetHashCode() >> 2) ^ (height.GetHashCode() >> 1);
        public override bool Equals(object other) => other is Rect r && Equals(r);
        public bool Equals(Rect other) => x.Equals(other.x) && y.Equals(other.y) && width.Equals(other.width) && height.Equals(other.height);
    }
}
