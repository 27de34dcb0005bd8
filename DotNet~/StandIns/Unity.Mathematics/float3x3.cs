// Mirrors Unity.Mathematics src/Unity.Mathematics/float3x3.gen.cs and the float3x3 overloads of
// src/Unity.Mathematics/matrix.gen.cs (mul) (members used by the package only).
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 3x3 matrix of floats stored as three column vectors (stand-in for Unity.Mathematics.float3x3).</summary>
    [Serializable]
    public partial struct float3x3 : IEquatable<float3x3>, IFormattable
    {
        public float3 c0;
        public float3 c1;
        public float3 c2;

        /// <summary>float3x3 identity transform.</summary>
        public static readonly float3x3 identity = new float3x3(1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f);

        /// <summary>float3x3 zero value.</summary>
        public static readonly float3x3 zero;

        /// <summary>Constructs a matrix from three column vectors.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float3x3(float3 c0, float3 c1, float3 c2)
        {
            this.c0 = c0;
            this.c1 = c1;
            this.c2 = c2;
        }

        /// <summary>Constructs a matrix from 9 values given in row-major order (mRC = row R, column C).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float3x3(float m00, float m01, float m02,
                        float m10, float m11, float m12,
                        float m20, float m21, float m22)
        {
            c0 = new float3(m00, m10, m20);
            c1 = new float3(m01, m11, m21);
            c2 = new float3(m02, m12, m22);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 operator *(float3x3 lhs, float3x3 rhs) { return new float3x3(lhs.c0 * rhs.c0, lhs.c1 * rhs.c1, lhs.c2 * rhs.c2); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 operator *(float3x3 lhs, float rhs) { return new float3x3(lhs.c0 * rhs, lhs.c1 * rhs, lhs.c2 * rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 operator *(float lhs, float3x3 rhs) { return new float3x3(lhs * rhs.c0, lhs * rhs.c1, lhs * rhs.c2); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 operator +(float3x3 lhs, float3x3 rhs) { return new float3x3(lhs.c0 + rhs.c0, lhs.c1 + rhs.c1, lhs.c2 + rhs.c2); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 operator +(float3x3 lhs, float rhs) { return new float3x3(lhs.c0 + rhs, lhs.c1 + rhs, lhs.c2 + rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 operator +(float lhs, float3x3 rhs) { return new float3x3(lhs + rhs.c0, lhs + rhs.c1, lhs + rhs.c2); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 operator -(float3x3 lhs, float3x3 rhs) { return new float3x3(lhs.c0 - rhs.c0, lhs.c1 - rhs.c1, lhs.c2 - rhs.c2); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 operator -(float3x3 lhs, float rhs) { return new float3x3(lhs.c0 - rhs, lhs.c1 - rhs, lhs.c2 - rhs); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 operator -(float lhs, float3x3 rhs) { return new float3x3(lhs - rhs.c0, lhs - rhs.c1, lhs - rhs.c2); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(float3x3 rhs) { return c0.Equals(rhs.c0) && c1.Equals(rhs.c1) && c2.Equals(rhs.c2); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is float3x3 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        // Printed row by row, as the real one.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("float3x3({0}f, {1}f, {2}f,  {3}f, {4}f, {5}f,  {6}f, {7}f, {8}f)",
                c0.x, c1.x, c2.x, c0.y, c1.y, c2.y, c0.z, c1.z, c2.z);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("float3x3({0}f, {1}f, {2}f,  {3}f, {4}f, {5}f,  {6}f, {7}f, {8}f)",
                c0.x.ToString(format, formatProvider), c1.x.ToString(format, formatProvider), c2.x.ToString(format, formatProvider),
                c0.y.ToString(format, formatProvider), c1.y.ToString(format, formatProvider), c2.y.ToString(format, formatProvider),
                c0.z.ToString(format, formatProvider), c1.z.ToString(format, formatProvider), c2.z.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 float3x3(float3 c0, float3 c1, float3 c2) { return new float3x3(c0, c1, c2); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 float3x3(float m00, float m01, float m02,
                                        float m10, float m11, float m12,
                                        float m20, float m21, float m22)
        {
            return new float3x3(m00, m01, m02, m10, m11, m12, m20, m21, m22);
        }

        /// <summary>Matrix times column vector: a.c0 * b.x + a.c1 * b.y + a.c2 * b.z.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 mul(float3x3 a, float3 b)
        {
            return a.c0 * b.x + a.c1 * b.y + a.c2 * b.z;
        }

        /// <summary>Matrix product a * b; column j is mul(a, b.cj).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 mul(float3x3 a, float3x3 b)
        {
            return new float3x3(mul(a, b.c0), mul(a, b.c1), mul(a, b.c2));
        }

        /// <summary>Transpose: the columns of the result are the rows of v.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 transpose(float3x3 v)
        {
            return new float3x3(new float3(v.c0.x, v.c1.x, v.c2.x),
                                new float3(v.c0.y, v.c1.y, v.c2.y),
                                new float3(v.c0.z, v.c1.z, v.c2.z));
        }

        /// <summary>Determinant by cofactor expansion along the first row, in the real evaluation order.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float determinant(float3x3 m)
        {
            float3 a = m.c0;
            float3 b = m.c1;
            float3 c = m.c2;
            float minor0 = b.y * c.z - b.z * c.y;
            float minor1 = a.y * c.z - a.z * c.y;
            float minor2 = a.y * b.z - a.z * b.y;
            return a.x * minor0 - b.x * minor1 + c.x * minor2;
        }

        // Needed by float3x3.GetHashCode; same constants as the real math.hash(float3x3).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static uint hash(float3x3 v)
        {
            unchecked
            {
                return hash_dot(asuint(v.c0), 0x713BD06Fu, 0x753AD6ADu, 0xD19764C7u)
                     + hash_dot(asuint(v.c1), 0xB5D0BF63u, 0xF9102C5Fu, 0x9881FB9Fu)
                     + hash_dot(asuint(v.c2), 0x56A1530Du, 0x804B722Du, 0x738E50E5u)
                     + 0x4FC93C25u;
            }
        }
    }
}
