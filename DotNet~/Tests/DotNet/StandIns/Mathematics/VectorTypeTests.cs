using System;
using System.Globalization;
using NUnit.Framework;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.StandIns.Mathematics
{
    public class VectorTypeTests
    {
        [Test]
        public void Constructors_FillComponents()
        {
            var a = new float3(new float2(1.0f, 2.0f), 3.0f);
            var b = new float3(1.0f, new float2(2.0f, 3.0f));
            Assert.That(a.Equals(new float3(1.0f, 2.0f, 3.0f)), Is.True);
            Assert.That(b.Equals(a), Is.True);
            Assert.That(new float3(5.0f).Equals(new float3(5.0f, 5.0f, 5.0f)), Is.True);
            var c = new float4(a, 4.0f);
            Assert.That(c.w, Is.EqualTo(4.0f));
            Assert.That(c.xyz.Equals(a), Is.True);
            Assert.That(new float4(new float2(1, 2), new float2(3, 4)).Equals(new float4(1, 2, 3, 4)), Is.True);
            Assert.That(math.float3(1, 2, 3).Equals(a), Is.True);
            Assert.That(new int3(new int2(1, 2), 3).Equals(new int3(1, 2, 3)), Is.True);
            Assert.That(math.uint3(7u).Equals(new uint3(7u, 7u, 7u)), Is.True);
        }

        [Test]
        public void ImplicitFromScalar_Broadcasts()
        {
            float3 v = 2.5f;
            Assert.That(v.Equals(new float3(2.5f, 2.5f, 2.5f)), Is.True);
            float2 w = -1.0f;
            Assert.That(w.y, Is.EqualTo(-1.0f));
        }

        [Test]
        public void Arithmetic_IsComponentWise()
        {
            var a = new float3(1.0f, 2.0f, 3.0f);
            var b = new float3(4.0f, 5.0f, 6.0f);
            Assert.That((a + b).Equals(new float3(5.0f, 7.0f, 9.0f)), Is.True);
            Assert.That((b - a).Equals(new float3(3.0f)), Is.True);
            Assert.That((a * b).Equals(new float3(4.0f, 10.0f, 18.0f)), Is.True);
            Assert.That((b / a).Equals(new float3(4.0f, 2.5f, 2.0f)), Is.True);
            Assert.That((2.0f * a).Equals(new float3(2.0f, 4.0f, 6.0f)), Is.True);
            Assert.That((a / 2.0f).Equals(new float3(0.5f, 1.0f, 1.5f)), Is.True);
            Assert.That((1.0f - a).Equals(new float3(0.0f, -1.0f, -2.0f)), Is.True);
            Assert.That((-a).Equals(new float3(-1.0f, -2.0f, -3.0f)), Is.True);
            Assert.That((new int3(1, 2, 3) * 2 - new int3(1)).Equals(new int3(1, 3, 5)), Is.True);
            Assert.That((new uint3(1u, 2u, 3u) ^ 1u).Equals(new uint3(0u, 3u, 2u)), Is.True);
        }

        [Test]
        public void Comparisons_ReturnBoolVectors()
        {
            var a = new float3(1.0f, 5.0f, 3.0f);
            var b = new float3(2.0f, 5.0f, 1.0f);
            bool3 lt = a < b;
            Assert.That(lt.Equals(new bool3(true, false, false)), Is.True);
            Assert.That((a <= b).Equals(new bool3(true, true, false)), Is.True);
            Assert.That((a == b).Equals(new bool3(false, true, false)), Is.True);
            Assert.That((a != b).Equals(new bool3(true, false, true)), Is.True);
            Assert.That(math.any(a > b), Is.True);
            Assert.That(math.all(a >= 1.0f), Is.True);
            Assert.That((!(a == b) & (a > 0.0f)).Equals(new bool3(true, false, true)), Is.True);
            Assert.That(((a == b) | (a < b)).Equals(new bool3(true, true, false)), Is.True);
            Assert.That((new int3(1, 2, 3) == new int3(1, 0, 3)).Equals(new bool3(true, false, true)), Is.True);
        }

        [Test]
        public void Swizzles_GetAndSet()
        {
            var v = new float3(1.0f, 2.0f, 3.0f);
            Assert.That(v.zx.Equals(new float2(3.0f, 1.0f)), Is.True);
            Assert.That(v.yz.Equals(new float2(2.0f, 3.0f)), Is.True);
            v.xz = new float2(9.0f, 8.0f);
            Assert.That(v.Equals(new float3(9.0f, 2.0f, 8.0f)), Is.True);
            v.zy = new float2(0.0f, 1.0f);
            Assert.That(v.Equals(new float3(9.0f, 1.0f, 0.0f)), Is.True);

            var f = new float4(1.0f, 2.0f, 3.0f, 4.0f);
            f.xyz = new float3(7.0f);
            Assert.That(f.Equals(new float4(7.0f, 7.0f, 7.0f, 4.0f)), Is.True);
            Assert.That(f.zw.Equals(new float2(7.0f, 4.0f)), Is.True);

            var g = new float2(1.0f, 2.0f);
            Assert.That(g.yx.Equals(new float2(2.0f, 1.0f)), Is.True);
        }

        [Test]
        public void Indexer_ReadsAndWrites_AndChecksRange()
        {
            var v = new float3(1.0f, 2.0f, 3.0f);
            Assert.That(v[2], Is.EqualTo(3.0f));
            v[1] = 5.0f;
            Assert.That(v.y, Is.EqualTo(5.0f));
            Assert.Throws<ArgumentException>(() => { float unused = v[3]; });
            var w = new float4(1, 2, 3, 4);
            Assert.That(w[3], Is.EqualTo(4.0f));
            Assert.Throws<ArgumentException>(() => { float unused = w[-1]; });
        }

        [Test]
        public void Equals_FollowsFloatEquality()
        {
            Assert.That(new float3(0.0f).Equals(new float3(-0.0f)), Is.True);
            Assert.That(new float3(float.NaN).Equals(new float3(float.NaN)), Is.False);
            Assert.That(new float3(1, 2, 3).Equals((object)new float3(1, 2, 3)), Is.True);
            Assert.That(new float3(1, 2, 3).Equals((object)new float4(1, 2, 3, 0)), Is.False);
        }

        [Test]
        public void ToString_MatchesTheRealFormat()
        {
            Assert.That(new float3(1.0f, 2.0f, 3.0f).ToString(), Is.EqualTo("float3(1f, 2f, 3f)"));
            // Plain ToString() uses the current culture, as the real one; negative numbers are checked invariantly.
            Assert.That(new float2(-1.0f, 0.0f).ToString(null, CultureInfo.InvariantCulture), Is.EqualTo("float2(-1f, 0f)"));
            Assert.That(new float4(1, 2, 3, 4).ToString(), Is.EqualTo("float4(1f, 2f, 3f, 4f)"));
            Assert.That(new float3(0.5f, 1.25f, 2.0f).ToString("F2", CultureInfo.InvariantCulture), Is.EqualTo("float3(0.50f, 1.25f, 2.00f)"));
            Assert.That(new int3(1, 2, 3).ToString(), Is.EqualTo("int3(1, 2, 3)"));
            Assert.That(new int3(1, -2, 3).ToString(null, CultureInfo.InvariantCulture), Is.EqualTo("int3(1, -2, 3)"));
            Assert.That(new uint2(1u, 2u).ToString(), Is.EqualTo("uint2(1, 2)"));
            Assert.That(new bool3(true, false, true).ToString(), Is.EqualTo("bool3(True, False, True)"));
            Assert.That(quaternion.identity.ToString(), Is.EqualTo("quaternion(0f, 0f, 0f, 1f)"));
        }

        [Test]
        public void Zero_IsAllZero()
        {
            Assert.That(float3.zero.Equals(new float3(0.0f)), Is.True);
            Assert.That(float2.zero.Equals(new float2(0.0f)), Is.True);
            Assert.That(float4.zero.Equals(new float4(0.0f)), Is.True);
        }
    }
}
