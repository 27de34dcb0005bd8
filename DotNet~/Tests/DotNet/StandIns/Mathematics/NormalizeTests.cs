using NUnit.Framework;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.StandIns.Mathematics
{
    // Real definitions (src/Unity.Mathematics/math.cs):
    //   sqrt(x)  = (float)System.Math.Sqrt(x)      rsqrt(x) = 1.0f / sqrt(x)
    //   normalize(x) = rsqrt(dot(x, x)) * x
    //   normalizesafe(x, d) = dot(x, x) > FLT_MIN_NORMAL ? x * rsqrt(dot(x, x)) : d
    // Expected bits computed with float32 rounding after every operation (Python struct round trips).
    public class NormalizeTests
    {
        [Test]
        public void Rsqrt_IsOneOverSqrt()
        {
            Assert.That(math.asuint(math.rsqrt(37.0f)), Is.EqualTo(0x3E285835u));
            Assert.That(math.asuint(math.rsqrt(2.0f)), Is.EqualTo(0x3F3504F3u));
            Assert.That(math.asuint(math.sqrt(37.0f)), Is.EqualTo(0x40C2A5FEu));
        }

        [Test]
        public void Normalize_MultipliesByRsqrt_NotDividesByLength()
        {
            // For (1, 0, 6): 6 * rsqrt(37) rounds to 0x3F7C8450, while 6 / sqrt(37) would give 0x3F7C844F.
            float3 n = math.normalize(new float3(1.0f, 0.0f, 6.0f));
            Assert.That(math.asuint(n.x), Is.EqualTo(0x3E285835u));
            Assert.That(math.asuint(n.y), Is.EqualTo(0x00000000u));
            Assert.That(math.asuint(n.z), Is.EqualTo(0x3F7C8450u));
        }

        [Test]
        public void Normalize_345()
        {
            float3 n = math.normalize(new float3(3.0f, 4.0f, 0.0f));
            Assert.That(math.asuint(n.x), Is.EqualTo(0x3F19999Au));
            Assert.That(math.asuint(n.y), Is.EqualTo(0x3F4CCCCDu));
            Assert.That(n.z, Is.EqualTo(0.0f));
        }

        [Test]
        public void Normalize_Float2AndFloat4()
        {
            float2 a = math.normalize(new float2(1.0f, 1.0f));
            Assert.That(math.asuint(a.x), Is.EqualTo(0x3F3504F3u));
            Assert.That(math.asuint(a.y), Is.EqualTo(0x3F3504F3u));
            float4 b = math.normalize(new float4(0.0f, 0.0f, 0.0f, 2.0f));
            Assert.That(b.w, Is.EqualTo(1.0f));
        }

        [Test]
        public void Normalize_Zero_IsNaN()
        {
            float3 n = math.normalize(float3.zero);
            Assert.That(math.all(math.isnan(n)), Is.True);
        }

        [Test]
        public void NormalizeSafe_Zero_ReturnsDefaultOrZero()
        {
            float3 a = math.normalizesafe(float3.zero);
            Assert.That(a.Equals(float3.zero), Is.True);
            float3 b = math.normalizesafe(float3.zero, new float3(0.0f, 1.0f, 0.0f));
            Assert.That(b.Equals(new float3(0.0f, 1.0f, 0.0f)), Is.True);
        }

        [Test]
        public void NormalizeSafe_ThresholdIsFltMinNormalOnTheSquaredLength()
        {
            // 1e-19f squared is 9.99999935e-39 (subnormal), below FLT_MIN_NORMAL = 1.17549435e-38: default.
            float3 below = math.normalizesafe(new float3(1e-19f, 0.0f, 0.0f), new float3(7.0f));
            Assert.That(below.Equals(new float3(7.0f)), Is.True);

            // 1.1e-19f squared is 1.21e-38 > FLT_MIN_NORMAL: normalized, 1.1e-19f * rsqrt(1.21e-38f) = 1.0f exactly.
            float3 above = math.normalizesafe(new float3(1.1e-19f, 0.0f, 0.0f), new float3(7.0f));
            Assert.That(math.asuint(above.x), Is.EqualTo(0x3F800000u));
            Assert.That(above.y, Is.EqualTo(0.0f));

            // 2e-19f: x * rsqrt(x * x) rounds to 0x3F7FFFFF (just under one), as the real one does.
            float3 above2 = math.normalizesafe(new float3(2e-19f, 0.0f, 0.0f));
            Assert.That(math.asuint(above2.x), Is.EqualTo(0x3F7FFFFFu));
        }

        [Test]
        public void NormalizeSafe_OrdinaryVector_EqualsNormalize()
        {
            var v = new float3(1.0f, 0.0f, 6.0f);
            float3 a = math.normalizesafe(v);
            float3 b = math.normalize(v);
            Assert.That(math.asuint(a.z), Is.EqualTo(math.asuint(b.z)));
            Assert.That(math.asuint(a.x), Is.EqualTo(math.asuint(b.x)));
        }

        [Test]
        public void NormalizeSafe_Float2()
        {
            float2 a = math.normalizesafe(new float2(0.0f, 0.0f), new float2(1.0f, 0.0f));
            Assert.That(a.x, Is.EqualTo(1.0f));
            float2 b = math.normalizesafe(new float2(0.0f, -3.0f));
            Assert.That(b.y, Is.EqualTo(-1.0f));
        }

        [Test]
        public void FltMinNormal_IsTheSmallestNormalFloat()
        {
            Assert.That(math.asuint(math.FLT_MIN_NORMAL), Is.EqualTo(0x00800000u));
            Assert.That(math.asuint(math.EPSILON), Is.EqualTo(0x34000000u));
            Assert.That(math.asuint(math.PI), Is.EqualTo(0x40490FDBu));
            Assert.That(float.IsPositiveInfinity(math.INFINITY), Is.True);
        }
    }
}
