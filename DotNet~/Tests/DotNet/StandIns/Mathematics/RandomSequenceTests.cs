using NUnit.Framework;
using Unity.Mathematics;
using Random = Unity.Mathematics.Random;

namespace RealtimeDestruction.Tests.StandIns.Mathematics
{
    // Expected values are those of the real Unity.Mathematics.Random (src/Unity.Mathematics/random.cs),
    // derived by hand from its definition, not from this stand-in:
    //   NextState(): t = state; state ^= state << 13; state ^= state >> 17; state ^= state << 5; return t;
    //   Random(seed): state = seed; NextState();          (so the first draw returns xorshift(seed))
    //   NextUInt()  = NextState() - 1
    //   NextFloat() = asfloat(0x3f800000 | (NextState() >> 9)) - 1.0f   (exact: Sterbenz subtraction)
    //   NextInt(min, max) = (int)(NextState() * (ulong)(uint)(max - min) >> 32) + min
    //   CreateFromIndex(i) = new Random(WangHash(i + 62)), WangHash(n):
    //       n = (n ^ 61) ^ (n >> 16); n *= 9; n ^= n >> 4; n *= 0x27d4eb2d; n ^= n >> 15;
    // Stepping by hand for seed 1: 1 ^ (1 << 13) = 0x2001; 0x2001 >> 17 = 0; 0x2001 ^ (0x2001 << 5) = 0x42021.
    // The remaining values were stepped with the same arithmetic in Python (32-bit masks, float32 via struct):
    //   s = 1
    //   def step(s): s ^= (s << 13) & M; s ^= s >> 17; s ^= (s << 5) & M; return s
    public class RandomSequenceTests
    {
        [Test]
        public void Constructor_AdvancesTheSeedOnce()
        {
            var r = new Random(1u);
            Assert.That(r.state, Is.EqualTo(0x00042021u));
        }

        [Test]
        public void NextUInt_Seed1_MatchesTheRealSequence()
        {
            var r = new Random(1u);
            uint[] expected = { 0x00042020u, 0x04080600u, 0x9DCCA8C4u, 0x1255994Eu, 0x8EF917D0u, 0x2C6F5BCFu };
            for (int i = 0; i < expected.Length; i++)
                Assert.That(r.NextUInt(), Is.EqualTo(expected[i]), "draw " + i);
        }

        [Test]
        public void NextFloat_Seed12345_MatchesTheRealBitPatterns()
        {
            var r = new Random(12345u);
            uint[] expected = { 0x3F46E574u, 0x3ECA5410u, 0x3F27E08Eu, 0x3EE91C80u };
            for (int i = 0; i < expected.Length; i++)
                Assert.That(math.asuint(r.NextFloat()), Is.EqualTo(expected[i]), "draw " + i);
        }

        [Test]
        public void NextFloatRange_Seed12345_IsNextFloatTimesSpanPlusMin()
        {
            // f * (7.25f - -2.5f) + -2.5f, each operation rounded to float.
            var r = new Random(12345u);
            uint[] expected = { 0x40A267A5u, 0x3FAD2CE8u, 0x4079335Au };
            for (int i = 0; i < expected.Length; i++)
                Assert.That(math.asuint(r.NextFloat(-2.5f, 7.25f)), Is.EqualTo(expected[i]), "draw " + i);
        }

        [Test]
        public void NextFloat3_Seed7_DrawsXThenYThenZ()
        {
            var r = new Random(7u);
            float3 v = r.NextFloat3();
            Assert.That(math.asuint(v.x), Is.EqualTo(0x39E70000u));
            Assert.That(math.asuint(v.y), Is.EqualTo(0x3DE04C90u));
            Assert.That(math.asuint(v.z), Is.EqualTo(0x3F6765C0u));
        }

        [Test]
        public void NextFloat2_Seed7_IsTheFirstTwoDrawsOfNextFloat3()
        {
            var r = new Random(7u);
            float2 v = r.NextFloat2();
            Assert.That(math.asuint(v.x), Is.EqualTo(0x39E70000u));
            Assert.That(math.asuint(v.y), Is.EqualTo(0x3DE04C90u));
        }

        [Test]
        public void NextFloat3Range_Seed7_MatchesTheRealBitPatterns()
        {
            var r = new Random(7u);
            float3 v = r.NextFloat3(new float3(-1.0f, 0.0f, 10.0f), new float3(1.0f, 0.5f, 20.0f));
            Assert.That(math.asuint(v.x), Is.EqualTo(0xBF7FC640u));
            Assert.That(math.asuint(v.y), Is.EqualTo(0x3D604C90u));
            Assert.That(math.asuint(v.z), Is.EqualTo(0x41984FCCu));
        }

        [Test]
        public void NextInt_Seed42_MatchesTheRealSequence()
        {
            var r = new Random(42u);
            int[] expected = { -10, 3, -8, 6, 7, -4, 7, 1 };
            for (int i = 0; i < expected.Length; i++)
                Assert.That(r.NextInt(-10, 10), Is.EqualTo(expected[i]), "draw " + i);
        }

        [Test]
        public void NextInt_FullIntRange_WrapsAsTheReal()
        {
            var r = new Random(42u);
            int[] expected = { -2136128217, 688534699, -1670926590 };
            for (int i = 0; i < expected.Length; i++)
                Assert.That(r.NextInt(int.MinValue, int.MaxValue), Is.EqualTo(expected[i]), "draw " + i);
        }

        [Test]
        public void NextFloat3Direction_Seed7_ZIsFirstDrawTimesTwoMinusOne()
        {
            // z = rnd.x * 2 - 1 involves no transcendental function, so it is bit-exact everywhere.
            var r = new Random(7u);
            float3 d = r.NextFloat3Direction();
            Assert.That(math.asuint(d.z), Is.EqualTo(0xBF7FC640u));
        }

        [Test]
        public void CreateFromIndex_MatchesWangHashOfIndexPlus62()
        {
            // index 0: WangHash(62) = 0x0B9FF5AD; the constructor advances it to 0x506FC838.
            var r0 = Random.CreateFromIndex(0u);
            Assert.That(r0.state, Is.EqualTo(0x506FC838u));
            Assert.That(r0.NextUInt(), Is.EqualTo(0x506FC837u));
            Assert.That(r0.NextUInt(), Is.EqualTo(0x847B0D0Bu));

            var r1 = Random.CreateFromIndex(1u);
            Assert.That(r1.state, Is.EqualTo(0x89D4C097u));
            Assert.That(r1.NextUInt(), Is.EqualTo(0x89D4C096u));

            var r1000 = Random.CreateFromIndex(1000u);
            Assert.That(r1000.state, Is.EqualTo(0x7F729AFCu));
            Assert.That(r1000.NextUInt(), Is.EqualTo(0x7F729AFBu));
            Assert.That(r1000.NextUInt(), Is.EqualTo(0xA98C91A9u));
        }

        [Test]
        public void CreateFromIndex_EqualsConstructorWithWangHashSeed()
        {
            var a = Random.CreateFromIndex(0u);
            var b = new Random(0x0B9FF5ADu);
            Assert.That(a.state, Is.EqualTo(b.state));
        }

        [Test]
        public void InitState_DefaultSeed_MatchesTheReal()
        {
            var r = new Random(1u);
            r.InitState();
            Assert.That(r.state, Is.EqualTo(0xD12310CDu));
            Assert.That(r.NextUInt(), Is.EqualTo(0xD12310CCu));
        }

        [Test]
        public void InitState_GivesTheSameStreamAsTheConstructor()
        {
            var a = new Random(99u);
            var b = new Random(1u);
            b.InitState(99u);
            for (int i = 0; i < 5; i++)
                Assert.That(b.NextUInt(), Is.EqualTo(a.NextUInt()), "draw " + i);
        }

        [Test]
        public void SameSeed_SameSequence()
        {
            var a = new Random(2024u);
            var b = new Random(2024u);
            for (int i = 0; i < 100; i++)
                Assert.That(math.asuint(b.NextFloat()), Is.EqualTo(math.asuint(a.NextFloat())), "draw " + i);
        }
    }
}
