// Tests of Aabb's contract: the empty box, emptiness per axis, centre/extents/size, growing, and containment with a
// tolerance (boundary included, on every axis and side).
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Analysis
{
    public class AabbTests
    {
        // A box whose sides are exact binary fractions, so every boundary below is hit exactly.
        static readonly Aabb s_Box = new Aabb(new float3(-1f, 2f, -4f), new float3(3f, 6f, 0.5f));

        static float3 Unit(int axis)
        {
            float3 v = float3.zero;
            v[axis] = 1f;
            return v;
        }

        [Test]
        public void Empty_ContainsNothing_AndIsTheIdentityOfEncapsulate()
        {
            Aabb empty = Aabb.Empty;
            Assert.That(empty.IsEmpty, Is.True);
            Assert.That(empty.Min, Is.EqualTo(new float3(float.PositiveInfinity)));
            Assert.That(empty.Max, Is.EqualTo(new float3(float.NegativeInfinity)));
            Assert.That(empty.Contains(float3.zero, 1e30f), Is.False);

            Aabb grown = Aabb.Empty;
            grown.Encapsulate(new float3(1f, -2f, 3f));
            Assert.That(grown.Min, Is.EqualTo(new float3(1f, -2f, 3f)));
            Assert.That(grown.Max, Is.EqualTo(new float3(1f, -2f, 3f)));
            Assert.That(grown.IsEmpty, Is.False, "a box of one point has zero size and is not empty");

            Aabb box = s_Box;
            box.Encapsulate(Aabb.Empty);
            Assert.That(box, Is.EqualTo(s_Box), "an empty box grows nothing");
        }

        [Test]
        public void IsEmpty_WhenMinExceedsMaxOnAnyOneAxis([Values(0, 1, 2)] int axis)
        {
            float3 min = new float3(0f), max = new float3(1f);
            max[axis] = -0.25f;
            Assert.That(new Aabb(min, max).IsEmpty, Is.True);

            max[axis] = 0f; // zero size on that axis: a flat box, not an empty one
            Assert.That(new Aabb(min, max).IsEmpty, Is.False);
        }

        [Test]
        public void CenterExtentsSize_OfAKnownBox()
        {
            Assert.That(s_Box.Center, Is.EqualTo(new float3(1f, 4f, -1.75f)));
            Assert.That(s_Box.Extents, Is.EqualTo(new float3(2f, 2f, 2.25f)));
            Assert.That(s_Box.Size, Is.EqualTo(new float3(4f, 4f, 4.5f)));
        }

        [Test]
        public void FromCenterExtents_RoundTripsThroughCenterAndExtents()
        {
            Aabb box = Aabb.FromCenterExtents(new float3(1f, 4f, -1.75f), new float3(2f, 2f, 2.25f));
            Assert.That(box.Min, Is.EqualTo(s_Box.Min));
            Assert.That(box.Max, Is.EqualTo(s_Box.Max));
            Assert.That(box.Center, Is.EqualTo(new float3(1f, 4f, -1.75f)));
            Assert.That(box.Extents, Is.EqualTo(new float3(2f, 2f, 2.25f)));
        }

        [Test]
        public void EncapsulatePoint_GrowsOnlyTheAxesThePointLeaves([Values(0, 1, 2)] int axis)
        {
            Aabb box = s_Box;
            box.Encapsulate(s_Box.Max + Unit(axis) * 2f);
            float3 expectedMax = s_Box.Max;
            expectedMax[axis] += 2f;
            Assert.That(box.Min, Is.EqualTo(s_Box.Min));
            Assert.That(box.Max, Is.EqualTo(expectedMax));

            box = s_Box;
            box.Encapsulate(s_Box.Min - Unit(axis) * 2f);
            float3 expectedMin = s_Box.Min;
            expectedMin[axis] -= 2f;
            Assert.That(box.Min, Is.EqualTo(expectedMin));
            Assert.That(box.Max, Is.EqualTo(s_Box.Max));

            box = s_Box;
            box.Encapsulate(s_Box.Center);
            Assert.That(box, Is.EqualTo(s_Box), "a point inside changes nothing");
        }

        [Test]
        public void EncapsulateBox_IsTheUnion()
        {
            Aabb box = s_Box;
            box.Encapsulate(new Aabb(new float3(-3f, 3f, -1f), new float3(0f, 9f, 0f)));
            Assert.That(box.Min, Is.EqualTo(new float3(-3f, 2f, -4f)));
            Assert.That(box.Max, Is.EqualTo(new float3(3f, 9f, 0.5f)));

            Aabb fromEmpty = Aabb.Empty;
            fromEmpty.Encapsulate(s_Box);
            Assert.That(fromEmpty, Is.EqualTo(s_Box));

            // An empty box with a finite corner must still change nothing.
            Aabb inverted = new Aabb(new float3(10f, 10f, 10f), new float3(9f, 20f, 20f));
            Assert.That(inverted.IsEmpty, Is.True);
            box = s_Box;
            box.Encapsulate(inverted);
            Assert.That(box, Is.EqualTo(s_Box));
        }

        [Test]
        public void ContainsPoint_BoundaryGrownByTheToleranceIsIncluded_OnEveryAxisAndSide(
            [Values(0, 1, 2)] int axis, [Values(-1, 1)] int side)
        {
            const float tolerance = 0.25f;
            float3 face = side < 0 ? s_Box.Min : s_Box.Max;
            float3 onFace = s_Box.Center;
            onFace[axis] = face[axis];
            float3 atTolerance = onFace + Unit(axis) * (side * tolerance);
            float3 beyond = onFace + Unit(axis) * (side * (tolerance + 0.125f));

            Assert.That(s_Box.Contains(onFace, 0f), Is.True, "the boundary belongs to the box");
            Assert.That(s_Box.Contains(atTolerance, tolerance), Is.True, "the grown boundary belongs to the box");
            Assert.That(s_Box.Contains(atTolerance, 0f), Is.False);
            Assert.That(s_Box.Contains(beyond, tolerance), Is.False);
            Assert.That(s_Box.Contains(s_Box.Center, 0f), Is.True);
        }

        [Test]
        public void ContainsBox_NeedsBothCorners_AndAnEmptyBoxIsAlwaysContained([Values(0, 1, 2)] int axis)
        {
            Assert.That(s_Box.Contains(s_Box, 0f), Is.True);
            Assert.That(s_Box.Contains(Aabb.Empty, 0f), Is.True);
            Assert.That(new Aabb(float3.zero, float3.zero).Contains(Aabb.Empty, 0f), Is.True);
            Assert.That(Aabb.Empty.Contains(s_Box, 1e30f), Is.False);

            Aabb maxOut = s_Box;
            maxOut.Max[axis] += 1f;
            Assert.That(s_Box.Contains(maxOut, 0f), Is.False, "the max corner sticks out");
            Assert.That(s_Box.Contains(maxOut, 1f), Is.True, "within the tolerance");

            Aabb minOut = s_Box;
            minOut.Min[axis] -= 1f;
            Assert.That(s_Box.Contains(minOut, 0f), Is.False, "the min corner sticks out");
            Assert.That(s_Box.Contains(minOut, 1f), Is.True, "within the tolerance");
        }

        [Test]
        public void Equality_ComparesBothCorners()
        {
            Aabb same = new Aabb(s_Box.Min, s_Box.Max);
            Assert.That(same.Equals(s_Box), Is.True);
            Assert.That(same.Equals((object)s_Box), Is.True);
            Assert.That(same.GetHashCode(), Is.EqualTo(s_Box.GetHashCode()));
            Assert.That(s_Box.Equals((object)"box"), Is.False);

            Aabb otherMin = s_Box;
            otherMin.Min.y = 1f;
            Assert.That(otherMin.Equals(s_Box), Is.False);
            Aabb otherMax = s_Box;
            otherMax.Max.z = 1f;
            Assert.That(otherMax.Equals(s_Box), Is.False);
        }
    }
}
