// The pure physics of a new fragment: its mass from density and world volume, its inherited and separation velocity.
using Unity.Mathematics;

namespace RealtimeDestruction
{
    /// <summary>
    /// Mass and initial motion of a fragment, as pure functions (SI units, world space unless named local), used by the
    /// fragment spawner and unit-tested without Unity.
    /// <list type="bullet">
    /// <item>Mass = density x world volume; the world volume of a piece measured in the mesh's local space is its local
    /// volume times |det| of the local-to-world 3x3 (for a scale-only transform, the product of the scales).</item>
    /// <item>A fragment keeps the motion of the rigid body it was part of: velocity v + w x (c - c0) at its centre of
    /// mass c, where v, w are the body's linear and angular velocity and c0 its centre of mass; and the same angular
    /// velocity w.</item>
    /// <item>An optional separation adds a speed away from the impact point, the same for every fragment whatever its
    /// mass (a velocity change), so large and small pieces part alike.</item>
    /// </list>
    /// </summary>
    public static class FragmentPhysics
    {
        /// <summary>PhysX's smallest and largest accepted rigid-body masses (kg); masses are clamped to them.</summary>
        public const float MinMass = 1e-7f;
        public const float MaxMass = 1e9f;

        /// <summary>Pieces thinner than this (m, smallest world bounds extent) are not spawned: PhysX cannot build a
        /// convex hull from a flat or needle-like point set.</summary>
        public const float MinSpawnExtent = 5e-4f;

        /// <summary>|det| of the 3x3 part of <paramref name="localToWorld"/>: how the transform scales volumes.</summary>
        public static float VolumeScale(float4x4 localToWorld)
        {
            var linear = new float3x3(localToWorld.c0.xyz, localToWorld.c1.xyz, localToWorld.c2.xyz);
            return math.abs(math.determinant(linear));
        }

        /// <summary>|x y z| of a (lossy) scale: the volume scale of a transform without skew.</summary>
        public static float VolumeScale(float3 scale)
        {
            return math.abs(scale.x * scale.y * scale.z);
        }

        /// <summary>
        /// Mass (kg) of a piece of <paramref name="density"/> (kg/m^3) whose volume in mesh space is
        /// <paramref name="localVolume"/>, under a transform of <paramref name="volumeScale"/>; clamped to
        /// [<see cref="MinMass"/>, <see cref="MaxMass"/>] (non-finite or negative inputs give <see cref="MinMass"/>).
        /// </summary>
        public static float Mass(float density, float localVolume, float volumeScale)
        {
            float mass = density * localVolume * math.abs(volumeScale);
            if (!(mass >= MinMass))
                return MinMass;
            return math.min(mass, MaxMass);
        }

        /// <summary>Velocity of the material point <paramref name="point"/> of a rigid body moving with
        /// <paramref name="linearVelocity"/> (at its centre of mass <paramref name="bodyCenterOfMass"/>) and
        /// <paramref name="angularVelocity"/> (rad/s): v + w x (point - c0).</summary>
        public static float3 InheritedVelocity(float3 linearVelocity, float3 angularVelocity, float3 bodyCenterOfMass,
            float3 point)
        {
            return linearVelocity + math.cross(angularVelocity, point - bodyCenterOfMass);
        }

        /// <summary>
        /// Velocity change of <paramref name="speed"/> (m/s) pointing from <paramref name="impactPoint"/> to the
        /// fragment's centre <paramref name="fragmentCenter"/>; when they coincide, along
        /// <paramref name="fallbackDirection"/> (normalized; zero gives zero). A speed that is not positive gives zero.
        /// </summary>
        public static float3 SeparationVelocity(float3 impactPoint, float3 fragmentCenter, float3 fallbackDirection, float speed)
        {
            if (!(speed > 0f))
                return float3.zero;
            float3 direction = math.normalizesafe(fragmentCenter - impactPoint, math.normalizesafe(fallbackDirection));
            return direction * speed;
        }

        /// <summary><see cref="InheritedVelocity"/> plus <see cref="SeparationVelocity"/>: the fragment's initial velocity.</summary>
        public static float3 FragmentVelocity(float3 linearVelocity, float3 angularVelocity, float3 bodyCenterOfMass,
            float3 fragmentCenter, float3 impactPoint, float3 impactDirection, float separationSpeed)
        {
            return InheritedVelocity(linearVelocity, angularVelocity, bodyCenterOfMass, fragmentCenter) +
                   SeparationVelocity(impactPoint, fragmentCenter, impactDirection, separationSpeed);
        }

        /// <summary>Size of the world-space box around a local box of size <paramref name="localSize"/> under
        /// <paramref name="localToWorld"/>: |M| (component-wise absolute 3x3) times the size.</summary>
        public static float3 WorldSize(float3 localSize, float4x4 localToWorld)
        {
            float3 c0 = math.abs(localToWorld.c0.xyz), c1 = math.abs(localToWorld.c1.xyz), c2 = math.abs(localToWorld.c2.xyz);
            return c0 * localSize.x + c1 * localSize.y + c2 * localSize.z;
        }

        /// <summary>True when a piece whose world bounds have size <paramref name="worldSize"/> can get a convex
        /// collider and a body: every extent at least <see cref="MinSpawnExtent"/> and finite.</summary>
        public static bool IsSpawnable(float3 worldSize)
        {
            return math.all(worldSize >= MinSpawnExtent) && math.all(math.isfinite(worldSize));
        }

        /// <summary>
        /// True when a fragment should be destructible again: it has generations left and its size (world bounds
        /// diagonal, m) is at least twice the material's smallest fragment, so one more cut can make pieces of the
        /// smallest size.
        /// </summary>
        public static bool CanBreakAgain(float worldSize, float minFragmentSize, int generationsLeft)
        {
            return generationsLeft > 0 && worldSize >= 2f * math.max(0f, minFragmentSize) && worldSize > 0f;
        }
    }
}
