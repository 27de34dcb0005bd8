// The problems the Destructible inspector warns about: an unreadable or missing mesh, non-uniform scale, no collider.
using System.Collections.Generic;
using RealtimeDestruction.Core;
using Unity.Mathematics;
using UnityEngine;

namespace RealtimeDestruction.Editor
{
    /// <summary>
    /// Finds what keeps a <see cref="Destructible"/> from breaking, or makes it break differently than expected, as
    /// sentences for the inspector: no mesh, a mesh that is not readable (Read/Write off), a non-uniform scale, no
    /// Collider while it should break on collision.
    /// </summary>
    public static class DestructibleChecks
    {
        /// <summary>Relative difference between the largest and smallest axis scale above which the scale counts
        /// as non-uniform.</summary>
        public const float ScaleTolerance = 1e-3f;

        /// <summary>The warnings for <paramref name="destructible"/>, each a sentence naming the object; empty when
        /// nothing is wrong.</summary>
        public static List<string> Warnings(Destructible destructible)
        {
            var warnings = new List<string>();
            if (destructible == null)
                return warnings;
            string name = "'" + destructible.name + "'";
            Mesh mesh = destructible.TryGetComponent(out MeshFilter filter) ? filter.sharedMesh : null;
            if (mesh == null)
                warnings.Add(name + " has no mesh: its MeshFilter is empty, so there is nothing to break.");
            else if (!mesh.isReadable)
                warnings.Add("The mesh '" + mesh.name + "' of " + name + " is not readable: enable Read/Write in its " +
                             "import settings, or the object cannot break.");

            Vector3 scale = AxisScales(destructible.transform);
            float min = Mathf.Min(scale.x, Mathf.Min(scale.y, scale.z));
            float max = Mathf.Max(scale.x, Mathf.Max(scale.y, scale.z));
            if (max > 0f && (max - min) > ScaleTolerance * max)
                warnings.Add(name + " has a non-uniform scale (" + ResponseText.Number(scale.x, 3) + ", " +
                             ResponseText.Number(scale.y, 3) + ", " + ResponseText.Number(scale.z, 3) + "): it breaks, " +
                             "but the cuts are planned in the mesh's own space, so fragments stretch with the object and " +
                             "the minimum fragment size is applied at the mean scale.");

            if (destructible.BreakOnCollision && !destructible.TryGetComponent(out Collider _))
                warnings.Add(name + " has no Collider, so collisions cannot break it (Break On Collision needs a " +
                             "Collider, and a Rigidbody on it or on what hits it).");
            return warnings;
        }

        /// <summary>World-space length of each local axis of <paramref name="transform"/> (its lossy scale, without
        /// the sign).</summary>
        public static Vector3 AxisScales(Transform transform)
        {
            float4x4 m = transform.localToWorldMatrix;
            return new Vector3(math.length(m.c0.xyz), math.length(m.c1.xyz), math.length(m.c2.xyz));
        }
    }
}
