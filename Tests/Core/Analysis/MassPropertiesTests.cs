// Tests of MassPropertiesCalculator against solids with known mass properties, and of its open-mesh fallback.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Analysis
{
    public class MassPropertiesTests
    {
        static void AssertTensor(float3x3 actual, double[,] expected, double tolerance, string what)
        {
            for (int row = 0; row < 3; row++)
            for (int column = 0; column < 3; column++)
            {
                float3 c = column == 0 ? actual.c0 : column == 1 ? actual.c1 : actual.c2;
                float value = row == 0 ? c.x : row == 1 ? c.y : c.z;
                Assert.That((double)value, Is.EqualTo(expected[row, column]).Within(tolerance),
                    what + ": I[" + row + "," + column + "]");
            }
        }

        static double[,] Diagonal(double xx, double yy, double zz) =>
            new double[,] { { xx, 0, 0 }, { 0, yy, 0 }, { 0, 0, zz } };

        [Test]
        public void UnitCube_VolumeOneCentreHalfInertiaSixth()
        {
            MeshBuffers cube = ArrayMesh.Cube(new float3(1), float3.zero, Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(cube, 1f, 0f, Allocator.Temp);
                Assert.That(m.IsFallback, Is.False);
                Assert.That(m.Volume, Is.EqualTo(1f).Within(1e-6f));
                Assert.That(m.Mass, Is.EqualTo(1f).Within(1e-6f));
                Assert.That(math.distance(m.CenterOfMass, new float3(0.5f)), Is.LessThan(1e-6f));
                AssertTensor(m.Inertia, Diagonal(1.0 / 6, 1.0 / 6, 1.0 / 6), 1e-6, "unit cube");
            }
            finally
            {
                cube.Dispose();
            }
        }

        [Test]
        public void TranslatedBox_CentroidMovesInertiaDoesNot()
        {
            // A 2 x 3 x 4 box of density 2.5 far from the origin: m = 60, I = m (b^2 + c^2) / 12.
            var offset = new float3(1000f, -250f, 40f);
            MeshBuffers box = BoxShape.Create(new float3(2, 3, 4), Allocator.Persistent);
            try
            {
                MeshCombine.Translate(ref box, offset);
                MassProperties m = MassPropertiesCalculator.Compute(box, 2.5f, 0f, Allocator.Temp);
                Assert.That(m.IsFallback, Is.False);
                Assert.That(m.Volume, Is.EqualTo(24f).Within(1e-4f));
                Assert.That(m.Mass, Is.EqualTo(60f).Within(1e-3f));
                Assert.That(math.distance(m.CenterOfMass, offset), Is.LessThan(1e-4f));
                AssertTensor(m.Inertia, Diagonal(60.0 * (9 + 16) / 12, 60.0 * (16 + 4) / 12, 60.0 * (4 + 9) / 12), 1e-3,
                    "translated box");
                Assert.That(m.InertiaDiagonal.x, Is.EqualTo(125f).Within(1e-3f));
            }
            finally
            {
                box.Dispose();
            }
        }

        [Test]
        public void RotatedBox_HasTheRotatedTensor()
        {
            // A 4 x 2 x 1 box turned 30 degrees about z: I' = R I R^T, with products of inertia entering negated.
            MeshBuffers box = BoxShape.Create(new float3(4, 2, 1), Allocator.Persistent);
            try
            {
                double angle = Math.PI / 6, c = Math.Cos(angle), s = Math.Sin(angle);
                for (int i = 0; i < box.VertexCount; i++)
                {
                    float3 p = box.Positions[i];
                    box.Positions[i] = new float3((float)(c * p.x - s * p.y), (float)(s * p.x + c * p.y), p.z);
                }
                MassProperties m = MassPropertiesCalculator.Compute(box, 1f, 1e-6f, Allocator.Temp);
                Assert.That(m.IsFallback, Is.False);
                double mass = 8.0;
                double ixx = mass * (4 + 1) / 12, iyy = mass * (16 + 1) / 12, izz = mass * (16 + 4) / 12;
                var expected = new double[,]
                {
                    { c * c * ixx + s * s * iyy, c * s * (ixx - iyy), 0 },
                    { c * s * (ixx - iyy), s * s * ixx + c * c * iyy, 0 },
                    { 0, 0, izz },
                };
                AssertTensor(m.Inertia, expected, 1e-4, "rotated box");
                Assert.That(m.Inertia.c1.x, Is.LessThan(0f), "a box long along x turned towards +y: negative product term");
            }
            finally
            {
                box.Dispose();
            }
        }

        [Test]
        public void Icosphere_ApproachesTheSolidBall()
        {
            // Solid ball: V = 4/3 pi r^3, I = 2/5 m r^2 on every axis. Level 4 is within a few tenths of a percent.
            const float r = 0.75f;
            MeshBuffers sphere = IcosphereShape.Create(r, 4, Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(sphere, 1f, 0f, Allocator.Temp);
                Assert.That(m.IsFallback, Is.False);
                double volume = 4.0 / 3.0 * Math.PI * r * r * r;
                Assert.That((double)m.Volume, Is.EqualTo(volume).Within(0.003 * volume));
                Assert.That(math.length(m.CenterOfMass), Is.LessThan(1e-5f));
                double moment = 0.4 * volume * r * r;
                AssertTensor(m.Inertia, Diagonal(moment, moment, moment), 0.006 * moment, "ball");
            }
            finally
            {
                sphere.Dispose();
            }
        }

        [Test]
        public void Cylinder_MatchesTheSolidCylinder()
        {
            // Solid cylinder about its axis y: m r^2 / 2; across: m (3 r^2 + h^2) / 12. 128 sides: within 0.1%.
            const float r = 0.5f, h = 3f;
            MeshBuffers cylinder = CylinderShape.Create(r, h, 128, Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(cylinder, 1f, 0f, Allocator.Temp);
                Assert.That((double)m.Volume, Is.EqualTo(CylinderShape.Volume(r, h, 128)).Within(1e-5));
                double mass = m.Mass;
                AssertTensor(m.Inertia, Diagonal(mass * (3 * r * r + h * h) / 12, mass * r * r / 2, mass * (3 * r * r + h * h) / 12),
                    0.001 * mass * (3 * r * r + h * h) / 12, "cylinder");
            }
            finally
            {
                cylinder.Dispose();
            }
        }

        [Test]
        public void LShape_CentroidIsTheAreaWeightedMean()
        {
            // The L of width 2, height 3, arms 0.5: a 2 x 0.5 bar plus a 0.5 x 2.5 bar, centred on its bounds.
            MeshBuffers l = LShapePrism.Create(2f, 3f, 0.5f, 1f, Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(l, 1f, 0f, Allocator.Temp);
                double a1 = 2.0 * 0.5, a2 = 0.5 * 2.5;
                double x = (a1 * 0.0 + a2 * -0.75) / (a1 + a2);
                double y = (a1 * -1.25 + a2 * 0.25) / (a1 + a2);
                Assert.That((double)m.CenterOfMass.x, Is.EqualTo(x).Within(1e-5));
                Assert.That((double)m.CenterOfMass.y, Is.EqualTo(y).Within(1e-5));
                Assert.That((double)m.CenterOfMass.z, Is.EqualTo(0.0).Within(1e-5));
                Assert.That((double)m.Volume, Is.EqualTo(a1 + a2).Within(1e-5));
            }
            finally
            {
                l.Dispose();
            }
        }

        [Test]
        public void Density_ScalesMassAndInertiaOnly()
        {
            MeshBuffers box = BoxShape.Create(new float3(1, 2, 3), Allocator.Persistent);
            try
            {
                MassProperties light = MassPropertiesCalculator.Compute(box, 1f, 0f, Allocator.Temp);
                MassProperties heavy = MassPropertiesCalculator.Compute(box, 2400f, 0f, Allocator.Temp);
                Assert.That(heavy.Volume, Is.EqualTo(light.Volume));
                Assert.That(heavy.Mass, Is.EqualTo(light.Mass * 2400f).Within(1e-2f));
                Assert.That(heavy.CenterOfMass, Is.EqualTo(light.CenterOfMass));
                Assert.That(heavy.InertiaDiagonal.y, Is.EqualTo(light.InertiaDiagonal.y * 2400f).Within(1e-2f));
            }
            finally
            {
                box.Dispose();
            }
        }

        [Test]
        public void OpenMesh_FallsBackToTheBoundsBoxAndSaysSo()
        {
            // The cube without its last triangle: open, so the divergence theorem does not apply.
            int[] all = ArrayMesh.CubeIndices;
            var indices = new int[all.Length - 3];
            Array.Copy(all, indices, indices.Length);
            var positions = new float3[8];
            for (int i = 0; i < 8; i++)
                positions[i] = new float3(i & 1, (i >> 1) & 1, (i >> 2) & 1) * new float3(2, 1, 1) + new float3(5, 0, 0);
            MeshBuffers open = ArrayMesh.Create(positions, indices, Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(open, 3f, 0f, Allocator.Temp);
                Assert.That(m.IsFallback, Is.True);
                Assert.That(m.Volume, Is.EqualTo(2f).Within(1e-6f));
                Assert.That(m.Mass, Is.EqualTo(6f).Within(1e-6f));
                Assert.That(m.CenterOfMass, Is.EqualTo(new float3(6f, 0.5f, 0.5f)));
                AssertTensor(m.Inertia, Diagonal(6.0 * 2 / 12, 6.0 * 5 / 12, 6.0 * 5 / 12), 1e-6, "fallback box");
            }
            finally
            {
                open.Dispose();
            }
        }

        [Test]
        public void InsideOutMesh_FallsBack()
        {
            int[] flipped = ArrayMesh.CubeIndices;
            for (int t = 0; t < flipped.Length; t += 3)
            {
                int s = flipped[t + 1];
                flipped[t + 1] = flipped[t + 2];
                flipped[t + 2] = s;
            }
            var positions = new float3[8];
            for (int i = 0; i < 8; i++)
                positions[i] = new float3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
            MeshBuffers mesh = ArrayMesh.Create(positions, flipped, Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(mesh, 1f, 0f, Allocator.Temp);
                Assert.That(m.IsFallback, Is.True);
                Assert.That(m.Volume, Is.EqualTo(1f).Within(1e-6f));
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void EmptyMesh_GivesFlaggedZeros()
        {
            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, 0, 0, 0, Allocator.Persistent);
            try
            {
                MassProperties m = MassPropertiesCalculator.Compute(mesh, 1f, 1e-6f, Allocator.Temp);
                Assert.That(m.IsFallback, Is.True);
                Assert.That(m.Volume, Is.EqualTo(0f));
                Assert.That(m.Mass, Is.EqualTo(0f));
                Assert.That(m.CenterOfMass, Is.EqualTo(float3.zero));
                Assert.That(m.InertiaDiagonal, Is.EqualTo(float3.zero));
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public unsafe void FromSurface_InsideOut_GivesNegativeVolume()
        {
            int[] flipped = ArrayMesh.CubeIndices;
            for (int t = 0; t < flipped.Length; t += 3)
            {
                int s = flipped[t + 1];
                flipped[t + 1] = flipped[t + 2];
                flipped[t + 2] = s;
            }
            var positions = new float3[8];
            for (int i = 0; i < 8; i++)
                positions[i] = new float3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
            fixed (float3* p = positions)
            fixed (int* idx = flipped)
            {
                MassProperties m = MassPropertiesCalculator.FromSurface(p, 8, idx, flipped.Length, 1f);
                Assert.That(m.Volume, Is.EqualTo(-1f).Within(1e-6f));
                Assert.That(math.distance(m.CenterOfMass, new float3(0.5f)), Is.LessThan(1e-6f));
                Assert.That(m.IsFallback, Is.False);
            }
        }

        [Test]
        public void TwoDisjointCubes_CombineLikeTwoBodies()
        {
            // Cubes of side 1 centred at x = 0 and x = 3: centroid x = 1.5, Iyy = 2 (1/6) + 2 (1.5^2) = 14/3.
            MeshBuffers a = BoxShape.Create(new float3(1), Allocator.Persistent);
            MeshBuffers b = BoxShape.Create(new float3(1), Allocator.Persistent);
            MeshBuffers both = default;
            try
            {
                MeshCombine.Translate(ref b, new float3(3, 0, 0));
                both = MeshCombine.Merge(a, b, Allocator.Persistent);
                MassProperties m = MassPropertiesCalculator.Compute(both, 1f, 0f, Allocator.Temp);
                Assert.That(m.IsFallback, Is.False);
                Assert.That(m.Volume, Is.EqualTo(2f).Within(1e-6f));
                Assert.That(math.distance(m.CenterOfMass, new float3(1.5f, 0, 0)), Is.LessThan(1e-6f));
                AssertTensor(m.Inertia, Diagonal(2.0 / 6, 2.0 / 6 + 2 * 2.25, 2.0 / 6 + 2 * 2.25), 1e-5, "two cubes");
            }
            finally
            {
                a.Dispose();
                b.Dispose();
                both.Dispose();
            }
        }
    }
}
