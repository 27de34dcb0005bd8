using NUnit.Framework;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.StandIns.Mathematics
{
    public class MatrixTests
    {
        private const float Tol = 1e-5f;

        private static void AssertClose(float3 actual, float3 expected, float tol)
        {
            Assert.That(actual.x, Is.EqualTo(expected.x).Within(tol));
            Assert.That(actual.y, Is.EqualTo(expected.y).Within(tol));
            Assert.That(actual.z, Is.EqualTo(expected.z).Within(tol));
        }

        private static void AssertClose(float4x4 actual, float4x4 expected, float tol)
        {
            for (int c = 0; c < 4; c++)
            {
                float4 a = c == 0 ? actual.c0 : c == 1 ? actual.c1 : c == 2 ? actual.c2 : actual.c3;
                float4 e = c == 0 ? expected.c0 : c == 1 ? expected.c1 : c == 2 ? expected.c2 : expected.c3;
                for (int r = 0; r < 4; r++)
                    Assert.That(a[r], Is.EqualTo(e[r]).Within(tol), "column " + c + " row " + r);
            }
        }

        [Test]
        public void Float3x3_ScalarConstructorIsRowMajor()
        {
            var m = new float3x3(1, 2, 3,
                                 4, 5, 6,
                                 7, 8, 9);
            Assert.That(m.c0.Equals(new float3(1, 4, 7)), Is.True);
            Assert.That(m.c1.Equals(new float3(2, 5, 8)), Is.True);
            Assert.That(m.c2.Equals(new float3(3, 6, 9)), Is.True);
            Assert.That(math.float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9).Equals(m), Is.True);
        }

        [Test]
        public void Float3x3_IdentityZeroAndOperators()
        {
            Assert.That(float3x3.identity.Equals(new float3x3(new float3(1, 0, 0), new float3(0, 1, 0), new float3(0, 0, 1))), Is.True);
            Assert.That(float3x3.zero.Equals(new float3x3(float3.zero, float3.zero, float3.zero)), Is.True);
            var m = new float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9);
            Assert.That((m + m).Equals(m * 2.0f), Is.True);
            Assert.That((m - m).Equals(float3x3.zero), Is.True);
            // Operator * is component-wise, not the matrix product.
            Assert.That((m * float3x3.identity).Equals(new float3x3(1, 0, 0, 0, 5, 0, 0, 0, 9)), Is.True);
            Assert.That((1.0f + m).c0.Equals(new float3(2, 5, 8)), Is.True);
        }

        [Test]
        public void Float3x3_MulTransposeDeterminant()
        {
            var m = new float3x3(2, 0, 1,
                                 1, 3, 0,
                                 0, 1, 4);
            Assert.That(math.mul(m, new float3(1, 1, 1)).Equals(new float3(3, 4, 5)), Is.True);
            Assert.That(math.mul(m, float3x3.identity).Equals(m), Is.True);
            Assert.That(math.mul(float3x3.identity, m).Equals(m), Is.True);
            float3x3 t = math.transpose(m);
            Assert.That(t.Equals(new float3x3(2, 1, 0, 0, 3, 1, 1, 0, 4)), Is.True);
            // 2*(12-0) - 0*(4-0) + 1*(1-0) = 25
            Assert.That(math.determinant(m), Is.EqualTo(25.0f));
            float3x3 mm = math.mul(m, t);
            Assert.That(mm.c0.Equals(new float3(5, 2, 4)), Is.True);
        }

        [Test]
        public void Float4x4_TranslateScaleAndTransform()
        {
            float4x4 t = float4x4.Translate(new float3(1, 2, 3));
            Assert.That(math.transform(t, new float3(1, 1, 1)).Equals(new float3(2, 3, 4)), Is.True);
            Assert.That(math.rotate(t, new float3(1, 1, 1)).Equals(new float3(1, 1, 1)), Is.True);
            float4x4 s = float4x4.Scale(new float3(2, 3, 4));
            Assert.That(math.transform(s, new float3(1, 1, 1)).Equals(new float3(2, 3, 4)), Is.True);
            Assert.That(math.mul(t, new float4(0, 0, 0, 1)).Equals(new float4(1, 2, 3, 1)), Is.True);
            Assert.That(math.mul(float4x4.identity, t).Equals(t), Is.True);
        }

        [Test]
        public void Float4x4_TRS_EqualsTranslateTimesRotateTimesScale()
        {
            var pos = new float3(1.5f, -2.0f, 0.25f);
            quaternion rot = quaternion.Euler(new float3(0.3f, 1.2f, -0.7f));
            var scale = new float3(2.0f, 0.5f, 3.0f);
            float4x4 trs = float4x4.TRS(pos, rot, scale);

            var p = new float3(0.4f, -1.0f, 2.0f);
            float3 expected = math.rotate(rot, p * scale) + pos;
            AssertClose(math.transform(trs, p), expected, Tol);
            AssertClose(math.rotate(trs, p), math.rotate(rot, p * scale), Tol);
            Assert.That(trs.c3.Equals(new float4(pos, 1.0f)), Is.True);

            float4x4 composed = math.mul(float4x4.Translate(pos), math.mul(float4x4.TRS(float3.zero, rot, new float3(1.0f)), float4x4.Scale(scale)));
            AssertClose(trs, composed, Tol);
        }

        [Test]
        public void Float4x4_TRS_IdentityRotationIsExact()
        {
            float4x4 trs = float4x4.TRS(new float3(1, 2, 3), quaternion.identity, new float3(4, 5, 6));
            Assert.That(trs.c0.Equals(new float4(4, 0, 0, 0)), Is.True);
            Assert.That(trs.c1.Equals(new float4(0, 5, 0, 0)), Is.True);
            Assert.That(trs.c2.Equals(new float4(0, 0, 6, 0)), Is.True);
            Assert.That(trs.c3.Equals(new float4(1, 2, 3, 1)), Is.True);
        }

        [Test]
        public void Float4x4_Inverse_RoundTrips()
        {
            float4x4 trs = float4x4.TRS(new float3(3, -1, 2), quaternion.AxisAngle(math.normalize(new float3(1, 1, 0)), 0.8f), new float3(1.5f, 2.0f, 0.5f));
            float4x4 inv = math.inverse(trs);
            AssertClose(math.mul(trs, inv), float4x4.identity, Tol);
            AssertClose(math.mul(inv, trs), float4x4.identity, Tol);
            var p = new float3(-0.5f, 4.0f, 1.0f);
            AssertClose(math.transform(inv, math.transform(trs, p)), p, 1e-4f);
        }

        [Test]
        public void Float4x4_Inverse_OfGeneralMatrix()
        {
            // A non-affine matrix with a known inverse: columns given directly.
            var m = new float4x4(new float4(2, 0, 0, 1), new float4(0, 1, 0, 0), new float4(0, 0, 4, 0), new float4(0, 3, 0, 1));
            float4x4 inv = math.inverse(m);
            AssertClose(math.mul(m, inv), float4x4.identity, Tol);
            Assert.That(math.inverse(float4x4.identity).Equals(float4x4.identity), Is.True);
            float4x4 s = math.inverse(float4x4.Scale(new float3(2, 4, 8)));
            Assert.That(s.c0.x, Is.EqualTo(0.5f));
            Assert.That(s.c1.y, Is.EqualTo(0.25f));
            Assert.That(s.c2.z, Is.EqualTo(0.125f));
        }

        [Test]
        public void Float4x4_InverseOfTranslate_IsNegatedTranslation()
        {
            float4x4 inv = math.inverse(float4x4.Translate(new float3(1, 2, 3)));
            Assert.That(inv.c3.Equals(new float4(-1, -2, -3, 1)), Is.True);
        }

        [Test]
        public void ToString_IsRowMajor()
        {
            var m = new float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9);
            Assert.That(m.ToString(), Is.EqualTo("float3x3(1f, 2f, 3f,  4f, 5f, 6f,  7f, 8f, 9f)"));
        }
    }
}
