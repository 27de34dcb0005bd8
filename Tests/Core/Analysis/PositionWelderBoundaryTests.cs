// PositionWelder at its boundaries: non-finite coordinates on any axis never weld, also beside finite points welded
// within a tolerance; nothing is written past `count` ids; bad pointers and counts are refused; and a long row of
// close pairs whose grid cells share two of their three coordinates (so cells collide in the hash table) welds as the
// brute-force reference does.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Analysis
{
    public unsafe class PositionWelderBoundaryTests
    {
        static int[] Weld(float3[] points, float tolerance, out int unique)
        {
            var ids = new int[points.Length];
            fixed (float3* p = points)
            fixed (int* i = ids)
                unique = PositionWelder.Weld(p, points.Length, tolerance, i, Allocator.Persistent);
            return ids;
        }

        [Test]
        public void NonFiniteCoordinateOnAnyAxis_NeverWelds([Values(0, 1, 2)] int axis, [Values(0f, 0.5f)] float tolerance)
        {
            float3 bad = new float3(1f, 2f, 3f);
            bad[axis] = float.PositiveInfinity;
            float3 nan = new float3(1f, 2f, 3f);
            nan[axis] = float.NaN;
            var points = new[] { bad, bad, new float3(0f), new float3(0.1f, 0f, 0f), nan, nan, new float3(5f) };
            int[] ids = Weld(points, tolerance, out int unique);
            Assert.That(ids[1], Is.Not.EqualTo(ids[0]), "two equal infinite points");
            Assert.That(ids[5], Is.Not.EqualTo(ids[4]), "two NaN points");
            if (tolerance > 0f)
            {
                Assert.That(ids[3], Is.EqualTo(ids[2]), "finite points within the tolerance still weld");
                Assert.That(unique, Is.EqualTo(6));
            }
            else
            {
                Assert.That(unique, Is.EqualTo(7));
            }
        }

        [Test]
        public void Weld_WritesExactlyCountIds([Values(0f, 0.01f)] float tolerance, [Values(-12345, 4)] int sentinel)
        {
            // The buffers go on past `count`: a copy of point 0 and a sentinel id, which a weld reading or writing one
            // element too far would use or overwrite. A sentinel of 4, the count, is what a stage reading one parent
            // too far takes for a root of its own, so it joins point 0's cluster and overwrites the sentinel.
            var positions = new[] { new float3(0f), new float3(1f, 0f, 0f), new float3(0f), new float3(0.005f, 0f, 0f), new float3(0f) };
            var ids = new[] { -7, -7, -7, -7, sentinel };
            int unique;
            fixed (float3* p = positions)
            fixed (int* i = ids)
                unique = PositionWelder.Weld(p, 4, tolerance, i, Allocator.Persistent);
            Assert.That(ids[4], Is.EqualTo(sentinel), "nothing written past the count");
            Assert.That(unique, Is.EqualTo(tolerance > 0f ? 2 : 3));
            Assert.That(ids[0], Is.EqualTo(0));
            Assert.That(ids[2], Is.EqualTo(0));
        }

        [Test]
        public void BadPointersAndCounts_AreRefused_ZeroCountIsNothing()
        {
            var positions = new[] { new float3(0f), new float3(1f) };
            var ids = new int[2];
            fixed (float3* p = positions)
            fixed (int* i = ids)
            {
                float3* pointsPointer = p;
                int* idsPointer = i;
                Assert.That(PositionWelder.Weld(null, 0, 0.1f, null, Allocator.Persistent), Is.EqualTo(0), "zero points");
                Assert.That(PositionWelder.Weld(pointsPointer, 0, 0.1f, idsPointer, Allocator.Persistent), Is.EqualTo(0));
#if ENABLE_UNITY_COLLECTIONS_CHECKS
                Assert.That(() => PositionWelder.Weld(pointsPointer, -1, 0.1f, idsPointer, Allocator.Persistent), Throws.ArgumentException);
                Assert.That(() => PositionWelder.Weld(null, 2, 0.1f, idsPointer, Allocator.Persistent), Throws.ArgumentException);
                Assert.That(() => PositionWelder.Weld(pointsPointer, 2, 0.1f, null, Allocator.Persistent), Throws.ArgumentException);
#endif
            }
        }

        // Pairs apart along one axis only, at offsets of the pair's start across a grid cell: 1.5 tolerances apart
        // never weld (each axis' difference counts, squared, towards the distance), 0.9 tolerances apart always do.
        [Test]
        public void PairsApartAlongOneAxis_WeldExactlyWithinTheTolerance([Values(0, 1, 2)] int axis)
        {
            const float tolerance = 0.01f;
            const int starts = 16;
            var points = new float3[3 * starts];
            for (int k = 0; k < starts; k++)
            {
                // Rows 10 apart; along the axis the starts step over a little more than one cell.
                var start = new float3(k * 10f, 0.3f, -0.7f);
                start[axis] += k * 0.0014f;
                float3 far = start, near = start;
                far[axis] += 1.5f * tolerance;
                near[axis] -= 0.9f * tolerance;
                points[3 * k] = start;
                points[3 * k + 1] = far;
                points[3 * k + 2] = near;
            }
            int[] ids = Weld(points, tolerance, out int unique);
            for (int k = 0; k < starts; k++)
            {
                Assert.That(ids[3 * k + 1], Is.Not.EqualTo(ids[3 * k]), "1.5 tolerances apart, start " + k);
                Assert.That(ids[3 * k + 2], Is.EqualTo(ids[3 * k]), "0.9 tolerances apart, start " + k);
            }
            Assert.That(unique, Is.EqualTo(2 * starts));
        }

        // Pairs 0.004 apart along y at a spacing of 0.5, all in one column of cells (same x and z cell): the table of
        // cells is full of keys that differ in y alone, so a lookup that matched on part of a key would join the
        // wrong cell's list and miss pairs.
        [Test]
        public void RowOfClosePairs_WeldsPairByPair()
        {
            const int pairs = 400;
            var points = new float3[2 * pairs];
            for (int k = 0; k < pairs; k++)
            {
                points[2 * k] = new float3(0.3f, k * 0.5f, -0.2f);
                points[2 * k + 1] = new float3(0.3f, k * 0.5f + 0.004f, -0.2f);
            }
            // Shuffled deterministically, so the two of a pair are far apart in the input.
            for (int i = points.Length - 1; i > 0; i--)
            {
                int j = (int)((i * 7919L + 13) % (i + 1));
                float3 s = points[i];
                points[i] = points[j];
                points[j] = s;
            }
            int[] ids = Weld(points, 0.01f, out int unique);
            Assert.That(unique, Is.EqualTo(pairs));
            for (int i = 0; i < points.Length; i++)
                for (int j = i + 1; j < points.Length; j++)
                {
                    bool close = math.distance(points[i], points[j]) <= 0.01f;
                    if (close != (ids[i] == ids[j]))
                        Assert.Fail("points " + i + " and " + j + " (" + points[i] + ", " + points[j] + "): close " + close +
                                    ", ids " + ids[i] + " and " + ids[j]);
                }
        }
    }
}
