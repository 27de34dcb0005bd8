// An axis-aligned bounding box in a mesh's local space, as a blittable value.
using System;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// The box of points p with <see cref="Min"/> &lt;= p &lt;= <see cref="Max"/> component-wise, in the units and
    /// space of the points it was built from. <see cref="Empty"/> (Min = +inf, Max = -inf) contains nothing and is the
    /// identity of <see cref="Encapsulate(float3)"/>; a box built from one point has zero size.
    /// </summary>
    [Serializable]
    public struct Aabb : IEquatable<Aabb>
    {
        public float3 Min;
        public float3 Max;

        public Aabb(float3 min, float3 max)
        {
            Min = min;
            Max = max;
        }

        /// <summary>The box that contains nothing: Min = +infinity, Max = -infinity.</summary>
        public static Aabb Empty => new Aabb(new float3(float.PositiveInfinity), new float3(float.NegativeInfinity));

        /// <summary>The box with the given centre and half-size (each component of <paramref name="extents"/> &gt;= 0).</summary>
        public static Aabb FromCenterExtents(float3 center, float3 extents) => new Aabb(center - extents, center + extents);

        /// <summary>True when Min &gt; Max on some axis (the box contains no point). A zero-size box is not empty.</summary>
        public bool IsEmpty => Min.x > Max.x || Min.y > Max.y || Min.z > Max.z;

        /// <summary>Mid-point; meaningless for an empty box.</summary>
        public float3 Center => (Min + Max) * 0.5f;

        /// <summary>Half the size on each axis; meaningless for an empty box.</summary>
        public float3 Extents => (Max - Min) * 0.5f;

        /// <summary>Max - Min; meaningless for an empty box.</summary>
        public float3 Size => Max - Min;

        /// <summary>Grows the box to contain <paramref name="point"/>. A NaN component leaves that axis unchanged.</summary>
        public void Encapsulate(float3 point)
        {
            Min = math.min(Min, point);
            Max = math.max(Max, point);
        }

        /// <summary>Grows the box to contain <paramref name="other"/>; an empty <paramref name="other"/> changes nothing.</summary>
        public void Encapsulate(Aabb other)
        {
            if (other.IsEmpty)
                return;
            Min = math.min(Min, other.Min);
            Max = math.max(Max, other.Max);
        }

        /// <summary>
        /// True when <paramref name="point"/> lies in the box grown by <paramref name="tolerance"/> (same units, &gt;= 0)
        /// on every side, boundary included. An empty box contains nothing.
        /// </summary>
        public bool Contains(float3 point, float tolerance)
        {
            return point.x >= Min.x - tolerance && point.x <= Max.x + tolerance &&
                   point.y >= Min.y - tolerance && point.y <= Max.y + tolerance &&
                   point.z >= Min.z - tolerance && point.z <= Max.z + tolerance;
        }

        /// <summary>True when <paramref name="other"/> lies in this box grown by <paramref name="tolerance"/>.
        /// An empty <paramref name="other"/> is contained by every box.</summary>
        public bool Contains(Aabb other, float tolerance)
        {
            if (other.IsEmpty)
                return true;
            return Contains(other.Min, tolerance) && Contains(other.Max, tolerance);
        }

        public bool Equals(Aabb other) => Min.Equals(other.Min) && Max.Equals(other.Max);
        public override bool Equals(object obj) => obj is Aabb other && Equals(other);
        public override int GetHashCode() => Min.GetHashCode() * 397 ^ Max.GetHashCode();
    }
}
