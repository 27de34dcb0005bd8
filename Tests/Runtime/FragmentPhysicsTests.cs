// The pure physics of fragments: mass from density and world volume, inherited and separation velocities.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Runtime
{
    public class FragmentPhysicsTests
    {
        [Test]
        public void VolumeScale_OfTrsMatrices_IsTheProductOfTheScales()
        {
            float4x4 m = float4x4.TRS(new float3(5f, -2f, 1f), quaternion.AxisAngle(math.normalize(new float3(1f, 2f, 3f)), 0.7f),
                new float3(2f, 0.5f, 3f));
            Assert.That(FragmentPhysics.VolumeScale(m), Is.EqualTo(3f).Within(1e-5f), "rotation and translation do not change volumes");
            Assert.That(FragmentPhysics.VolumeScale(new float3(2f, 0.5f, 3f)), Is.EqualTo(3f).Within(1e-6f));
            Assert.That(FragmentPhysics.VolumeScale(new float3(-2f, 0.5f, 3f)), Is.EqualTo(3f).Within(1e-6f), "a mirror keeps the volume");
            float4x4 mirrored = float4x4.Scale(new float3(-1f, 1f, 1f));
            Assert.That(FragmentPhysics.VolumeScale(mirrored), Is.EqualTo(1f).Within(1e-6f));
        }

        [Test]
        public void VolumeScale_OfASkewedHierarchy_UsesTheDeterminant()
        {
            // A child rotated 45 degrees under a parent scaled (2, 1, 1): the product is sheared; lossyScale would not
            // be exact, the determinant is (2 x 1 x 1).
            float4x4 parent = float4x4.Scale(new float3(2f, 1f, 1f));
            float4x4 child = float4x4.TRS(float3.zero, quaternion.AxisAngle(new float3(0f, 0f, 1f), math.PI / 4f), new float3(1f, 1f, 1f));
            Assert.That(FragmentPhysics.VolumeScale(math.mul(parent, child)), Is.EqualTo(2f).Within(1e-5f));
        }

        [Test]
        public void Mass_IsDensityTimesWorldVolume()
        {
            // A 0.3 m glass cube (local volume 0.027) under a scale of 2 on every axis: 8 x 0.027 m^3 x 2500 kg/m^3.
            Assert.That(FragmentPhysics.Mass(2500f, 0.027f, 8f), Is.EqualTo(540f).Within(1e-3f));
            Assert.That(FragmentPhysics.Mass(650f, 1f, -1f), Is.EqualTo(650f), "a mirrored transform still gives a positive mass");
        }

        [Test]
        public void Mass_IsClampedToWhatPhysXAccepts()
        {
            Assert.That(FragmentPhysics.Mass(2500f, 0f, 1f), Is.EqualTo(FragmentPhysics.MinMass));
            Assert.That(FragmentPhysics.Mass(2500f, -1f, 1f), Is.EqualTo(FragmentPhysics.MinMass), "inside-out volume");
            Assert.That(FragmentPhysics.Mass(float.NaN, 1f, 1f), Is.EqualTo(FragmentPhysics.MinMass));
            Assert.That(FragmentPhysics.Mass(1e6f, 1e6f, 1f), Is.EqualTo(FragmentPhysics.MaxMass));
        }

        [Test]
        public void Mass_OfFractureMassProperties_AddsUpToTheWholeObject()
        {
            // The pieces' local volumes add up to the object's, so their masses add up to density x world volume.
            DestructionProperties concrete = MaterialPresets.Concrete;
            float scale = FragmentPhysics.VolumeScale(new float3(1.5f, 2f, 0.5f));
            float[] volumes = { 0.1f, 0.25f, 0.05f, 0.6f };
            float sum = 0f;
            foreach (float v in volumes)
                sum += FragmentPhysics.Mass(concrete.Density, v, scale);
            Assert.That(sum, Is.EqualTo(concrete.Density * 1f * scale).Within(1e-2f));
        }

        [Test]
        public void Mass_OfABoxMesh_MatchesItsMassProperties()
        {
            var mesh = BoxShape.Create(new float3(0.3f, 0.3f, 0.3f), Allocator.Temp);
            try
            {
                MassProperties mass = MassPropertiesCalculator.Compute(mesh, MaterialPresets.Glass.Density, 1e-6f, Allocator.Temp);
                Assert.That(mass.IsFallback, Is.False);
                float world = FragmentPhysics.Mass(MaterialPresets.Glass.Density, mass.Volume, FragmentPhysics.VolumeScale(new float3(1f, 2f, 1f)));
                Assert.That(world, Is.EqualTo(2500f * 0.027f * 2f).Within(1e-2f));
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void InheritedVelocity_IsLinearPlusAngularCrossOffset()
        {
            float3 v = new float3(1f, 0f, 0f);
            float3 w = new float3(0f, 0f, 2f); // 2 rad/s about +z
            float3 center = new float3(10f, 0f, 0f);
            float3 point = new float3(10f, 0.5f, 0f); // 0.5 m above the centre
            float3 result = FragmentPhysics.InheritedVelocity(v, w, center, point);
            // w x r = (0, 0, 2) x (0, 0.5, 0) = (-1, 0, 0)
            Assert.That(result.x, Is.EqualTo(0f).Within(1e-6f));
            Assert.That(result.y, Is.EqualTo(0f).Within(1e-6f));
            Assert.That(FragmentPhysics.InheritedVelocity(v, float3.zero, center, point).x, Is.EqualTo(1f), "no spin: the body's velocity");
            Assert.That(FragmentPhysics.InheritedVelocity(v, w, center, center).x, Is.EqualTo(1f), "at the centre of mass: the body's velocity");
        }

        [Test]
        public void SeparationVelocity_PointsAwayFromTheImpact()
        {
            float3 s = FragmentPhysics.SeparationVelocity(float3.zero, new float3(0f, 0f, 2f), new float3(1f, 0f, 0f), 0.5f);
            Assert.That(s.z, Is.EqualTo(0.5f).Within(1e-6f));
            Assert.That(s.x, Is.EqualTo(0f));
            float3 fallback = FragmentPhysics.SeparationVelocity(float3.zero, float3.zero, new float3(3f, 0f, 0f), 0.5f);
            Assert.That(fallback.x, Is.EqualTo(0.5f).Within(1e-6f), "coincident: along the impact direction");
            Assert.That(math.lengthsq(FragmentPhysics.SeparationVelocity(float3.zero, new float3(1f, 0f, 0f), float3.zero, 0f)), Is.EqualTo(0f));
            Assert.That(math.lengthsq(FragmentPhysics.SeparationVelocity(float3.zero, new float3(1f, 0f, 0f), float3.zero, float.NaN)), Is.EqualTo(0f));
        }

        [Test]
        public void FragmentVelocity_SumsInheritedAndSeparation()
        {
            float3 result = FragmentPhysics.FragmentVelocity(new float3(0f, -3f, 0f), float3.zero, float3.zero,
                new float3(1f, 0f, 0f), float3.zero, new float3(0f, 1f, 0f), 2f);
            Assert.That(result.x, Is.EqualTo(2f).Within(1e-6f));
            Assert.That(result.y, Is.EqualTo(-3f).Within(1e-6f));
        }

        [Test]
        public void WorldSize_OfARotatedBox_IsItsWorldBounds()
        {
            float4x4 m = float4x4.TRS(new float3(3f, 0f, 0f), quaternion.AxisAngle(new float3(0f, 0f, 1f), math.PI / 2f), new float3(2f, 1f, 1f));
            float3 size = FragmentPhysics.WorldSize(new float3(1f, 0.5f, 0.25f), m);
            // x scaled by 2 then turned onto y: (0.5, 2, 0.25).
            Assert.That(size.x, Is.EqualTo(0.5f).Within(1e-5f));
            Assert.That(size.y, Is.EqualTo(2f).Within(1e-5f));
            Assert.That(size.z, Is.EqualTo(0.25f).Within(1e-5f));
        }

        [Test]
        public void IsSpawnable_RefusesFlatAndNonFiniteBounds()
        {
            Assert.That(FragmentPhysics.IsSpawnable(new float3(0.1f, 0.1f, 0.1f)), Is.True);
            Assert.That(FragmentPhysics.IsSpawnable(new float3(0.1f, 1e-5f, 0.1f)), Is.False, "flat");
            Assert.That(FragmentPhysics.IsSpawnable(new float3(float.NaN, 0.1f, 0.1f)), Is.False);
            Assert.That(FragmentPhysics.IsSpawnable(new float3(float.PositiveInfinity, 0.1f, 0.1f)), Is.False);
        }

        [Test]
        public void CanBreakAgain_NeedsGenerationsAndTwiceTheMinimumSize()
        {
            Assert.That(FragmentPhysics.CanBreakAgain(0.2f, 0.05f, 1), Is.True);
            Assert.That(FragmentPhysics.CanBreakAgain(0.09f, 0.05f, 3), Is.False, "too small for one more cut");
            Assert.That(FragmentPhysics.CanBreakAgain(0.2f, 0.05f, 0), Is.False, "no generations left");
            Assert.That(FragmentPhysics.CanBreakAgain(0f, 0f, 2), Is.False, "an empty piece");
        }
    }
}
