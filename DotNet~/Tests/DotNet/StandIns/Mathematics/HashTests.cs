using NUnit.Framework;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.StandIns.Mathematics
{
    // Real definitions (uint2/uint3/uint4/float3.gen.cs), all arithmetic modulo 2^32:
    //   hash(uint2 v)  = csum(v * uint2(0x4473BBB1, 0xCBA11D5F)) + 0x685835CF
    //   hash(uint3 v)  = csum(v * uint3(0xCD266C89, 0xF1852A33, 0x77E35E77)) + 0x863E3729
    //   hash(uint4 v)  = csum(v * uint4(0xB492BF15, 0xD37220E3, 0x7AA2C2BD, 0xE16BC89D)) + 0x7AA07CD3
    //   hash(float3 v) = csum(asuint(v) * uint3(0x9B13B92D, 0x4ABF0813, 0x86068063)) + 0xD75513F9
    // e.g. hash(uint3(1,2,3)) = 0xCD266C89 + 2*0xF1852A33 + 3*0x77E35E77 + 0x863E3729 mod 2^32 = 0x9E19137D.
    public class HashTests
    {
        [Test]
        public void HashUint2()
        {
            Assert.That(math.hash(new uint2(1u, 2u)), Is.EqualTo(0x440E2C3Eu));
            Assert.That(math.hash(new uint2(0u, 0u)), Is.EqualTo(0x685835CFu));
        }

        [Test]
        public void HashUint3()
        {
            Assert.That(math.hash(new uint3(1u, 2u, 3u)), Is.EqualTo(0x9E19137Du));
            Assert.That(math.hash(new uint3(0u)), Is.EqualTo(0x863E3729u));
        }

        [Test]
        public void HashUint4()
        {
            Assert.That(math.hash(new uint4(1u, 2u, 3u, 4u)), Is.EqualTo(0xCBAEE859u));
        }

        [Test]
        public void HashFloat3_UsesTheBitPatterns()
        {
            // asuint(1, 2, 3) = (0x3F800000, 0x40000000, 0x40400000).
            Assert.That(math.hash(new float3(1.0f, 2.0f, 3.0f)), Is.EqualTo(0x199513F9u));
            Assert.That(math.hash(float3.zero), Is.EqualTo(0xD75513F9u));
            // -0 and +0 compare equal but hash differently, as in the real library.
            Assert.That(math.hash(new float3(-0.0f, 0.0f, 0.0f)), Is.EqualTo(0x575513F9u));
        }

        [Test]
        public void GetHashCode_IsHashCastToInt()
        {
            var v = new float3(1.0f, 2.0f, 3.0f);
            Assert.That(v.GetHashCode(), Is.EqualTo(unchecked((int)0x199513F9u)));
            Assert.That(new uint3(1u, 2u, 3u).GetHashCode(), Is.EqualTo(unchecked((int)0x9E19137Du)));
        }

        [Test]
        public void EqualValues_EqualHashCodes()
        {
            Assert.That(new int3(4, -5, 6).GetHashCode(), Is.EqualTo(new int3(4, -5, 6).GetHashCode()));
            Assert.That(new bool3(true, false, true).GetHashCode(), Is.EqualTo(new bool3(true, false, true).GetHashCode()));
            Assert.That(new float4(1, 2, 3, 4).GetHashCode(), Is.EqualTo(new float4(1, 2, 3, 4).GetHashCode()));
            Assert.That(quaternion.identity.GetHashCode(), Is.EqualTo(new quaternion(0, 0, 0, 1).GetHashCode()));
        }
    }
}
