using NUnit.Framework;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.StandIns.Mathematics
{
    // Each expectation follows the real definition in src/Unity.Mathematics/math.cs.
    public class MathFunctionTests
    {
        [Test]
        public void MinMax_PreferXWhenYIsNaN()
        {
            // min(x, y) = IsNaN(y) || x < y ? x : y
            Assert.That(math.min(1.0f, float.NaN), Is.EqualTo(1.0f));
            Assert.That(float.IsNaN(math.min(float.NaN, 1.0f)), Is.False);
            Assert.That(math.max(1.0f, float.NaN), Is.EqualTo(1.0f));
            Assert.That(math.min(new float3(1, 5, 3), new float3(2, 4, 3)).Equals(new float3(1, 4, 3)), Is.True);
            Assert.That(math.max(new float2(1, 5), new float2(2, 4)).Equals(new float2(2, 5)), Is.True);
        }

        [Test]
        public void Clamp_And_Saturate()
        {
            Assert.That(math.clamp(5.0f, 0.0f, 2.0f), Is.EqualTo(2.0f));
            Assert.That(math.clamp(-5.0f, 0.0f, 2.0f), Is.EqualTo(0.0f));
            Assert.That(math.saturate(new float3(-1.0f, 0.5f, 2.0f)).Equals(new float3(0.0f, 0.5f, 1.0f)), Is.True);
            Assert.That(math.saturate(1.5f), Is.EqualTo(1.0f));
        }

        [Test]
        public void Abs_ClearsTheSignBit()
        {
            Assert.That(math.asuint(math.abs(-0.0f)), Is.EqualTo(0u));
            Assert.That(math.abs(new float3(-1, 2, -3)).Equals(new float3(1, 2, 3)), Is.True);
        }

        [Test]
        public void Sign()
        {
            Assert.That(math.sign(-3.0f), Is.EqualTo(-1.0f));
            Assert.That(math.sign(0.0f), Is.EqualTo(0.0f));
            Assert.That(math.sign(new float3(2, 0, -2)).Equals(new float3(1, 0, -1)), Is.True);
        }

        [Test]
        public void Lerp_IsStartPlusTTimesDifference()
        {
            // 2 + 0.3f * (10 - 2) = 4.4000001f (0x408CCCCD).
            Assert.That(math.asuint(math.lerp(2.0f, 10.0f, 0.3f)), Is.EqualTo(0x408CCCCDu));
            float3 l = math.lerp(new float3(0.0f), new float3(2.0f, 4.0f, -8.0f), 0.25f);
            Assert.That(l.Equals(new float3(0.5f, 1.0f, -2.0f)), Is.True);
            Assert.That(math.unlerp(2.0f, 10.0f, 4.0f), Is.EqualTo(0.25f));
        }

        [Test]
        public void Select_PicksTrueValueWhenTestHolds()
        {
            Assert.That(math.select(1.0f, 2.0f, true), Is.EqualTo(2.0f));
            Assert.That(math.select(new float3(1.0f), new float3(2.0f), false).Equals(new float3(1.0f)), Is.True);
            float3 s = math.select(new float3(1.0f), new float3(2.0f), new bool3(true, false, true));
            Assert.That(s.Equals(new float3(2.0f, 1.0f, 2.0f)), Is.True);
        }

        [Test]
        public void Rounding()
        {
            Assert.That(math.floor(-1.5f), Is.EqualTo(-2.0f));
            Assert.That(math.ceil(-1.5f), Is.EqualTo(-1.0f));
            // System.Math.Round: halves to even.
            Assert.That(math.round(2.5f), Is.EqualTo(2.0f));
            Assert.That(math.round(3.5f), Is.EqualTo(4.0f));
            Assert.That(math.frac(-1.25f), Is.EqualTo(0.75f));
            Assert.That(math.frac(new float3(1.5f, -0.25f, 2.0f)).Equals(new float3(0.5f, 0.75f, 0.0f)), Is.True);
        }

        [Test]
        public void Reductions()
        {
            var v = new float3(3.0f, -1.0f, 2.0f);
            Assert.That(math.cmin(v), Is.EqualTo(-1.0f));
            Assert.That(math.cmax(v), Is.EqualTo(3.0f));
            Assert.That(math.csum(v), Is.EqualTo(4.0f));
            Assert.That(math.csum(new float4(1, 2, 3, 4)), Is.EqualTo(10.0f));
            Assert.That(math.any(new bool3(false, false, true)), Is.True);
            Assert.That(math.all(new bool3(true, false, true)), Is.False);
        }

        [Test]
        public void Geometry()
        {
            var a = new float3(1.0f, 2.0f, 3.0f);
            var b = new float3(4.0f, 6.0f, 3.0f);
            Assert.That(math.dot(a, b), Is.EqualTo(25.0f));
            Assert.That(math.distance(a, b), Is.EqualTo(5.0f));
            Assert.That(math.distancesq(a, b), Is.EqualTo(25.0f));
            Assert.That(math.length(new float2(3.0f, 4.0f)), Is.EqualTo(5.0f));
            Assert.That(math.lengthsq(a), Is.EqualTo(14.0f));
            float3 c = math.cross(new float3(1, 0, 0), new float3(0, 1, 0));
            Assert.That(c.Equals(new float3(0, 0, 1)), Is.True);
            float3 d = math.cross(a, b);
            Assert.That(d.Equals(new float3(2 * 3 - 3 * 6, 3 * 4 - 1 * 3, 1 * 6 - 2 * 4)), Is.True);
        }

        [Test]
        public void Classification()
        {
            Assert.That(math.isfinite(1.0f), Is.True);
            Assert.That(math.isfinite(float.PositiveInfinity), Is.False);
            Assert.That(math.isfinite(float.NaN), Is.False);
            Assert.That(math.isfinite(new float3(1.0f, float.NegativeInfinity, 0.0f)).Equals(new bool3(true, false, true)), Is.True);
            Assert.That(math.isnan(float.NaN), Is.True);
            Assert.That(math.isnan(float.PositiveInfinity), Is.False);
            Assert.That(math.isnan(new float3(float.NaN, 0.0f, 1.0f)).Equals(new bool3(true, false, false)), Is.True);
        }

        [Test]
        public void BitCasts_RoundTrip()
        {
            Assert.That(math.asuint(1.0f), Is.EqualTo(0x3F800000u));
            Assert.That(math.asint(-2.0f), Is.EqualTo(unchecked((int)0xC0000000u)));
            Assert.That(math.asfloat(0x40490FDBu), Is.EqualTo(math.PI));
            uint3 u = math.asuint(new float3(1.0f, -0.0f, 2.0f));
            Assert.That(u.Equals(new uint3(0x3F800000u, 0x80000000u, 0x40000000u)), Is.True);
            Assert.That(math.asfloat(u).Equals(new float3(1.0f, 0.0f, 2.0f)), Is.True);
        }

        [Test]
        public void PowersAndTranscendentals_AreDoublePrecisionRoundedToFloat()
        {
            Assert.That(math.sin(0.5f), Is.EqualTo((float)System.Math.Sin(0.5f)));
            Assert.That(math.cos(0.5f), Is.EqualTo((float)System.Math.Cos(0.5f)));
            float s, c;
            math.sincos(1.25f, out s, out c);
            Assert.That(s, Is.EqualTo(math.sin(1.25f)));
            Assert.That(c, Is.EqualTo(math.cos(1.25f)));
            Assert.That(math.acos(1.0f), Is.EqualTo(0.0f));
            Assert.That(math.atan2(1.0f, 1.0f), Is.EqualTo(math.PI / 4.0f).Within(1e-7f));
            Assert.That(math.exp(0.0f), Is.EqualTo(1.0f));
            Assert.That(math.pow(2.0f, 10.0f), Is.EqualTo(1024.0f));
            Assert.That(math.log(1.0f), Is.EqualTo(0.0f));
            Assert.That(math.log2(8.0f), Is.EqualTo(3.0f));
            Assert.That(math.square(3.0f), Is.EqualTo(9.0f));
            Assert.That(math.mad(2.0f, 3.0f, 4.0f), Is.EqualTo(10.0f));
            Assert.That(math.sqrt(new float3(4, 9, 16)).Equals(new float3(2, 3, 4)), Is.True);
        }

        [Test]
        public void Ceilpow2()
        {
            Assert.That(math.ceilpow2(1), Is.EqualTo(1));
            Assert.That(math.ceilpow2(3), Is.EqualTo(4));
            Assert.That(math.ceilpow2(17), Is.EqualTo(32));
            Assert.That(math.ceilpow2(1024), Is.EqualTo(1024));
            Assert.That(math.ceilpow2(1025), Is.EqualTo(2048));
            // (0 - 1) smeared is -1, plus one is 0, as in the real one.
            Assert.That(math.ceilpow2(0), Is.EqualTo(0));
        }
    }
}
