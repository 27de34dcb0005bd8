// Planes through vertices, along edges and on faces: the touching cases, each pinned.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    public class PlaneCutPinnedTests
    {
        static MeshBuffers Cube() => BoxShape.Create(new float3(1f), Allocator.Persistent);

        static CutOutcome CutChecked(MeshBuffers mesh, CutPlane plane, string context)
        {
            var o = CutOutcome.Run(mesh, plane, CutOptions.Default);
            CutInvariants.Check(mesh, plane, CutOptions.Default, o, true, context);
            return o;
        }

        //   normal +y  ->   ======= plane on the top face
        //                   |     |  the face looks along +y, away from the negative side,
        //                   +-----+  so it stays with the cube: nothing is cut
        [Test]
        public void PlaneOnTopFace_FaceGoesBelow_NotCut()
        {
            var cube = Cube();
            using (var o = CutChecked(cube, new CutPlane(new float3(0f, 1f, 0f), 0.5f), "top face"))
            {
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.NotCut));
                Assert.That(o.Result.WholeSide, Is.EqualTo(-1));
                Assert.That(o.Negative.IndexCount, Is.EqualTo(cube.IndexCount));
            }
            cube.Dispose();
        }

        [Test]
        public void PlaneOnBottomFace_FaceGoesAbove_NotCut()
        {
            var cube = Cube();
            using (var o = CutChecked(cube, new CutPlane(new float3(0f, 1f, 0f), -0.5f), "bottom face"))
            {
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.NotCut));
                Assert.That(o.Result.WholeSide, Is.EqualTo(1));
            }
            cube.Dispose();
        }

        [Test]
        public void PlaneWithinToleranceOfAFace_SnapsInsteadOfMakingASliver()
        {
            var cube = Cube();
            using (var o = CutChecked(cube, new CutPlane(new float3(0f, 1f, 0f), 0.5f - 1e-7f), "near top face"))
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.NotCut));
            cube.Dispose();
        }

        [Test]
        public void PlaneJustOutsideTolerance_CutsAThinSlice()
        {
            var cube = Cube();
            using (var o = CutChecked(cube, new CutPlane(new float3(0f, 1f, 0f), 0.5f - 1e-3f), "thin slice"))
            {
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.Cut));
                Assert.That(MeshStats.SignedVolume(o.Positive), Is.EqualTo(1e-3).Within(1e-7));
            }
            cube.Dispose();
        }

        [Test]
        public void PlaneTouchingOnlyACorner_NotCut()
        {
            var cube = Cube();
            var normal = math.normalize(new float3(1f, 1f, 1f));
            using (var o = CutChecked(cube, CutPlane.FromPointNormal(new float3(0.5f), normal), "corner"))
            {
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.NotCut));
                Assert.That(o.Result.WholeSide, Is.EqualTo(-1));
            }
            cube.Dispose();
        }

        //   seen from +y:  +-----/      the plane x = z contains two vertical edges;
        //                  |   /  |     the cap is the diagonal rectangle sqrt(2) x 1
        //                  | /    |
        //                  /------+
        [Test]
        public void PlaneAlongTwoEdges_CapIsTheDiagonalRectangle()
        {
            var cube = Cube();
            var plane = new CutPlane(math.normalize(new float3(1f, 0f, -1f)), 0f);
            using (var o = CutChecked(cube, plane, "diagonal"))
            {
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.Cut));
                Assert.That(MeshStats.SurfaceArea(o.Negative, 1), Is.EqualTo(System.Math.Sqrt(2.0)).Within(1e-5));
                Assert.That(MeshStats.SignedVolume(o.Negative), Is.EqualTo(0.5).Within(1e-6));
            }
            cube.Dispose();
        }

        [Test]
        public void PlaneThroughOneCornerAndAcross_KeepsEveryInvariant()
        {
            var cube = Cube();
            var normal = math.normalize(new float3(1f, 1f, 1f));
            var plane = CutPlane.FromPointNormal(new float3(0.5f, 0.5f, -0.5f), normal);
            using (var o = CutChecked(cube, plane, "through a corner"))
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.Cut));
            cube.Dispose();
        }

        [Test]
        public void PlaneMissingTheMesh_ReturnsItWholeAndUnchanged()
        {
            var cube = Cube();
            using (var o = CutChecked(cube, new CutPlane(new float3(0f, 1f, 0f), 3f), "miss"))
            {
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.NotCut));
                Assert.That(o.Result.WholeSide, Is.EqualTo(-1));
                Assert.That(o.Negative.VertexCount, Is.EqualTo(cube.VertexCount));
                for (int i = 0; i < cube.VertexCount; i++)
                    Assert.That(o.Negative.Positions[i], Is.EqualTo(cube.Positions[i]));
                for (int i = 0; i < cube.Attributes.Length; i++)
                    Assert.That(o.Negative.Attributes[i], Is.EqualTo(cube.Attributes[i]));
                Assert.That(o.Negative.SubMeshCount, Is.EqualTo(2), "an empty interior submesh is added");
                Assert.That(o.Negative.SubMeshes[1].IndexCount, Is.EqualTo(0));
            }
            cube.Dispose();
        }
    }
}
