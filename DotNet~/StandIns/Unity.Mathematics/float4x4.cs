// Mirrors Unity.Mathematics src/Unity.Mathematics/float4x4.gen.cs (struct, rotate, transform, inverse),
// src/Unity.Mathematics/matrix.cs (float4x4.TRS / Translate / Scale and the quaternion-to-float3x3
// conversion TRS uses) and the float4x4 overloads of src/Unity.Mathematics/matrix.gen.cs (mul)
// (members used by the package only).
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>A 4x4 matrix of floats stored as four column vectors (stand-in for Unity.Mathematics.float4x4).</summary>
    [Serializable]
    public partial struct float4x4 : IEquatable<float4x4>, IFormattable
    {
        public float4 c0;
        public float4 c1;
        public float4 c2;
        public float4 c3;

        /// <summary>float4x4 identity transform.</summary>
        public static readonly float4x4 identity = new float4x4(
            new float4(1.0f, 0.0f, 0.0f, 0.0f),
            new float4(0.0f, 1.0f, 0.0f, 0.0f),
            new float4(0.0f, 0.0f, 1.0f, 0.0f),
            new float4(0.0f, 0.0f, 0.0f, 1.0f));

        /// <summary>Constructs a matrix from four column vectors.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public float4x4(float4 c0, float4 c1, float4 c2, float4 c3)
        {
            this.c0 = c0;
            this.c1 = c1;
            this.c2 = c2;
            this.c3 = c3;
        }

        /// <summary>Translation, then rotation, then scale composed as T * R * S (columns of R scaled by scale).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4x4 TRS(float3 translation, quaternion rotation, float3 scale)
        {
            float3 r0, r1, r2;
            RotationColumns(rotation, out r0, out r1, out r2);
            return new float4x4(new float4(r0 * scale.x, 0.0f),
                                new float4(r1 * scale.y, 0.0f),
                                new float4(r2 * scale.z, 0.0f),
                                new float4(translation, 1.0f));
        }

        /// <summary>Translation matrix: identity with vector in the last column.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4x4 Translate(float3 vector)
        {
            return new float4x4(new float4(1.0f, 0.0f, 0.0f, 0.0f),
                                new float4(0.0f, 1.0f, 0.0f, 0.0f),
                                new float4(0.0f, 0.0f, 1.0f, 0.0f),
                                new float4(vector.x, vector.y, vector.z, 1.0f));
        }

        /// <summary>Non-uniform scale matrix diag(scales.x, scales.y, scales.z, 1).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4x4 Scale(float3 scales)
        {
            return new float4x4(new float4(scales.x, 0.0f, 0.0f, 0.0f),
                                new float4(0.0f, scales.y, 0.0f, 0.0f),
                                new float4(0.0f, 0.0f, scales.z, 0.0f),
                                new float4(0.0f, 0.0f, 0.0f, 1.0f));
        }

        // The real float3x3(quaternion) conversion (matrix.cs): with v = q.value and v2 = v + v,
        //   c0 = v2.y * (-v.y,  v.x, -v.w) - v2.z * ( v.z, -v.w, -v.x) + (1, 0, 0)
        //   c1 = v2.z * (-v.w, -v.z,  v.y) - v2.x * (-v.y,  v.x, -v.w) + (0, 1, 0)
        //   c2 = v2.x * ( v.z, -v.w, -v.x) - v2.y * (-v.w, -v.z,  v.y) + (0, 0, 1)
        // (the real one flips signs by xor of the sign bit, which is exactly float negation).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static void RotationColumns(quaternion q, out float3 r0, out float3 r1, out float3 r2)
        {
            float4 v = q.value;
            float4 v2 = v + v;
            float3 yxw = new float3(-v.y, v.x, -v.w);
            float3 zwx = new float3(v.z, -v.w, -v.x);
            float3 wzy = new float3(-v.w, -v.z, v.y);
            r0 = v2.y * yxw - v2.z * zwx + new float3(1.0f, 0.0f, 0.0f);
            r1 = v2.z * wzy - v2.x * yxw + new float3(0.0f, 1.0f, 0.0f);
            r2 = v2.x * zwx - v2.y * wzy + new float3(0.0f, 0.0f, 1.0f);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Equals(float4x4 rhs) { return c0.Equals(rhs.c0) && c1.Equals(rhs.c1) && c2.Equals(rhs.c2) && c3.Equals(rhs.c3); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override bool Equals(object o) { return o is float4x4 other && Equals(other); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override int GetHashCode() { return (int)math.hash(this); }

        // Printed row by row, as the real one.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public override string ToString()
        {
            return string.Format("float4x4({0}f, {1}f, {2}f, {3}f,  {4}f, {5}f, {6}f, {7}f,  {8}f, {9}f, {10}f, {11}f,  {12}f, {13}f, {14}f, {15}f)",
                c0.x, c1.x, c2.x, c3.x, c0.y, c1.y, c2.y, c3.y, c0.z, c1.z, c2.z, c3.z, c0.w, c1.w, c2.w, c3.w);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public string ToString(string format, IFormatProvider formatProvider)
        {
            return string.Format("float4x4({0}f, {1}f, {2}f, {3}f,  {4}f, {5}f, {6}f, {7}f,  {8}f, {9}f, {10}f, {11}f,  {12}f, {13}f, {14}f, {15}f)",
                c0.x.ToString(format, formatProvider), c1.x.ToString(format, formatProvider), c2.x.ToString(format, formatProvider), c3.x.ToString(format, formatProvider),
                c0.y.ToString(format, formatProvider), c1.y.ToString(format, formatProvider), c2.y.ToString(format, formatProvider), c3.y.ToString(format, formatProvider),
                c0.z.ToString(format, formatProvider), c1.z.ToString(format, formatProvider), c2.z.ToString(format, formatProvider), c3.z.ToString(format, formatProvider),
                c0.w.ToString(format, formatProvider), c1.w.ToString(format, formatProvider), c2.w.ToString(format, formatProvider), c3.w.ToString(format, formatProvider));
        }
    }

    public static partial class math
    {
        /// <summary>Matrix times column vector: a.c0 * b.x + a.c1 * b.y + a.c2 * b.z + a.c3 * b.w.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 mul(float4x4 a, float4 b)
        {
            return a.c0 * b.x + a.c1 * b.y + a.c2 * b.z + a.c3 * b.w;
        }

        /// <summary>Matrix product a * b; column j is mul(a, b.cj).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4x4 mul(float4x4 a, float4x4 b)
        {
            return new float4x4(mul(a, b.c0), mul(a, b.c1), mul(a, b.c2), mul(a, b.c3));
        }

        /// <summary>Applies the upper 3x3 of a to direction b (no translation).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 rotate(float4x4 a, float3 b)
        {
            return (a.c0 * b.x + a.c1 * b.y + a.c2 * b.z).xyz;
        }

        /// <summary>Applies a to point b (w = 1).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 transform(float4x4 a, float3 b)
        {
            return (a.c0 * b.x + a.c1 * b.y + a.c2 * b.z + a.c3).xyz;
        }

        /// <summary>
        /// General 4x4 inverse. Evaluates the same cofactor products, in the same order and with the same
        /// pairing of terms, as the real SIMD-style implementation so that results are bit-identical.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4x4 inverse(float4x4 m)
        {
            // Component selectors for Pick: 0..3 = x..w of the first argument, 4..7 = x..w of the second.
            const int AX = 0, AY = 1, AZ = 2, AW = 3, BX = 4, BY = 5, BZ = 6, BW = 7;

            float4 c0 = m.c0;
            float4 c1 = m.c1;
            float4 c2 = m.c2;
            float4 c3 = m.c3;

            // Rows of m gathered in pairs. Names list the (row, column) entries held, r<i><col>.
            float4 yy_xx_01 = Pick(c1, c0, AX, AY, BX, BY);   // r0y r1y r0x r1x
            float4 zz_ww_01 = Pick(c2, c3, AX, AY, BX, BY);   // r0z r1z r0w r1w
            float4 yy_xx_23 = Pick(c1, c0, AZ, AW, BZ, BW);   // r2y r3y r2x r3x
            float4 zz_ww_23 = Pick(c2, c3, AZ, AW, BZ, BW);   // r2z r3z r2w r3w
            float4 yy_xx_12 = Pick(c1, c0, AY, AZ, BY, BZ);   // r1y r2y r1x r2x
            float4 zz_ww_12 = Pick(c2, c3, AY, AZ, BY, BZ);   // r1z r2z r1w r2w
            float4 yy_xx_30 = Pick(c1, c0, AW, AX, BW, BX);   // r3y r0y r3x r0x
            float4 zz_ww_30 = Pick(c2, c3, AW, AX, BW, BX);   // r3z r0z r3w r0w

            float4 row0_wzyx = Pick(zz_ww_01, yy_xx_01, AZ, AX, BX, BZ);
            float4 row1_wzyx = Pick(zz_ww_01, yy_xx_01, AW, AY, BY, BW);
            float4 row2_wzyx = Pick(zz_ww_23, yy_xx_23, AZ, AX, BX, BZ);
            float4 row3_wzyx = Pick(zz_ww_23, yy_xx_23, AW, AY, BY, BW);
            float4 row0_xyzw = Pick(yy_xx_01, zz_ww_01, AZ, AX, BX, BZ);

            // 2x2 minors of pairs of rows (the zw halves are the negated xy halves).
            float4 minors_12_23 = yy_xx_12 * zz_ww_23 - zz_ww_12 * yy_xx_23;
            float4 minors_02_13 = yy_xx_01 * zz_ww_23 - zz_ww_01 * yy_xx_23;
            float4 minors_30_01 = zz_ww_30 * yy_xx_01 - yy_xx_30 * zz_ww_01;

            float4 m12 = Pick(minors_12_23, minors_12_23, AX, AZ, BZ, BX);
            float4 m23 = Pick(minors_12_23, minors_12_23, AY, AW, BW, BY);
            float4 m02 = Pick(minors_02_13, minors_02_13, AX, AZ, BZ, BX);
            float4 m13 = Pick(minors_02_13, minors_02_13, AY, AW, BW, BY);

            float4 cof0 = row3_wzyx * m12 - row2_wzyx * m13 + row1_wzyx * m23;

            // Determinant as a horizontal sum; the z/w sign flip comes for free from the pairing.
            float4 det = row0_xyzw * cof0;
            det = det + Pick(det, det, AY, AX, BW, BZ);
            det = det - Pick(det, det, AZ, AZ, BX, BX);
            float4 invDet = new float4(1.0f) / det;

            float4 m30 = Pick(minors_30_01, minors_30_01, AX, AZ, BZ, BX);
            float4 m01 = Pick(minors_30_01, minors_30_01, AY, AW, BW, BY);

            float4 cof1 = row2_wzyx * m30 - row0_wzyx * m23 - row3_wzyx * m02;
            float4 cof2 = row0_wzyx * m13 - row1_wzyx * m30 - row3_wzyx * m01;
            float4 cof3 = row1_wzyx * m02 - row0_wzyx * m12 + row2_wzyx * m01;

            return new float4x4(cof0 * invDet, cof1 * invDet, cof2 * invDet, cof3 * invDet);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static float4 Pick(float4 a, float4 b, int i0, int i1, int i2, int i3)
        {
            return new float4(PickOne(a, b, i0), PickOne(a, b, i1), PickOne(a, b, i2), PickOne(a, b, i3));
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static float PickOne(float4 a, float4 b, int i)
        {
            return i < 4 ? a[i] : b[i - 4];
        }

        // Needed by float4x4.GetHashCode; same constants as the real math.hash(float4x4).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static uint hash(float4x4 v)
        {
            unchecked
            {
                return hash_dot4(v.c0, 0xC4B1493Fu, 0xBA0966D3u, 0xAFBEE253u, 0x5B419C01u)
                     + hash_dot4(v.c1, 0x515D90F5u, 0xEC9F68F3u, 0xF9EA92D5u, 0xC2FAFCB9u)
                     + hash_dot4(v.c2, 0x616E9CA1u, 0xC5C5394Bu, 0xCAE78587u, 0x7A1541C9u)
                     + hash_dot4(v.c3, 0xF83BD927u, 0x6A243BCBu, 0x509B84C9u, 0x91D13847u)
                     + 0x52F7230Fu;
            }
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static uint hash_dot4(float4 v, uint a, uint b, uint c, uint d)
        {
            unchecked { return asuint(v.x) * a + asuint(v.y) * b + asuint(v.z) * c + asuint(v.w) * d; }
        }
    }
}
