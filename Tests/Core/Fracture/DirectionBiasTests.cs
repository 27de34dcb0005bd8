// FractureSettings.DirectionBias: at 1 every cutting plane contains the impact direction, so every cap triangle of
// every piece is parallel to it (cracks run along the hit); at 0 the planes are uniformly random; in between the
// caps turn part of the way.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class DirectionBiasTests
    {
        // Over every cap triangle (the interior submesh) of every piece: the largest and the area-weighted mean
        // |cos| of the angle between its normal and `direction`.
        static void CapAlignment(in MeshBuffers input, in FractureResult result, float3 direction, out double largest,
            out double mean, out int caps)
        {
            largest = 0;
            double weighted = 0, area = 0;
            caps = 0;
            float3 d = math.normalize(direction);
            foreach (float3x3 triangle in CapTriangles.Of(input, result))
            {
                float3 a = triangle.c0, b = triangle.c1, c = triangle.c2;
                float3 n = math.cross(b - a, c - a);
                double twiceArea = math.length(n);
                if (twiceArea < 1e-6)
                    continue; // too small for its normal to mean anything in float
                double cos = System.Math.Abs(math.dot(n, d)) / twiceArea;
                largest = System.Math.Max(largest, cos);
                weighted += cos * twiceArea;
                area += twiceArea;
                caps++;
            }
            mean = area > 0 ? weighted / area : 0;
        }

        static FractureResult Fracture(in MeshBuffers mesh, uint seed, float bias, float3 direction)
        {
            var settings = FractureInvariantTests.SettingsFor(mesh, 3, seed);
            settings.ImpactDirection = direction;
            settings.DirectionBias = bias;
            var result = RealtimeDestruction.Core.Fracture.Run(mesh, settings, Allocator.Persistent);
            FractureInvariantTests.CheckPieces(mesh, settings, result, "bias " + bias + ", seed " + seed);
            return result;
        }

        [Test]
        public void FullBias_EveryCapIsParallelToTheImpactDirection([Values("box", "sphere")] string shape)
        {
            var mesh = shape == "box" ? BoxShape.Create(new float3(2f, 1f, 1.5f), Allocator.Persistent)
                : UvSphereShape.Create(1f, 16, 8, Allocator.Persistent);
            float3 direction = new float3(0.3f, -1f, 0.2f); // any length: only its direction counts
            try
            {
                for (uint seed = 1; seed <= 4; seed++)
                {
                    var result = Fracture(mesh, seed, 1f, direction);
                    try
                    {
                        CapAlignment(mesh, result, direction, out double largest, out _, out int caps);
                        Assert.That(caps, Is.GreaterThan(0), "seed " + seed + ": the fracture made caps");
                        Assert.That(largest, Is.LessThan(1e-3), "seed " + seed + ": a cap crosses the impact direction");
                    }
                    finally
                    {
                        result.Dispose();
                    }
                }
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void LessBias_TurnsTheCapsLess_AndNoDirectionMeansNoBias()
        {
            var sphere = UvSphereShape.Create(1f, 16, 8, Allocator.Persistent);
            float3 direction = new float3(0f, -1f, 0f);
            double none = 0, half = 0;
            try
            {
                for (uint seed = 1; seed <= 6; seed++)
                {
                    double largestNone, meanNone, meanHalf;
                    var unbiased = Fracture(sphere, seed, 0f, direction);
                    var biased = Fracture(sphere, seed, 0.5f, direction);
                    var noDirection = Fracture(sphere, seed, 1f, float3.zero);
                    try
                    {
                        CapAlignment(sphere, unbiased, direction, out largestNone, out meanNone, out _);
                        CapAlignment(sphere, biased, direction, out _, out meanHalf, out _);
                        none += meanNone;
                        half += meanHalf;
                        // Without a direction the bias does nothing: the same planes as no bias at all.
                        Assert.That(noDirection.Count, Is.EqualTo(unbiased.Count), "seed " + seed);
                        Assert.That(noDirection.Meshes.Positions.AsArray().ToArray(),
                            Is.EqualTo(unbiased.Meshes.Positions.AsArray().ToArray()), "seed " + seed + ": a zero direction biases nothing");
                    }
                    finally
                    {
                        unbiased.Dispose();
                        biased.Dispose();
                        noDirection.Dispose();
                    }
                }
            }
            finally
            {
                sphere.Dispose();
            }
            // Uniform normals give a mean |cos| near 1/2; half the bias turns them part of the way towards the plane
            // that contains the direction.
            Assert.That(none / 6, Is.GreaterThan(0.3), "without bias, caps face every way");
            Assert.That(half / 6, Is.LessThan(none / 6 - 0.1), "half the bias turns the caps towards the direction");
            Assert.That(half / 6, Is.GreaterThan(1e-3), "half the bias is not the full bias");
        }
    }
}
