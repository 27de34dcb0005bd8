using NUnit.Framework;
using Unity.Mathematics;
using Random = Unity.Mathematics.Random;

namespace RealtimeDestruction.Tests.StandIns.Mathematics
{
    public class QuaternionTests
    {
        private const float Tol = 1e-5f;

        private static void AssertClose(float3 actual, float3 expected, float tol)
        {
            Assert.That(actual.x, Is.EqualTo(expected.x).Within(tol));
            Assert.That(actual.y, Is.EqualTo(expected.y).Within(tol));
            Assert.That(actual.z, Is.EqualTo(expected.z).Within(tol));
        }

        private static void AssertSameRotation(quaternion a, quaternion b, float tol)
        {
            // q and -q are the same rotation.
            float d = math.abs(math.dot(a.value, b.value));
            Assert.That(d, Is.EqualTo(1.0f).Within(tol));
        }

        [Test]
        public void Identity_LeavesVectorsUnchanged()
        {
            var v = new float3(1.0f, -2.0f, 3.5f);
            Assert.That(math.rotate(quaternion.identity, v).Equals(v), Is.True);
            Assert.That(quaternion.identity.value.Equals(new float4(0, 0, 0, 1)), Is.True);
        }

        [Test]
        public void AxisAngle_IsAxisSinHalfAngleCosHalfAngle()
        {
            quaternion q = quaternion.AxisAngle(new float3(0, 0, 1), 1.0f);
            Assert.That(q.value.z, Is.EqualTo(math.sin(0.5f)));
            Assert.That(q.value.w, Is.EqualTo(math.cos(0.5f)));
            Assert.That(q.value.x, Is.EqualTo(0.0f));
        }

        [Test]
        public void AxisAngle_QuarterTurnAboutZ_RotatesXToY()
        {
            quaternion q = quaternion.AxisAngle(new float3(0, 0, 1), math.PI * 0.5f);
            AssertClose(math.rotate(q, new float3(1, 0, 0)), new float3(0, 1, 0), Tol);
            AssertClose(math.mul(q, new float3(0, 1, 0)), new float3(-1, 0, 0), Tol);
        }

        [Test]
        public void Rotate_PreservesLength_AndInverseUndoesIt()
        {
            quaternion q = quaternion.AxisAngle(math.normalize(new float3(1, 2, 3)), 0.7f);
            var v = new float3(-4.0f, 0.5f, 2.0f);
            float3 r = math.rotate(q, v);
            Assert.That(math.length(r), Is.EqualTo(math.length(v)).Within(Tol));
            AssertClose(math.rotate(math.inverse(q), r), v, 1e-5f);
        }

        [Test]
        public void Inverse_IsConjugateOverNormSquared()
        {
            var q = new quaternion(1.0f, 2.0f, 3.0f, 4.0f);
            quaternion inv = math.inverse(q);
            // rcp(30) * (-1, -2, -3, 4)
            float r = 1.0f / 30.0f;
            Assert.That(inv.value.Equals(new float4(-(r * 1.0f), -(r * 2.0f), -(r * 3.0f), r * 4.0f)), Is.True);
            quaternion p = math.mul(q, inv);
            Assert.That(p.value.x, Is.EqualTo(0.0f).Within(Tol));
            Assert.That(p.value.y, Is.EqualTo(0.0f).Within(Tol));
            Assert.That(p.value.z, Is.EqualTo(0.0f).Within(Tol));
            Assert.That(p.value.w, Is.EqualTo(1.0f).Within(Tol));
        }

        [Test]
        public void Mul_ComposesRotations_RightHandFirst()
        {
            quaternion a = quaternion.AxisAngle(new float3(0, 1, 0), 0.9f);
            quaternion b = quaternion.AxisAngle(new float3(1, 0, 0), -0.4f);
            var v = new float3(0.3f, -1.2f, 2.0f);
            AssertClose(math.rotate(math.mul(a, b), v), math.rotate(a, math.rotate(b, v)), Tol);
        }

        [Test]
        public void Mul_HamiltonProductOfBasisQuaternions()
        {
            var i = new quaternion(1, 0, 0, 0);
            var j = new quaternion(0, 1, 0, 0);
            var k = new quaternion(0, 0, 1, 0);
            Assert.That(math.mul(i, j).value.Equals(k.value), Is.True);
            Assert.That(math.mul(j, i).value.Equals(-k.value), Is.True);
            Assert.That(math.mul(i, i).value.Equals(new float4(0, 0, 0, -1)), Is.True);
        }

        [Test]
        public void Euler_DefaultOrderIsZXY()
        {
            // ZXY: rotate about z first, then x, then y: q = Ry * Rx * Rz.
            var angles = new float3(0.3f, -1.1f, 2.0f);
            quaternion e = quaternion.Euler(angles);
            quaternion rx = quaternion.AxisAngle(new float3(1, 0, 0), angles.x);
            quaternion ry = quaternion.AxisAngle(new float3(0, 1, 0), angles.y);
            quaternion rz = quaternion.AxisAngle(new float3(0, 0, 1), angles.z);
            AssertSameRotation(e, math.mul(ry, math.mul(rx, rz)), Tol);
            Assert.That(e.value.Equals(quaternion.Euler(angles, math.RotationOrder.ZXY).value), Is.True);
            Assert.That(e.value.Equals(quaternion.Euler(angles, math.RotationOrder.Default).value), Is.True);
        }

        [Test]
        public void Euler_EachOrderMatchesTheProductOfAxisRotations()
        {
            var angles = new float3(0.7f, 0.2f, -0.5f);
            quaternion rx = quaternion.AxisAngle(new float3(1, 0, 0), angles.x);
            quaternion ry = quaternion.AxisAngle(new float3(0, 1, 0), angles.y);
            quaternion rz = quaternion.AxisAngle(new float3(0, 0, 1), angles.z);
            // Order "ABC" means A is applied first: q = C * B * A.
            AssertSameRotation(quaternion.Euler(angles, math.RotationOrder.XYZ), math.mul(rz, math.mul(ry, rx)), Tol);
            AssertSameRotation(quaternion.Euler(angles, math.RotationOrder.XZY), math.mul(ry, math.mul(rz, rx)), Tol);
            AssertSameRotation(quaternion.Euler(angles, math.RotationOrder.YXZ), math.mul(rz, math.mul(rx, ry)), Tol);
            AssertSameRotation(quaternion.Euler(angles, math.RotationOrder.YZX), math.mul(rx, math.mul(rz, ry)), Tol);
            AssertSameRotation(quaternion.Euler(angles, math.RotationOrder.ZXY), math.mul(ry, math.mul(rx, rz)), Tol);
            AssertSameRotation(quaternion.Euler(angles, math.RotationOrder.ZYX), math.mul(rx, math.mul(ry, rz)), Tol);
        }

        [Test]
        public void LookRotationSafe_MapsZToForwardAndYTowardsUp()
        {
            float3 forward = math.normalize(new float3(1, 0, 1));
            var up = new float3(0, 1, 0);
            quaternion q = quaternion.LookRotationSafe(forward, up);
            AssertClose(math.rotate(q, new float3(0, 0, 1)), forward, Tol);
            AssertClose(math.rotate(q, new float3(0, 1, 0)), up, Tol);
            Assert.That(math.length(q.value), Is.EqualTo(1.0f).Within(Tol));
        }

        [Test]
        public void LookRotationSafe_UnnormalizedInputs_AreNormalized()
        {
            quaternion q = quaternion.LookRotationSafe(new float3(0, 0, -5), new float3(0, 3, 0));
            AssertClose(math.rotate(q, new float3(0, 0, 1)), new float3(0, 0, -1), Tol);
            AssertClose(math.rotate(q, new float3(1, 0, 0)), new float3(-1, 0, 0), Tol);
        }

        [Test]
        public void LookRotationSafe_IdentityForward_IsIdentity()
        {
            quaternion q = quaternion.LookRotationSafe(new float3(0, 0, 1), new float3(0, 1, 0));
            Assert.That(q.value.Equals(new float4(0, 0, 0, 1)), Is.True);
        }

        [Test]
        public void LookRotationSafe_DegenerateInputs_ReturnIdentity()
        {
            // Parallel forward and up, zero forward and non-finite input all fall back to (0, 0, 0, 1).
            var id = new float4(0, 0, 0, 1);
            Assert.That(quaternion.LookRotationSafe(new float3(0, 1, 0), new float3(0, 2, 0)).value.Equals(id), Is.True);
            Assert.That(quaternion.LookRotationSafe(float3.zero, new float3(0, 1, 0)).value.Equals(id), Is.True);
            Assert.That(quaternion.LookRotationSafe(new float3(float.NaN, 0, 1), new float3(0, 1, 0)).value.Equals(id), Is.True);
            Assert.That(quaternion.LookRotationSafe(new float3(1e30f, 0, 0), new float3(0, 1, 0)).value.Equals(id), Is.True);
        }

        [Test]
        public void LookRotationSafe_ManyDirections_RoundTrip()
        {
            var rng = new Random(77u);
            for (int i = 0; i < 200; i++)
            {
                float3 f = rng.NextFloat3Direction();
                float3 u = rng.NextFloat3Direction();
                if (math.length(math.cross(f, u)) < 0.05f)
                    continue;
                quaternion q = quaternion.LookRotationSafe(f, u);
                AssertClose(math.rotate(q, new float3(0, 0, 1)), f, 1e-4f);
                Assert.That(math.dot(math.rotate(q, new float3(0, 1, 0)), u), Is.GreaterThan(0.0f));
            }
        }

        [Test]
        public void Equality()
        {
            Assert.That(new quaternion(new float4(1, 2, 3, 4)).Equals(math.quaternion(1, 2, 3, 4)), Is.True);
            Assert.That(quaternion.identity.Equals((object)new quaternion(0, 0, 0, 1)), Is.True);
        }
    }
}
