// Boundaries of MeshStats' measures and MassPropertiesCalculator: an index equal to the vertex count is out of range
// at every corner, one triangle is enough, submesh ranges are checked, the box fallback's exact values, the products
// of inertia of an asymmetric solid, the reference point skipping an invalid first triangle, and the fallbacks for a
// closed mesh of zero volume, for integrals beyond float range and for an empty mesh.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Analysis
{
    public unsafe class MassAndMeasureBoundaryTests
    {
        // The unit cube's 8 corners and a ninth, far point that no valid triangle uses: the measures are given a
        // vertex count of 8, so a triangle naming vertex 8 is out of range, and reading it by mistake changes the sums.
        static float3[] CubeAndFarPoint()
        {
            var positions = new float3[9];
            for (int i = 0; i < 8; i++)
                positions[i] = new float3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
            positions[8] = new float3(40f, -30f, 70f);
            return positions;
        }

        static int[] CubeWithTriangle(int a, int b, int c)
        {
            int[] cube = ArrayMesh.CubeIndices;
            var indices = new int[cube.Length + 3];
            System.Array.Copy(cube, indices, cube.Length);
            indices[cube.Length] = a;
            indices[cube.Length + 1] = b;
            indices[cube.Length + 2] = c;
            return indices;
        }

        [Test]
        public void IndexEqualToTheVertexCount_IsSkipped_AtEveryCorner([Values(0, 1, 2)] int corner)
        {
            var corners = new[] { 1, 2, 4 };
            corners[corner] = 8;
            int[] indices = CubeWithTriangle(corners[0], corners[1], corners[2]);
            float3[] positions = CubeAndFarPoint();
            fixed (float3* p = positions)
            fixed (int* idx = indices)
            {
                Assert.That(MeshStats.SignedVolume(p, 8, idx, indices.Length), Is.EqualTo(1.0).Within(1e-12));
                Assert.That(MeshStats.SurfaceArea(p, 8, idx, indices.Length), Is.EqualTo(6.0).Within(1e-12));
                MassProperties m = MassPropertiesCalculator.FromSurface(p, 8, idx, indices.Length, 1f);
                Assert.That(m.Volume, Is.EqualTo(1f).Within(1e-6f));
                Assert.That(math.distance(m.CenterOfMass, new float3(0.5f)), Is.LessThan(1e-6f));
            }
        }

        // The cube's 36 indices between guards: before them three valid indices (5, 6, 3), after them a trailing
        // partial triangle (7, 1) and, past the index count, a 2 that would complete it. The triangle (7, 1, 2) is
        // valid and adds 1/6 to the volume, and a corner read before the start takes a guard, so a loop that runs one
        // triangle too far, reads past the count or before the start changes every measure (and reads only this
        // array, so it fails as an assertion).
        [Test]
        public void IndicesBeforeTheStartAndPastTheCount_AreNotRead()
        {
            int[] cube = ArrayMesh.CubeIndices;
            const int guards = 3;
            var indices = new int[guards + cube.Length + 3];
            indices[0] = 5;
            indices[1] = 6;
            indices[2] = 3;
            System.Array.Copy(cube, 0, indices, guards, cube.Length);
            indices[guards + cube.Length] = 7;
            indices[guards + cube.Length + 1] = 1;
            indices[guards + cube.Length + 2] = 2;
            int count = cube.Length + 2;
            float3[] positions = CubeAndFarPoint();
            fixed (float3* p = positions)
            fixed (int* all = indices)
            {
                int* idx = all + guards;
                Assert.That(MeshStats.SignedVolume(p, 8, idx, count), Is.EqualTo(1.0).Within(1e-12));
                Assert.That(MeshStats.SurfaceArea(p, 8, idx, count), Is.EqualTo(6.0).Within(1e-12));
                MassProperties m = MassPropertiesCalculator.FromSurface(p, 8, idx, count, 1f);
                Assert.That(m.Volume, Is.EqualTo(1f).Within(1e-6f));
                Assert.That(math.distance(m.CenterOfMass, new float3(0.5f)), Is.LessThan(1e-6f));
                Assert.That(m.InertiaDiagonal.x, Is.EqualTo(1f / 6f).Within(1e-6f));
                EdgeReport report = MeshStats.AnalyzeEdges(p, 8, idx, count, 0f, Allocator.Persistent);
                Assert.That(report.TriangleCount, Is.EqualTo(12));
                Assert.That(report.EdgeCount, Is.EqualTo(18));
                Assert.That(report.IsClosedAndOriented, Is.True);
                Assert.That(report.Genus, Is.EqualTo(0));
                // The ninth position, the far point, lies past the count the bounds are given.
                Aabb bounds = MeshStats.Bounds(p, 8);
                Assert.That(bounds.Min, Is.EqualTo(new float3(0f)));
                Assert.That(bounds.Max, Is.EqualTo(new float3(1f)));
            }
        }

        // The reference point of the integrals is the first valid triangle's corner: an invalid first triangle is
        // skipped, and the result is the cube's.
        [Test]
        public void InvalidFirstTriangle_IsSkipped_ForTheReferencePointToo()
        {
            int[] cube = ArrayMesh.CubeIndices;
            var indices = new int[cube.Length + 3];
            indices[0] = 8;
            indices[1] = 0;
            indices[2] = 1;
            System.Array.Copy(cube, 0, indices, 3, cube.Length);
            float3[] positions = CubeAndFarPoint();
            fixed (float3* p = positions)
            fixed (int* idx = indices)
            {
                MassProperties m = MassPropertiesCalculator.FromSurface(p, 8, idx, indices.Length, 2f);
                Assert.That(m.Volume, Is.EqualTo(1f).Within(1e-6f));
                Assert.That(m.Mass, Is.EqualTo(2f).Within(1e-6f));
                Assert.That(math.distance(m.CenterOfMass, new float3(0.5f)), Is.LessThan(1e-6f));
                Assert.That(m.InertiaDiagonal.x, Is.EqualTo(2f / 6f).Within(1e-6f));
            }
        }

        [Test]
        public void OneTriangle_IsMeasured()
        {
            var triangle = ArrayMesh.Create(new[] { new float3(1f, 0f, 0f), new float3(0f, 2f, 0f), new float3(0f, 0f, 3f) },
                new[] { 0, 1, 2 }, Allocator.Persistent);
            try
            {
                // dot(a, cross(b, c)) / 6 = 1 * (2 * 3) / 6; the area is |cross(b - a, c - a)| / 2 = |(6, 3, 2)| / 2.
                Assert.That(MeshStats.SignedVolume(triangle), Is.EqualTo(1.0).Within(1e-12));
                Assert.That(MeshStats.SurfaceArea(triangle), Is.EqualTo(3.5).Within(1e-12));
                Assert.That(MeshStats.SurfaceArea(triangle, 0), Is.EqualTo(3.5).Within(1e-12), "a submesh of one triangle");
            }
            finally
            {
                triangle.Dispose();
            }
            Assert.That(MeshStats.SignedVolume(default(MeshBuffers)), Is.EqualTo(0.0));
            Assert.That(MeshStats.SurfaceArea(default(MeshBuffers)), Is.EqualTo(0.0));
        }

        [Test]
        public void EdgeReport_CountsInvalidAndDegenerateTriangles_OutOfTheFaces()
        {
            int[] indices = CubeWithTriangle(0, 1, 8);
            var withDegenerate = new int[indices.Length + 3];
            System.Array.Copy(indices, withDegenerate, indices.Length);
            withDegenerate[indices.Length] = 2;
            withDegenerate[indices.Length + 1] = 2;
            withDegenerate[indices.Length + 2] = 3;
            float3[] positions = CubeAndFarPoint();
            fixed (float3* p = positions)
            fixed (int* idx = withDegenerate)
            {
                EdgeReport report = MeshStats.AnalyzeEdges(p, 8, idx, withDegenerate.Length, 0f, Allocator.Persistent);
                Assert.That(report.TriangleCount, Is.EqualTo(14));
                Assert.That(report.InvalidTriangles, Is.EqualTo(1));
                Assert.That(report.DegenerateTriangles, Is.EqualTo(1));
                Assert.That(report.FaceCount, Is.EqualTo(12));
                Assert.That(report.IsClosedAndOriented, Is.True, "the skipped triangles add no edge");
                Assert.That(report.Genus, Is.EqualTo(0));
            }
            EdgeReport none = MeshStats.AnalyzeEdges(default(MeshBuffers), 0.5f, Allocator.Persistent);
            Assert.That(none.WeldTolerance, Is.EqualTo(0.5f));
            Assert.That(none.TriangleCount + none.EdgeCount + none.WeldedVertexCount, Is.EqualTo(0));
            Assert.That(none.IsClosed, Is.False);
        }

        [Test]
        public void SubMeshArea_OfRangesOutsideTheIndices_IsZero()
        {
            MeshBuffers cube = ArrayMesh.Cube(new float3(1f), float3.zero, Allocator.Persistent);
            try
            {
                cube.SubMeshes[0] = new SubMeshRange(-3, 6);
                Assert.That(MeshStats.SurfaceArea(cube, 0), Is.EqualTo(0.0), "negative start");
                cube.SubMeshes[0] = new SubMeshRange(30, 12);
                Assert.That(MeshStats.SurfaceArea(cube, 0), Is.EqualTo(0.0), "past the end");
                cube.SubMeshes[0] = new SubMeshRange(30, 6);
                Assert.That(MeshStats.SurfaceArea(cube, 0), Is.EqualTo(1.0).Within(1e-12), "the last two triangles: one face");
                Assert.That(MeshStats.SurfaceArea(cube, 1), Is.EqualTo(0.0), "no such submesh");
                Assert.That(MeshStats.SurfaceArea(cube, -1), Is.EqualTo(0.0), "no such submesh");
            }
            finally
            {
                cube.Dispose();
            }
        }

        [Test]
        public void FromBox_OfAnUnequalBox_IsTheSolidBox()
        {
            var bounds = new Aabb(new float3(-1f, 0f, 2f), new float3(1f, 3f, 7f)); // 2 x 3 x 5
            MassProperties m = MassPropertiesCalculator.FromBox(bounds, 2f);
            Assert.That(m.IsFallback, Is.True);
            Assert.That(m.Volume, Is.EqualTo(30f));
            Assert.That(m.Mass, Is.EqualTo(60f));
            Assert.That(m.CenterOfMass, Is.EqualTo(new float3(0f, 1.5f, 4.5f)));
            Assert.That(m.InertiaDiagonal.x, Is.EqualTo(60f * (9f + 25f) / 12f).Within(1e-4f));
            Assert.That(m.InertiaDiagonal.y, Is.EqualTo(60f * (25f + 4f) / 12f).Within(1e-4f));
            Assert.That(m.InertiaDiagonal.z, Is.EqualTo(60f * (4f + 9f) / 12f).Within(1e-4f));
            Assert.That(m.Inertia.c0.y + m.Inertia.c0.z + m.Inertia.c1.z, Is.EqualTo(0f));

            MassProperties empty = MassPropertiesCalculator.FromBox(Aabb.Empty, 2f);
            Assert.That(empty.IsFallback, Is.True);
            Assert.That(empty.Volume + empty.Mass, Is.EqualTo(0f));
        }

        // The corner tetrahedron (0, x, y, z): volume 1/6, centre (1/4, 1/4, 1/4), and about its centre moments 1/80
        // and every product of inertia 1/480 (the negated products: -integral of x y over the solid, + m xc yc).
        [Test]
        public void Tetrahedron_HasItsKnownInertiaTensor_WithEveryProduct()
        {
            var tetrahedron = ArrayMesh.Create(
                new[] { new float3(0f), new float3(1f, 0f, 0f), new float3(0f, 1f, 0f), new float3(0f, 0f, 1f) },
                new[] { 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3 }, Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(tetrahedron, 1f, 0f, Allocator.Persistent);
                Assert.That(m.IsFallback, Is.False);
                Assert.That(m.Volume, Is.EqualTo(1f / 6f).Within(1e-6f));
                Assert.That(math.distance(m.CenterOfMass, new float3(0.25f)), Is.LessThan(1e-6f));
                Assert.That(m.InertiaDiagonal.x, Is.EqualTo(1f / 80f).Within(1e-6f));
                Assert.That(m.InertiaDiagonal.y, Is.EqualTo(1f / 80f).Within(1e-6f));
                Assert.That(m.InertiaDiagonal.z, Is.EqualTo(1f / 80f).Within(1e-6f));
                Assert.That(m.Inertia.c0.y, Is.EqualTo(1f / 480f).Within(1e-6f), "xy");
                Assert.That(m.Inertia.c1.z, Is.EqualTo(1f / 480f).Within(1e-6f), "yz");
                Assert.That(m.Inertia.c2.x, Is.EqualTo(1f / 480f).Within(1e-6f), "zx");
                Assert.That(m.Inertia.c1.x, Is.EqualTo(m.Inertia.c0.y), "symmetric");
                Assert.That(m.Inertia.c2.y, Is.EqualTo(m.Inertia.c1.z), "symmetric");
                Assert.That(m.Inertia.c0.z, Is.EqualTo(m.Inertia.c2.x), "symmetric");
            }
            finally
            {
                tetrahedron.Dispose();
            }
        }

        [Test]
        public void ClosedMeshOfZeroVolume_FallsBackToItsBox()
        {
            // One triangle and the same triangle reversed: closed and consistently oriented, enclosing nothing.
            var flat = ArrayMesh.Create(new[] { new float3(0f), new float3(1f, 0f, 0f), new float3(0f, 1f, 0f) },
                new[] { 0, 1, 2, 0, 2, 1 }, Allocator.Persistent);
            try
            {
                Assert.That(MeshStats.AnalyzeEdges(flat, 0f, Allocator.Persistent).IsClosedAndOriented, Is.True);
                MassProperties m = MassPropertiesCalculator.Compute(flat, 1f, 0f, Allocator.Persistent);
                Assert.That(m.IsFallback, Is.True, "zero volume is no solid");
                Assert.That(m.Volume, Is.EqualTo(0f), "the flat box's volume");
            }
            finally
            {
                flat.Dispose();
            }
        }

        [Test]
        public void IntegralsBeyondFloatRange_FallBackToTheBox()
        {
            MeshBuffers huge = ArrayMesh.Cube(new float3(1e20f), float3.zero, Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(huge, 1f, 0f, Allocator.Persistent);
                Assert.That(m.IsFallback, Is.True, "a volume of 1e60 is not a float");
            }
            finally
            {
                huge.Dispose();
            }
        }

        // A cube of side 10 at density 1e36: its volume (1000) and centre are finite, its mass (1e39) and moments
        // overflow to +infinity, with no NaN among the terms. An infinite value is not the mesh's own.
        [Test]
        public void MassBeyondFloatRange_FallsBackToTheBox()
        {
            MeshBuffers box = BoxShape.Create(new float3(10f), Allocator.Persistent);
            try
            {
                MassProperties exact = MassPropertiesCalculator.FromSurface((float3*)box.Positions.GetUnsafeReadOnlyPtr(),
                    box.VertexCount, (int*)box.Indices.GetUnsafeReadOnlyPtr(), box.IndexCount, 1e36f);
                Assert.That(exact.Volume, Is.EqualTo(1000f).Within(1e-3f), "the volume is a float");
                Assert.That(float.IsPositiveInfinity(exact.Mass), Is.True, "the mass is not");
                MassProperties m = MassPropertiesCalculator.Compute(box, 1e36f, 0f, Allocator.Persistent);
                Assert.That(m.IsFallback, Is.True, "an infinite mass is no solid's");
            }
            finally
            {
                box.Dispose();
            }
        }

        // A closed box whose every mass property is a finite float, though their sum is not: volume 2.16e38 and
        // three moments of 1.3e38 each. Nothing in the fallback's contract (open, non-manifold, misoriented or of
        // non-positive volume) applies, so the values are the mesh's own.
        [Test]
        public void FiniteTermsWhoseSumOverflowsAFloat_AreTheMeshsOwn()
        {
            const float side = 6e12f;
            MeshBuffers box = BoxShape.Create(new float3(side), Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(box, 1e-25f, 0f, Allocator.Persistent);
                double volume = (double)side * side * side;
                double moment = 1e-25 * volume * side * side / 6.0;
                Assert.That(m.Volume, Is.EqualTo(volume).Within(1e-5 * volume));
                Assert.That((double)m.InertiaDiagonal.x, Is.EqualTo(moment).Within(1e-5 * moment), "a finite moment");
                Assert.That(float.IsInfinity(m.Volume + 3f * m.InertiaDiagonal.x), Is.True, "the terms' sum overflows");
                Assert.That(m.IsFallback, Is.False, "a closed, outward, positive-volume mesh");
            }
            finally
            {
                box.Dispose();
            }
        }

        [Test]
        public void EmptyOrUncreatedMesh_IsTheEmptyFallback()
        {
            var empty = new MeshBuffers(VertexLayout.PositionsOnly, 4, 4, 1, Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(empty, 1f, default(EdgeReport));
                Assert.That(m.IsFallback, Is.True);
                Assert.That(m.Volume + m.Mass, Is.EqualTo(0f));
            }
            finally
            {
                empty.Dispose();
            }
            MassProperties none = MassPropertiesCalculator.Compute(default(MeshBuffers), 1f, default(EdgeReport));
            Assert.That(none.IsFallback, Is.True);
            Assert.That(none.Volume + none.Mass, Is.EqualTo(0f));
        }
    }
}
