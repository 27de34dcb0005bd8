// Tests of PositionWelder: tolerance semantics, exact welding, determinism, parity with a brute-force reference.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Analysis
{
    public class PositionWelderTests
    {
        static int[] Weld(float3[] points, float tolerance, out int unique)
        {
            var list = new NativeList<float3>(math.max(1, points.Length), Allocator.Persistent);
            var ids = default(NativeArray<int>);
            try
            {
                for (int i = 0; i < points.Length; i++)
                    list.Add(points[i]);
                ids = PositionWelder.Weld(list, tolerance, Allocator.Persistent, out unique);
                return ids.ToArray();
            }
            finally
            {
                list.Dispose();
                if (ids.IsCreated) ids.Dispose();
            }
        }

        // O(n^2) reference: union of every pair within the tolerance (double precision), roots at the smallest
        // index, ids in order of first appearance. Non-finite points stay alone.
        static int[] BruteForce(float3[] p, float tolerance, out int unique)
        {
            int n = p.Length;
            var parent = new int[n];
            for (int i = 0; i < n; i++)
                parent[i] = i;
            int Find(int i)
            {
                while (parent[i] != i)
                    i = parent[i];
                return i;
            }
            double tolSq = (double)tolerance * tolerance;
            for (int i = 0; i < n; i++)
            {
                if (!math.all(math.isfinite(p[i])))
                    continue;
                for (int j = 0; j < i; j++)
                {
                    if (!math.all(math.isfinite(p[j])))
                        continue;
                    double dx = (double)p[i].x - p[j].x, dy = (double)p[i].y - p[j].y, dz = (double)p[i].z - p[j].z;
                    bool close = tolerance > 0f ? dx * dx + dy * dy + dz * dz <= tolSq
                        : p[i].x == p[j].x && p[i].y == p[j].y && p[i].z == p[j].z;
                    if (!close)
                        continue;
                    int ri = Find(i), rj = Find(j);
                    if (ri != rj)
                        parent[math.max(ri, rj)] = math.min(ri, rj);
                }
            }
            var ids = new int[n];
            var idOfRoot = new int[n];
            unique = 0;
            for (int i = 0; i < n; i++)
            {
                int r = Find(i);
                if (r == i)
                    idOfRoot[i] = unique++;
                ids[i] = idOfRoot[r];
            }
            return ids;
        }

        [Test]
        public void Weld_Empty_ReturnsNoIds()
        {
            int[] ids = Weld(new float3[0], 0.1f, out int unique);
            Assert.That(ids, Has.Length.EqualTo(0));
            Assert.That(unique, Is.EqualTo(0));
        }

        [Test]
        public void Weld_ZeroTolerance_WeldsExactDuplicatesOnly()
        {
            var points = new[]
            {
                new float3(1, 2, 3), new float3(1, 2, 3.0000002f), new float3(1, 2, 3), new float3(0, 0, 0),
                new float3(-0f, 0f, -0f), new float3(1, 2, 3.0000002f),
            };
            int[] ids = Weld(points, 0f, out int unique);
            Assert.That(ids, Is.EqualTo(new[] { 0, 1, 0, 2, 2, 1 }));
            Assert.That(unique, Is.EqualTo(3));
        }

        [Test]
        public void Weld_NegativeTolerance_IsExact()
        {
            var points = new[] { new float3(0, 0, 0), new float3(1e-7f, 0, 0), new float3(0, 0, 0) };
            int[] ids = Weld(points, -1f, out int unique);
            Assert.That(ids, Is.EqualTo(new[] { 0, 1, 0 }));
            Assert.That(unique, Is.EqualTo(2));
        }

        [Test]
        public void Weld_PointsWithinTolerance_ShareAnId()
        {
            var points = new[] { new float3(0, 0, 0), new float3(0.009f, 0, 0), new float3(0, 0.0099f, 0) };
            int[] ids = Weld(points, 0.01f, out int unique);
            Assert.That(ids, Is.EqualTo(new[] { 0, 0, 0 }));
            Assert.That(unique, Is.EqualTo(1));
        }

        [Test]
        public void Weld_PointsFartherThanTolerance_KeepSeparateIds()
        {
            var points = new[] { new float3(0, 0, 0), new float3(0.0101f, 0, 0), new float3(0.006f, 0.006f, 0.006f) };
            int[] ids = Weld(points, 0.01f, out int unique);
            // (0.006, 0.006, 0.006) is 0.0104 from the origin and 0.0075 from the second point: it welds to the second.
            Assert.That(ids, Is.EqualTo(new[] { 0, 1, 1 }));
            Assert.That(unique, Is.EqualTo(2));
        }

        [Test]
        public void Weld_ClosePairsAnywhereInTheGrid_ShareAnId()
        {
            // Whatever the grid's cell size, some of these pairs straddle cell faces on one, two and three axes:
            // p walks across several cells, and q sits just inside the tolerance in each of 26 directions.
            const float tol = 0.05f;
            int failures = 0, separated = 0;
            for (int step = 0; step < 60; step++)
            {
                float3 p = new float3(step, step * 0.7f, step * 0.3f) * (tol / 11f) - 0.05f;
                for (int d = 0; d < 27; d++)
                {
                    var direction = new float3(d % 3 - 1, d / 3 % 3 - 1, d / 9 - 1);
                    if (d == 13)
                        continue; // (0, 0, 0)
                    float3 unit = math.normalize(direction);
                    int[] near = Weld(new[] { p, p + unit * (tol * 0.999f) }, tol, out _);
                    if (near[1] != 0)
                        failures++;
                    int[] far = Weld(new[] { p, p + unit * (tol * 1.001f) }, tol, out _);
                    if (far[1] != 1)
                        separated++;
                }
            }
            Assert.That(failures, Is.EqualTo(0), "pairs within the tolerance that did not weld");
            Assert.That(separated, Is.EqualTo(0), "pairs beyond the tolerance that welded");
        }

        [Test]
        public void Weld_DistanceExactlyTolerance_Welds()
        {
            var points = new[] { new float3(0, 0, 0), new float3(0.25f, 0, 0) };
            int[] ids = Weld(points, 0.25f, out int unique);
            Assert.That(unique, Is.EqualTo(1));
            Assert.That(ids, Is.EqualTo(new[] { 0, 0 }));
        }

        [Test]
        public void Weld_Chain_WeldsTransitively()
        {
            // Each neighbour is within the tolerance; the ends are three tolerances apart.
            var points = new[] { new float3(0, 0, 0), new float3(0.9f, 0, 0), new float3(1.8f, 0, 0), new float3(2.7f, 0, 0) };
            int[] ids = Weld(points, 1f, out int unique);
            Assert.That(ids, Is.EqualTo(new[] { 0, 0, 0, 0 }));
            Assert.That(unique, Is.EqualTo(1));
        }

        [Test]
        public void Weld_ChainSeenFromItsLastPoint_StillOneCluster()
        {
            // The middle point arrives last and joins two clusters that already have ids 0 and 1.
            var points = new[] { new float3(0, 0, 0), new float3(1.8f, 0, 0), new float3(5f, 5f, 5f), new float3(0.9f, 0, 0) };
            int[] ids = Weld(points, 1f, out int unique);
            Assert.That(ids, Is.EqualTo(new[] { 0, 0, 1, 0 }));
            Assert.That(unique, Is.EqualTo(2));
        }

        [Test]
        public void Weld_IdsFollowFirstAppearance()
        {
            var points = new[]
            {
                new float3(5, 5, 5), new float3(1, 1, 1), new float3(5, 5, 5.001f), new float3(9, 9, 9), new float3(1, 1, 1),
            };
            int[] ids = Weld(points, 0.01f, out int unique);
            Assert.That(ids, Is.EqualTo(new[] { 0, 1, 0, 2, 1 }));
            Assert.That(unique, Is.EqualTo(3));
        }

        [Test]
        public void Weld_NonFinitePoints_NeverWeld()
        {
            var points = new[]
            {
                new float3(float.NaN, 0, 0), new float3(float.NaN, 0, 0), new float3(float.PositiveInfinity, 0, 0),
                new float3(float.PositiveInfinity, 0, 0), new float3(0, 0, 0), new float3(0, 0, 0),
            };
            int[] exact = Weld(points, 0f, out int uniqueExact);
            Assert.That(exact, Is.EqualTo(new[] { 0, 1, 2, 3, 4, 4 }));
            Assert.That(uniqueExact, Is.EqualTo(5));
            int[] tolerant = Weld(points, 1f, out int uniqueTolerant);
            Assert.That(tolerant, Is.EqualTo(new[] { 0, 1, 2, 3, 4, 4 }));
            Assert.That(uniqueTolerant, Is.EqualTo(5));
        }

        [Test]
        public void Weld_HugeCoordinates_DoNotOverflowTheGrid()
        {
            var points = new[]
            {
                new float3(1e30f, -1e30f, 3e38f), new float3(1e30f, -1e30f, 3e38f), new float3(-3e38f, 0, 0), new float3(0, 0, 0),
            };
            int[] ids = Weld(points, 1e-6f, out int unique);
            Assert.That(ids, Is.EqualTo(new[] { 0, 0, 1, 2 }));
            Assert.That(unique, Is.EqualTo(3));
        }

        [TestCase(1, 0.01f)]
        [TestCase(2, 0.05f)]
        [TestCase(3, 0f)]
        [TestCase(4, 1e-6f)]
        public void Weld_RandomClusters_MatchesBruteForce(int seed, float tolerance)
        {
            var random = new System.Random(seed);
            var points = new float3[1500];
            for (int i = 0; i < points.Length; i++)
            {
                if (i > 0 && random.Next(3) == 0)
                {
                    // Near (or exactly at) an earlier point: jitter up to 1.5 tolerances, on a coarse lattice so
                    // many distances fall just inside or just outside.
                    float3 basePoint = points[random.Next(i)];
                    float s = tolerance * 0.5f;
                    points[i] = basePoint + new float3(random.Next(-3, 4), random.Next(-3, 4), random.Next(-3, 4)) * s * 0.999f;
                }
                else
                {
                    // A lattice of spacing about the tolerance, so grid cells are crowded and boundaries crossed.
                    float spacing = tolerance > 0f ? tolerance * 0.97f : 0.001f;
                    points[i] = new float3(random.Next(-20, 20), random.Next(-20, 20), random.Next(-20, 20)) * spacing;
                }
            }
            int[] expected = BruteForce(points, tolerance, out int expectedUnique);
            int[] actual = Weld(points, tolerance, out int unique);
            Assert.That(unique, Is.EqualTo(expectedUnique));
            Assert.That(actual, Is.EqualTo(expected));
        }

        [Test]
        public void Weld_SameInputTwice_GivesSameIds()
        {
            var random = new System.Random(7);
            var points = new float3[4000];
            for (int i = 0; i < points.Length; i++)
                points[i] = new float3((float)random.NextDouble(), (float)random.NextDouble(), (float)random.NextDouble());
            int[] first = Weld(points, 0.02f, out int a);
            int[] second = Weld(points, 0.02f, out int b);
            Assert.That(b, Is.EqualTo(a));
            Assert.That(second, Is.EqualTo(first));
        }

        [Test]
        public void Weld_PermutedInput_GivesTheSamePartition()
        {
            var random = new System.Random(11);
            var points = new float3[2000];
            for (int i = 0; i < points.Length; i++)
                points[i] = new float3(random.Next(0, 30), random.Next(0, 30), random.Next(0, 3)) * 0.1f;
            var order = new int[points.Length];
            for (int i = 0; i < order.Length; i++)
                order[i] = i;
            for (int i = order.Length - 1; i > 0; i--)
            {
                int j = random.Next(i + 1);
                int t = order[i]; order[i] = order[j]; order[j] = t;
            }
            var permuted = new float3[points.Length];
            for (int i = 0; i < order.Length; i++)
                permuted[i] = points[order[i]];

            int[] ids = Weld(points, 0.15f, out int unique);
            int[] permutedIds = Weld(permuted, 0.15f, out int permutedUnique);
            Assert.That(permutedUnique, Is.EqualTo(unique));
            // Same partition: two points share an id in one numbering exactly when they do in the other.
            var map = new int[unique];
            for (int i = 0; i < map.Length; i++)
                map[i] = -1;
            int mismatches = 0;
            for (int i = 0; i < order.Length; i++)
            {
                int original = ids[order[i]];
                if (map[original] < 0)
                    map[original] = permutedIds[i];
                else if (map[original] != permutedIds[i])
                    mismatches++;
            }
            Assert.That(mismatches, Is.EqualTo(0));
        }

        [Test]
        public void Weld_NativeListOverload_ResizesTheOutput()
        {
            var positions = new NativeList<float3>(4, Allocator.Persistent);
            var ids = new NativeList<int>(1, Allocator.Persistent);
            try
            {
                positions.Add(new float3(0, 0, 0));
                positions.Add(new float3(1, 0, 0));
                positions.Add(new float3(0, 0, 0));
                int unique = PositionWelder.Weld(positions, 0f, ids, Allocator.Temp);
                Assert.That(unique, Is.EqualTo(2));
                Assert.That(ids.Length, Is.EqualTo(3));
                Assert.That(ids[0], Is.EqualTo(0));
                Assert.That(ids[1], Is.EqualTo(1));
                Assert.That(ids[2], Is.EqualTo(0));
            }
            finally
            {
                positions.Dispose();
                ids.Dispose();
            }
        }

        [Test]
        public unsafe void Weld_NegativeCount_Throws()
        {
            Assert.Throws<ArgumentException>(() =>
            {
                float3 p = default;
                int id;
                PositionWelder.Weld(&p, -1, 0f, &id, Allocator.Temp);
            });
        }
    }
}
