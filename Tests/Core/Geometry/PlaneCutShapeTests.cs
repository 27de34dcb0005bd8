// Plane cuts of procedural shapes whose cross-sections are known exactly.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    public class PlaneCutShapeTests
    {
        static readonly CutOptions k_Options = CutOptions.Default;

        static CutOutcome CutChecked(MeshBuffers mesh, CutPlane plane, string context, CutOptions options)
        {
            var o = CutOutcome.Run(mesh, plane, options);
            CutInvariants.Check(mesh, plane, options, o, true, context);
            return o;
        }

        static CutOutcome CutChecked(MeshBuffers mesh, CutPlane plane, string context) => CutChecked(mesh, plane, context, k_Options);

        //      +-------+        unit cube, cut at y = 0.1
        //      |  0.4  |        positive piece: 0.4 m^3
        //  ----+-------+----    cap: the 1 x 1 square, a convex loop, so the report's fan
        //      |  0.6  |
        //      +-------+
        [Test]
        public void Cube_AxisAlignedCut_SplitsVolumeAndCapsWithASquareFan()
        {
            var cube = BoxShape.Create(new float3(1f), Allocator.Persistent);
            var plane = new CutPlane(new float3(0f, 1f, 0f), 0.1f);
            using (var o = CutChecked(cube, plane, "cube y=0.1"))
            {
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.Cut));
                Assert.That(MeshStats.SignedVolume(o.Positive), Is.EqualTo(0.4).Within(1e-6));
                Assert.That(MeshStats.SignedVolume(o.Negative), Is.EqualTo(0.6).Within(1e-6));
                Assert.That(MeshStats.SurfaceArea(o.Negative, 1), Is.EqualTo(1.0).Within(1e-6));
                Assert.That(o.Result.CapLoopCount, Is.EqualTo(1));
                Assert.That(o.Result.CapHoleCount, Is.EqualTo(0));
                Assert.That(o.Result.FanCapCount, Is.EqualTo(1));
                Assert.That(o.Result.OpenChainCount, Is.EqualTo(0));
            }
            cube.Dispose();
        }

        [Test]
        public void Cube_ObliqueCuts_KeepEveryInvariant([Values(0, 1, 2, 3, 4, 5, 6, 7)] int seed)
        {
            var cube = BoxShape.Create(new float3(1f, 2f, 0.5f), Allocator.Persistent);
            var random = new Random((uint)seed + 1u);
            var normal = random.NextFloat3Direction();
            var point = random.NextFloat3(new float3(-0.4f, -0.9f, -0.2f), new float3(0.4f, 0.9f, 0.2f));
            using (var o = CutChecked(cube, CutPlane.FromPointNormal(point, normal), "cube seed " + seed))
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.Cut));
            cube.Dispose();
        }

        [Test]
        public void Cube_FourWayAndThreeWay_BothWatertight_OnlyFourWaySplitsNeighbours()
        {
            var sphere = UvSphereShape.Create(1f, 24, 12, Allocator.Persistent);
            var plane = CutPlane.FromPointNormal(new float3(0.1f, 0.05f, 0f), math.normalize(new float3(0.3f, 1f, 0.2f)));
            var four = k_Options;
            var three = k_Options;
            three.Split = SplitMode.ThreeWay;
            using (var a = CutChecked(sphere, plane, "four-way", four))
            using (var b = CutChecked(sphere, plane, "three-way", three))
            {
                Assert.That(a.Result.MidpointSplitTriangleCount, Is.GreaterThan(0));
                Assert.That(b.Result.MidpointSplitTriangleCount, Is.EqualTo(0));
                Assert.That(a.Result.SplitTriangleCount, Is.EqualTo(b.Result.SplitTriangleCount));
                // Four-way: 4 triangles per split one, plus one extra per midpoint split neighbour.
                int inputTriangles = sphere.IndexCount / 3;
                int outputSurface = (a.Positive.IndexCount + a.Negative.IndexCount) / 3 - 2 * a.Result.CapTriangleCount;
                Assert.That(outputSurface, Is.EqualTo(inputTriangles + 3 * a.Result.SplitTriangleCount + a.Result.MidpointSplitTriangleCount));
            }
            sphere.Dispose();
        }

        [Test]
        public void Cylinder_CutAcrossTheAxis_CapIsTheSection()
        {
            var cylinder = CylinderShape.Create(0.5f, 2f, 32, Allocator.Persistent);
            var plane = new CutPlane(new float3(0f, 1f, 0f), 0.3f);
            using (var o = CutChecked(cylinder, plane, "cylinder"))
            {
                double section = CylinderShape.Volume(0.5f, 2f, 32) / 2.0;
                Assert.That(MeshStats.SurfaceArea(o.Positive, 1), Is.EqualTo(section).Within(1e-5));
                Assert.That(o.Result.CapLoopCount, Is.EqualTo(1));
            }
            cylinder.Dispose();
        }

        //   seen from +y, torus cut by y = 0.1:       cut by x = 0.05 (contains no hole):
        //       .-~~~-.                                   ( )   ( )
        //     /  .---.  \    one loop with a hole         two separate loops
        //     \  '---'  /
        //       '-___-'
        [Test]
        public void Torus_EquatorialCut_GivesAnAnnulus_AxialCut_GivesTwoLoops()
        {
            var torus = TorusShape.Create(1f, 0.3f, 48, 24, Allocator.Persistent);
            using (var o = CutChecked(torus, new CutPlane(new float3(0f, 1f, 0f), 0.1f), "torus equatorial"))
            {
                Assert.That(o.Result.CapLoopCount, Is.EqualTo(1));
                Assert.That(o.Result.CapHoleCount, Is.EqualTo(1));
                Assert.That(o.Result.FanCapCount, Is.EqualTo(0));
            }
            using (var o = CutChecked(torus, new CutPlane(new float3(1f, 0f, 0f), 0.05f), "torus axial"))
            {
                Assert.That(o.Result.CapLoopCount, Is.EqualTo(2));
                Assert.That(o.Result.CapHoleCount, Is.EqualTo(0));
            }
            torus.Dispose();
        }

        //   +------------+
        //   |  +------+  |    box 2 x 1 x 1.5 with a 1 x 0.5 hole along y, cut at y = 0.2:
        //   |  | hole |  |    the cap is the frame, area 2*1.5 - 1*0.5 = 2.5
        //   |  +------+  |
        //   +------------+
        [Test]
        public void BoxWithHole_CutAcrossTheHole_CapIsTheFrame()
        {
            var size = new float3(2f, 1f, 1.5f);
            var hole = new float2(1f, 0.5f);
            var box = BoxWithHoleShape.Create(size, hole, Allocator.Persistent);
            using (var o = CutChecked(box, new CutPlane(new float3(0f, 1f, 0f), 0.2f), "holed box"))
            {
                Assert.That(o.Result.CapLoopCount, Is.EqualTo(1));
                Assert.That(o.Result.CapHoleCount, Is.EqualTo(1));
                int interior = box.SubMeshCount;
                Assert.That(MeshStats.SurfaceArea(o.Negative, interior), Is.EqualTo(2.5).Within(1e-6));
                Assert.That(MeshStats.SurfaceArea(o.Positive, interior), Is.EqualTo(2.5).Within(1e-6));
            }
            box.Dispose();
        }

        [Test]
        public void Icosphere_RandomCuts_KeepEveryInvariant([Values(1, 2, 3, 4, 5)] int seed)
        {
            var sphere = IcosphereShape.Create(1f, 3, Allocator.Persistent);
            var random = new Random((uint)seed * 7919u);
            var plane = CutPlane.FromPointNormal(random.NextFloat3(-0.6f, 0.6f), random.NextFloat3Direction());
            using (CutChecked(sphere, plane, "icosphere seed " + seed)) { }
            sphere.Dispose();
        }
    }
}
