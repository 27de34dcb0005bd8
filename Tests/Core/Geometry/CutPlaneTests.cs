// CutPlane's contract: the positive side is where the normal points, validity per component, normalisation keeps the
// plane, equality compares normal and distance.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    public class CutPlaneTests
    {
        [Test]
        public void FromPointNormal_PassesThroughThePoint_PositiveSideAlongTheNormal()
        {
            var plane = CutPlane.FromPointNormal(new float3(1f, 2f, 3f), new float3(0f, 2f, 0f));
            Assert.That(plane.Distance, Is.EqualTo(4f));
            Assert.That(plane.SignedDistance(new float3(1f, 2f, 3f)), Is.EqualTo(0f));
            Assert.That(plane.SignedDistance(new float3(-5f, 3f, 9f)), Is.EqualTo(2f), "in units of |Normal|");
            Assert.That(plane.SignedDistance(new float3(0f, 1f, 0f)), Is.EqualTo(-2f));
        }

        [Test]
        public void Normalized_HasAUnitNormal_AndTheSameSignedDistances()
        {
            var plane = new CutPlane(new float3(0f, 3f, 4f), 10f);
            CutPlane unit = plane.Normalized();
            Assert.That(math.length(unit.Normal), Is.EqualTo(1f).Within(1e-6f));
            Assert.That(unit.Normal, Is.EqualTo(new float3(0f, 0.6f, 0.8f)));
            Assert.That(unit.Distance, Is.EqualTo(2f).Within(1e-6f));
            var p = new float3(7f, 5f, -1f);
            Assert.That(unit.SignedDistance(p), Is.EqualTo(plane.SignedDistance(p) / 5f).Within(1e-5f));
        }

        [Test]
        public void IsValid_NeedsAFiniteNonZeroNormal_AndAFiniteDistance([Values(0, 1, 2)] int axis)
        {
            float3 normal = new float3(0.5f);
            Assert.That(new CutPlane(normal, 1f).IsValid, Is.True);
            float3 unitAxis = float3.zero;
            unitAxis[axis] = 1e-3f;
            Assert.That(new CutPlane(unitAxis, -7f).IsValid, Is.True, "one small non-zero component is enough");
            Assert.That(new CutPlane(float3.zero, 1f).IsValid, Is.False, "zero normal");
            Assert.That(new CutPlane(normal, float.NaN).IsValid, Is.False, "NaN distance");
            Assert.That(new CutPlane(normal, float.PositiveInfinity).IsValid, Is.False, "infinite distance");
            float3 nan = normal;
            nan[axis] = float.NaN;
            Assert.That(new CutPlane(nan, 1f).IsValid, Is.False, "NaN normal component");
            float3 infinite = normal;
            infinite[axis] = float.NegativeInfinity;
            Assert.That(new CutPlane(infinite, 1f).IsValid, Is.False, "infinite normal component");
        }

        [Test]
        public void Equality_ComparesNormalAndDistance()
        {
            var plane = new CutPlane(new float3(1f, 0f, 0f), 2f);
            Assert.That(plane.Equals(new CutPlane(new float3(1f, 0f, 0f), 2f)), Is.True);
            Assert.That(plane.Equals((object)new CutPlane(new float3(1f, 0f, 0f), 2f)), Is.True);
            Assert.That(plane.GetHashCode(), Is.EqualTo(new CutPlane(new float3(1f, 0f, 0f), 2f).GetHashCode()));
            Assert.That(plane.Equals(new CutPlane(new float3(1f, 0f, 0f), 3f)), Is.False);
            Assert.That(plane.Equals(new CutPlane(new float3(0f, 1f, 0f), 2f)), Is.False);
            Assert.That(plane.Equals((object)2f), Is.False);
        }
    }
}
