// Every procedural shape is well formed, closed, outward-wound and has its closed-form volume and area.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Analysis
{
    public class ShapeTests
    {
        public enum Shape
        {
            Box,
            BoxTwoSubMeshes,
            UvSphere,
            UvSphereCoarse,
            Icosahedron,
            Icosphere3,
            Cylinder,
            Torus,
            BoxWithHole,
            LShape,
            UShape,
            Star,
            TwoCubes,
        }

        struct Expected
        {
            public double Volume, Area;
            public int Genus, Components;
        }

        static MeshBuffers Create(Shape shape, out Expected expected)
        {
            expected = new Expected { Genus = 0, Components = 1 };
            switch (shape)
            {
                case Shape.Box:
                {
                    var size = new float3(1, 2, 3);
                    expected.Volume = BoxShape.Volume(size);
                    expected.Area = BoxShape.SurfaceArea(size);
                    return BoxShape.Create(size, Allocator.Persistent);
                }
                case Shape.BoxTwoSubMeshes:
                {
                    var size = new float3(0.5f, 0.25f, 4f);
                    expected.Volume = BoxShape.Volume(size);
                    expected.Area = BoxShape.SurfaceArea(size);
                    return BoxShape.CreateWithAlternatingSubMeshes(size, Allocator.Persistent);
                }
                case Shape.UvSphere:
                    expected.Volume = UvSphereShape.Volume(1.5f, 32, 16);
                    expected.Area = UvSphereShape.SurfaceArea(1.5f, 32, 16);
                    return UvSphereShape.Create(1.5f, 32, 16, Allocator.Persistent);
                case Shape.UvSphereCoarse:
                    expected.Volume = UvSphereShape.Volume(1f, 3, 2);
                    expected.Area = UvSphereShape.SurfaceArea(1f, 3, 2);
                    return UvSphereShape.Create(1f, 3, 2, Allocator.Persistent);
                case Shape.Icosahedron:
                    expected.Volume = IcosphereShape.IcosahedronVolume(2f);
                    expected.Area = IcosphereShape.IcosahedronSurfaceArea(2f);
                    return IcosphereShape.Create(2f, 0, Allocator.Persistent);
                case Shape.Icosphere3:
                    // No closed form beyond level 0: the inscribed polyhedron is a little smaller than the sphere.
                    expected.Volume = double.NaN;
                    expected.Area = double.NaN;
                    return IcosphereShape.Create(1f, 3, Allocator.Persistent);
                case Shape.Cylinder:
                    expected.Volume = CylinderShape.Volume(0.5f, 2f, 24);
                    expected.Area = CylinderShape.SurfaceArea(0.5f, 2f, 24);
                    return CylinderShape.Create(0.5f, 2f, 24, Allocator.Persistent);
                case Shape.Torus:
                    expected.Volume = TorusShape.Volume(1f, 0.25f, 32, 12);
                    expected.Area = TorusShape.SurfaceArea(1f, 0.25f, 32, 12);
                    expected.Genus = 1;
                    return TorusShape.Create(1f, 0.25f, 32, 12, Allocator.Persistent);
                case Shape.BoxWithHole:
                {
                    var size = new float3(2f, 1f, 1.5f);
                    var hole = new float2(1f, 0.5f);
                    expected.Volume = BoxWithHoleShape.Volume(size, hole);
                    expected.Area = BoxWithHoleShape.SurfaceArea(size, hole);
                    expected.Genus = 1;
                    return BoxWithHoleShape.Create(size, hole, Allocator.Persistent);
                }
                case Shape.LShape:
                    expected.Volume = LShapePrism.Volume(2f, 3f, 0.5f, 1f);
                    expected.Area = LShapePrism.SurfaceArea(2f, 3f, 0.5f, 1f);
                    return LShapePrism.Create(2f, 3f, 0.5f, 1f, Allocator.Persistent);
                case Shape.UShape:
                    expected.Volume = UShapePrism.Volume(3f, 2f, 0.5f, 1f);
                    expected.Area = UShapePrism.SurfaceArea(3f, 2f, 0.5f, 1f);
                    return UShapePrism.Create(3f, 2f, 0.5f, 1f, Allocator.Persistent);
                case Shape.Star:
                    expected.Volume = StarPrism.Volume(5, 1f, 0.4f, 0.5f);
                    expected.Area = StarPrism.SurfaceArea(5, 1f, 0.4f, 0.5f);
                    return StarPrism.Create(5, 1f, 0.4f, 0.5f, Allocator.Persistent);
                default:
                {
                    MeshBuffers a = BoxShape.Create(new float3(1), Allocator.Persistent);
                    MeshBuffers b = BoxShape.Create(new float3(1), Allocator.Persistent);
                    try
                    {
                        MeshCombine.Translate(ref b, new float3(3, 0, 0));
                        expected.Volume = 2.0;
                        expected.Area = 12.0;
                        expected.Components = 2;
                        return MeshCombine.Merge(a, b, Allocator.Persistent);
                    }
                    finally
                    {
                        a.Dispose();
                        b.Dispose();
                    }
                }
            }
        }

        [Test]
        public void Shape_IsWellFormed([Values] Shape shape)
        {
            MeshBuffers mesh = Create(shape, out _);
            try
            {
                MeshAssert.IsWellFormed(mesh, shape.ToString());
                Assert.That(mesh.Layout, Is.EqualTo(VertexLayout.Create(true, true, false, 1, 2)));
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void Shape_IsClosedAndOrientedWithExactWelding([Values] Shape shape)
        {
            MeshBuffers mesh = Create(shape, out Expected expected);
            try
            {
                // Tolerance 0: seam duplicates must be bit-identical, not merely close.
                EdgeReport report = MeshAssert.IsClosedAndOriented(mesh, 0f, shape.ToString());
                Assert.That(report.Components, Is.EqualTo(expected.Components));
                Assert.That(report.Genus, Is.EqualTo(expected.Genus));
                Assert.That(report.UsedVertexCount, Is.EqualTo(report.WeldedVertexCount), "no unused positions");
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void Shape_VolumeAndArea_MatchTheClosedForm([Values] Shape shape)
        {
            MeshBuffers mesh = Create(shape, out Expected expected);
            try
            {
                double volume = MeshStats.SignedVolume(mesh);
                double area = MeshStats.SurfaceArea(mesh);
                Assert.That(volume, Is.GreaterThan(0.0), "outward winding gives a positive volume");
                if (!double.IsNaN(expected.Volume))
                {
                    Assert.That(volume, Is.EqualTo(expected.Volume).Within(1e-5 * expected.Volume), "volume");
                    Assert.That(area, Is.EqualTo(expected.Area).Within(1e-5 * expected.Area), "area");
                }
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void Shape_NormalsFaceTheWayTheWindingDoes([Values] Shape shape)
        {
            MeshBuffers mesh = Create(shape, out _);
            try
            {
                MeshAssert.NormalsAgreeWithWinding(mesh, shape.ToString());
            }
            finally
            {
                mesh.Dispose();
            }
        }

        // The icosahedron is left out: its faces span 72 degrees of longitude, so a corner's tangent (the
        // sphere's +u direction there) can be at right angles to the flat face's UV gradient.
        static readonly Shape[] s_FinelyTessellated =
        {
            Shape.Box, Shape.BoxTwoSubMeshes, Shape.UvSphere, Shape.UvSphereCoarse, Shape.Icosphere3, Shape.Cylinder,
            Shape.Torus, Shape.BoxWithHole, Shape.LShape, Shape.UShape, Shape.Star, Shape.TwoCubes,
        };

        [TestCaseSource(nameof(s_FinelyTessellated))]
        public void Shape_TangentsFollowTheUvs(Shape shape)
        {
            MeshBuffers mesh = Create(shape, out _);
            try
            {
                MeshAssert.TangentsFollowUvs(mesh, shape.ToString());
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void Box_HasUnitysCubeLayout()
        {
            MeshBuffers box = BoxShape.Create(new float3(1), Allocator.Persistent);
            try
            {
                Assert.That(box.VertexCount, Is.EqualTo(24));
                Assert.That(box.IndexCount, Is.EqualTo(36));
                Assert.That(box.SubMeshCount, Is.EqualTo(1));
                EdgeReport report = MeshStats.AnalyzeEdges(box, 0f, Allocator.Temp);
                Assert.That(report.WeldedVertexCount, Is.EqualTo(8));
                Assert.That(report.EdgeCount, Is.EqualTo(18));
            }
            finally
            {
                box.Dispose();
            }
        }

        [Test]
        public void BoxWithAlternatingSubMeshes_HasTwoSubMeshesOfSixTriangles()
        {
            MeshBuffers box = BoxShape.CreateWithAlternatingSubMeshes(new float3(1), Allocator.Persistent);
            try
            {
                Assert.That(box.SubMeshCount, Is.EqualTo(2));
                Assert.That(box.SubMeshes[0], Is.EqualTo(new SubMeshRange(0, 18)));
                Assert.That(box.SubMeshes[1], Is.EqualTo(new SubMeshRange(18, 18)));
                // Submesh 0 holds the faces whose normals point along +x, +y or +z.
                int stride = box.Layout.Stride, offset = box.Layout.NormalOffset;
                for (int i = 0; i < box.IndexCount; i++)
                {
                    int v = box.Indices[i];
                    float sum = box.Attributes[v * stride + offset] + box.Attributes[v * stride + offset + 1] +
                                box.Attributes[v * stride + offset + 2];
                    Assert.That(sum, Is.EqualTo(i < 18 ? 1f : -1f));
                }
            }
            finally
            {
                box.Dispose();
            }
        }

        [TestCase(0)]
        [TestCase(1)]
        [TestCase(2)]
        [TestCase(3)]
        [TestCase(4)]
        [TestCase(5)]
        public void Icosphere_HasTwentyTimesFourToTheNTriangles_AllOnTheSphere(int level)
        {
            MeshBuffers sphere = IcosphereShape.Create(2f, level, Allocator.Persistent);
            try
            {
                Assert.That(sphere.IndexCount / 3, Is.EqualTo(20 * (1 << (2 * level))));
                Assert.That(IcosphereShape.TriangleCount(level), Is.EqualTo(sphere.IndexCount / 3));
                float worst = 0f;
                for (int i = 0; i < sphere.VertexCount; i++)
                    worst = math.max(worst, math.abs(math.length(sphere.Positions[i]) - 2f));
                Assert.That(worst, Is.LessThan(1e-5f));
                EdgeReport report = MeshStats.AnalyzeEdges(sphere, 0f, Allocator.Temp);
                Assert.That(report.IsClosedAndOriented, Is.True);
                // Euler: V - E + F = 2 with E = 3F/2, so the welded vertex count is F/2 + 2.
                Assert.That(report.WeldedVertexCount, Is.EqualTo(sphere.IndexCount / 6 + 2));
            }
            finally
            {
                sphere.Dispose();
            }
        }

        [Test]
        public void Icosphere5_IsTheBenchmarkMeshAndApproachesTheSphere()
        {
            MeshBuffers sphere = IcosphereShape.Create(1f, 5, Allocator.Persistent);
            try
            {
                Assert.That(sphere.IndexCount / 3, Is.EqualTo(20480));
                double ball = 4.0 / 3.0 * Math.PI;
                double volume = MeshStats.SignedVolume(sphere);
                Assert.That(volume, Is.LessThan(ball));
                Assert.That(volume, Is.GreaterThan(ball * 0.998));
                double area = MeshStats.SurfaceArea(sphere);
                Assert.That(area, Is.LessThan(4.0 * Math.PI));
                Assert.That(area, Is.GreaterThan(4.0 * Math.PI * 0.998));
                MeshAssert.IsWellFormed(sphere, "icosphere 5");
                MeshAssert.TangentsFollowUvs(sphere, "icosphere 5");
            }
            finally
            {
                sphere.Dispose();
            }
        }

        [Test]
        public void ClosedForms_TendToTheSmoothSolids()
        {
            // Relative error of an inscribed polyhedron: of the order of the squared angular step.
            Assert.That(UvSphereShape.Volume(1f, 2048, 1024), Is.EqualTo(4.0 / 3.0 * Math.PI).Within(1e-4));
            Assert.That(UvSphereShape.SurfaceArea(1f, 2048, 1024), Is.EqualTo(4.0 * Math.PI).Within(1e-4));
            Assert.That(TorusShape.Volume(2f, 0.5f, 4096, 4096), Is.EqualTo(2.0 * Math.PI * Math.PI * 2.0 * 0.25).Within(1e-5));
            Assert.That(TorusShape.SurfaceArea(2f, 0.5f, 4096, 4096), Is.EqualTo(4.0 * Math.PI * Math.PI * 2.0 * 0.5).Within(1e-4));
            Assert.That(CylinderShape.Volume(1f, 2f, 100000), Is.EqualTo(2.0 * Math.PI).Within(1e-6));
        }

        [Test]
        public void UvSphere_VertexAndTriangleCounts()
        {
            MeshBuffers sphere = UvSphereShape.Create(1f, 8, 4, Allocator.Persistent);
            try
            {
                Assert.That(sphere.VertexCount, Is.EqualTo(2 * 8 + 3 * 9));
                Assert.That(sphere.IndexCount, Is.EqualTo(3 * 2 * 8 * 3));
            }
            finally
            {
                sphere.Dispose();
            }
        }

        [Test]
        public void Prism_AcceptsAClockwiseProfile()
        {
            var profile = new NativeArray<float2>(4, Allocator.Persistent);
            MeshBuffers prism = default;
            try
            {
                profile[0] = new float2(0, 0);
                profile[1] = new float2(0, 1);
                profile[2] = new float2(2, 1);
                profile[3] = new float2(2, 0);
                prism = PrismShape.Create(profile, 3f, Allocator.Persistent);
                Assert.That(MeshStats.SignedVolume(prism), Is.EqualTo(6.0).Within(1e-9));
                MeshAssert.IsClosedAndOriented(prism, 0f, "clockwise prism");
            }
            finally
            {
                profile.Dispose();
                prism.Dispose();
            }
        }

        [Test]
        public void Prism_SelfIntersectingProfile_Throws()
        {
            var profile = new NativeArray<float2>(4, Allocator.Persistent);
            try
            {
                // A bow tie.
                profile[0] = new float2(0, 0);
                profile[1] = new float2(1, 1);
                profile[2] = new float2(1, 0);
                profile[3] = new float2(0, 1);
                Assert.Throws<ArgumentException>(() => PrismShape.Create(profile, 1f, Allocator.Persistent).Dispose());
            }
            finally
            {
                profile.Dispose();
            }
        }

        [Test]
        public void Shapes_RejectBadParameters()
        {
            Assert.Throws<ArgumentException>(() => BoxShape.Create(new float3(1, 0, 1), Allocator.Persistent).Dispose());
            Assert.Throws<ArgumentException>(() => BoxShape.Create(new float3(1, float.NaN, 1), Allocator.Persistent).Dispose());
            Assert.Throws<ArgumentException>(() => UvSphereShape.Create(1f, 2, 4, Allocator.Persistent).Dispose());
            Assert.Throws<ArgumentException>(() => IcosphereShape.Create(1f, -1, Allocator.Persistent).Dispose());
            Assert.Throws<ArgumentException>(() => IcosphereShape.Create(1f, 10, Allocator.Persistent).Dispose());
            Assert.Throws<ArgumentException>(() => CylinderShape.Create(-1f, 1f, 8, Allocator.Persistent).Dispose());
            Assert.Throws<ArgumentException>(() => TorusShape.Create(1f, 1f, 8, 8, Allocator.Persistent).Dispose());
            Assert.Throws<ArgumentException>(() => BoxWithHoleShape.Create(new float3(1), new float2(1, 0.5f), Allocator.Persistent).Dispose());
            Assert.Throws<ArgumentException>(() => LShapePrism.Create(1f, 1f, 1f, 1f, Allocator.Persistent).Dispose());
            Assert.Throws<ArgumentException>(() => UShapePrism.Create(1f, 1f, 0.5f, 1f, Allocator.Persistent).Dispose());
            Assert.Throws<ArgumentException>(() => StarPrism.Create(2, 1f, 0.5f, 1f, Allocator.Persistent).Dispose());
        }

        [Test]
        public void Merge_DifferentLayouts_Throws()
        {
            MeshBuffers box = BoxShape.Create(new float3(1), Allocator.Persistent);
            MeshBuffers plain = ArrayMesh.Cube(new float3(1), float3.zero, Allocator.Persistent);
            try
            {
                Assert.Throws<ArgumentException>(() => MeshCombine.Merge(box, plain, Allocator.Persistent).Dispose());
            }
            finally
            {
                box.Dispose();
                plain.Dispose();
            }
        }

        [Test]
        public void Merge_KeepsSubMeshesApartAndOffsetsIndices()
        {
            MeshBuffers two = BoxShape.CreateWithAlternatingSubMeshes(new float3(1), Allocator.Persistent);
            MeshBuffers one = BoxShape.Create(new float3(1), Allocator.Persistent);
            MeshBuffers merged = default;
            try
            {
                MeshCombine.Translate(ref one, new float3(0, 5, 0));
                merged = MeshCombine.Merge(two, one, Allocator.Persistent);
                Assert.That(merged.VertexCount, Is.EqualTo(48));
                Assert.That(merged.SubMeshCount, Is.EqualTo(2));
                Assert.That(merged.SubMeshes[0], Is.EqualTo(new SubMeshRange(0, 18 + 36)));
                Assert.That(merged.SubMeshes[1], Is.EqualTo(new SubMeshRange(54, 18)));
                Assert.That(merged.Attributes.Length, Is.EqualTo(48 * merged.Layout.Stride));
                Assert.That(merged.Positions[24], Is.EqualTo(one.Positions[0]));
                Assert.That(merged.Indices[18], Is.EqualTo(one.Indices[0] + 24));
                Assert.That(MeshStats.SignedVolume(merged), Is.EqualTo(2.0).Within(1e-9));
                EdgeReport report = MeshAssert.IsClosedAndOriented(merged, 0f, "merged");
                Assert.That(report.Components, Is.EqualTo(2));
            }
            finally
            {
                two.Dispose();
                one.Dispose();
                merged.Dispose();
            }
        }
    }
}
