// FractureSettings.ImpactFocus at 1: each cutting plane passes through the impact point, clamped into the middle 80%
// of the piece's bounds. Seen on the first generation's cap, which lies in that plane, and on a box cut through its
// centre, which any such plane halves.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class ImpactFocusPlaneTests
    {
        static readonly float3 k_Size = new float3(2f, 1f, 1.5f);

        // The largest distance of a cap triangle corner from the plane through `point` with that triangle's normal,
        // over every cap triangle of every piece; the number of cap triangles measured.
        static double CapDistanceFrom(in MeshBuffers input, in FractureResult result, float3 point, out int caps)
        {
            double largest = 0;
            caps = 0;
            foreach (float3x3 triangle in CapTriangles.Of(input, result))
            {
                float3 a = triangle.c0;
                float3 n = math.cross(triangle.c1 - a, triangle.c2 - a);
                if (math.length(n) < 1e-4f)
                    continue;
                largest = System.Math.Max(largest, System.Math.Abs(math.dot(math.normalize(n), point - a)));
                caps++;
            }
            return largest;
        }

        [TestCase(0.3f, -0.1f, 0.2f, 0.3f, -0.1f, 0.2f, TestName = "ImpactInside_TheFirstCutPassesThroughIt")]
        [TestCase(5f, 0.2f, -9f, 0.8f, 0.2f, -0.6f, TestName = "ImpactOutside_TheFirstCutPassesThroughItsClampIntoTheMiddleOfTheBounds")]
        public void FullFocus_FirstCutPassesThroughTheFocusPoint(float ix, float iy, float iz, float px, float py, float pz)
        {
            var box = BoxShape.Create(k_Size, Allocator.Persistent);
            try
            {
                for (uint seed = 1; seed <= 6; seed++)
                {
                    var settings = FractureInvariantTests.SettingsFor(box, 1, seed);
                    settings.ImpactPoint = new float3(ix, iy, iz);
                    settings.ImpactFocus = 1f;
                    var result = RealtimeDestruction.Core.Fracture.Run(box, settings, Allocator.Persistent);
                    try
                    {
                        FractureInvariantTests.CheckPieces(box, settings, result, "seed " + seed);
                        Assert.That(result.Count, Is.EqualTo(2), "seed " + seed);
                        double distance = CapDistanceFrom(box, result, new float3(px, py, pz), out int caps);
                        Assert.That(caps, Is.GreaterThan(0), "seed " + seed);
                        Assert.That(distance, Is.LessThan(1e-4), "seed " + seed + ": the cap's plane misses the focus point");
                    }
                    finally
                    {
                        result.Dispose();
                    }
                }
            }
            finally
            {
                box.Dispose();
            }
        }

        // Every plane through the centre of a box halves it; with less focus the planes wander off the centre.
        [Test]
        public void FullFocusOnTheCentre_HalvesTheBox_LessFocusDoesNot()
        {
            var box = BoxShape.Create(k_Size, Allocator.Persistent);
            double volume = MeshStats.SignedVolume(box);
            int unequal = 0;
            try
            {
                for (uint seed = 1; seed <= 6; seed++)
                {
                    foreach (float focus in new[] { 1f, 0.3f })
                    {
                        var settings = FractureInvariantTests.SettingsFor(box, 1, seed);
                        settings.ImpactPoint = float3.zero;
                        settings.ImpactFocus = focus;
                        var result = RealtimeDestruction.Core.Fracture.Run(box, settings, Allocator.Persistent);
                        try
                        {
                            Assert.That(result.Count, Is.EqualTo(2));
                            double first = result.Pieces[0].Mass.Volume;
                            if (focus == 1f)
                                Assert.That(first, Is.EqualTo(volume / 2).Within(1e-4 * volume), "seed " + seed + ": halved");
                            else if (System.Math.Abs(first - volume / 2) > 0.01 * volume)
                                unequal++;
                        }
                        finally
                        {
                            result.Dispose();
                        }
                    }
                }
            }
            finally
            {
                box.Dispose();
            }
            Assert.That(unequal, Is.GreaterThan(3), "with less focus most first cuts are off the centre");
        }
    }
}
