using NUnit.Framework;
using Unity.Mathematics;
using Random = Unity.Mathematics.Random;

namespace RealtimeDestruction.Tests.StandIns.Mathematics
{
    public class RandomRangeTests
    {
        private const int Draws = 10000;

        [Test]
        public void NextFloat_IsInUnitInterval()
        {
            var r = new Random(3u);
            for (int i = 0; i < Draws; i++)
            {
                float f = r.NextFloat();
                Assert.That(f, Is.GreaterThanOrEqualTo(0.0f));
                Assert.That(f, Is.LessThan(1.0f));
            }
        }

        [Test]
        public void NextFloatRange_IsInsideRange()
        {
            var r = new Random(5u);
            for (int i = 0; i < Draws; i++)
            {
                float f = r.NextFloat(-3.0f, 8.0f);
                Assert.That(f, Is.GreaterThanOrEqualTo(-3.0f));
                Assert.That(f, Is.LessThanOrEqualTo(8.0f));
            }
        }

        [Test]
        public void NextFloat2Range_IsInsideRange()
        {
            var r = new Random(11u);
            var lo = new float2(-1.0f, 2.0f);
            var hi = new float2(1.0f, 4.0f);
            for (int i = 0; i < Draws; i++)
            {
                float2 v = r.NextFloat2(lo, hi);
                Assert.That(v.x, Is.InRange(lo.x, hi.x));
                Assert.That(v.y, Is.InRange(lo.y, hi.y));
            }
        }

        [Test]
        public void NextFloat3Range_IsInsideRange()
        {
            var r = new Random(13u);
            var lo = new float3(-5.0f, 0.0f, 100.0f);
            var hi = new float3(-4.0f, 0.001f, 200.0f);
            for (int i = 0; i < Draws; i++)
            {
                float3 v = r.NextFloat3(lo, hi);
                Assert.That(math.all(v >= lo), Is.True);
                Assert.That(math.all(v <= hi), Is.True);
            }
        }

        [Test]
        public void NextInt_IsInsideHalfOpenRange_AndHitsBothEnds()
        {
            var r = new Random(17u);
            bool sawMin = false, sawMaxMinusOne = false;
            for (int i = 0; i < Draws; i++)
            {
                int n = r.NextInt(-3, 4);
                Assert.That(n, Is.GreaterThanOrEqualTo(-3));
                Assert.That(n, Is.LessThan(4));
                sawMin |= n == -3;
                sawMaxMinusOne |= n == 3;
            }
            Assert.That(sawMin, Is.True);
            Assert.That(sawMaxMinusOne, Is.True);
        }

        [Test]
        public void NextInt_EmptyRange_ReturnsMin()
        {
            var r = new Random(19u);
            Assert.That(r.NextInt(6, 6), Is.EqualTo(6));
        }

        [Test]
        public void NextUInt_NeverReturnsMaxValue()
        {
            // state is never 0, so NextState() - 1 is never uint.MaxValue.
            var r = new Random(23u);
            for (int i = 0; i < Draws; i++)
                Assert.That(r.NextUInt(), Is.Not.EqualTo(uint.MaxValue));
        }

        [Test]
        public void NextFloat3Direction_IsUnitLength()
        {
            var r = new Random(29u);
            for (int i = 0; i < Draws; i++)
            {
                float3 d = r.NextFloat3Direction();
                Assert.That(math.length(d), Is.EqualTo(1.0f).Within(1e-5f));
            }
        }

        [Test]
        public void NextFloat3Direction_CoversBothHemispheres()
        {
            var r = new Random(31u);
            float3 sum = float3.zero;
            for (int i = 0; i < Draws; i++)
                sum += r.NextFloat3Direction();
            // The mean of uniform directions tends to zero (about 1/sqrt(3N) per axis).
            Assert.That(math.length(sum / Draws), Is.LessThan(0.05f));
        }

        [Test]
        public void NextFloat2Direction_IsUnitLength()
        {
            var r = new Random(37u);
            for (int i = 0; i < Draws; i++)
            {
                float2 d = r.NextFloat2Direction();
                Assert.That(math.length(d), Is.EqualTo(1.0f).Within(1e-5f));
            }
        }

        [Test]
        public void NextFloat2Direction_IsCosSinOfTwoPiTimesNextFloat()
        {
            var a = new Random(41u);
            var b = new Random(41u);
            float2 d = a.NextFloat2Direction();
            float angle = b.NextFloat() * math.PI * 2.0f;
            Assert.That(math.asuint(d.x), Is.EqualTo(math.asuint(math.cos(angle))));
            Assert.That(math.asuint(d.y), Is.EqualTo(math.asuint(math.sin(angle))));
        }
    }
}
