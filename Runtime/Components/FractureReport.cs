// What a fracture did: which object broke, where, how hard, and the fragments that replaced it.
using System.Collections.Generic;
using RealtimeDestruction.Core;
using UnityEngine;

namespace RealtimeDestruction
{
    /// <summary>
    /// Passed to <see cref="Destructible.Fractured"/> and <see cref="Destructible.OnFractured"/> after an object has
    /// broken and its fragments are in the scene. Positions and directions are in world space.
    /// </summary>
    public sealed class FractureReport
    {
        internal FractureReport(Destructible source, IReadOnlyList<Fragment> fragments, Vector3 impactPoint,
            Vector3 impactDirection, float impactSpeed, int generations, float totalMass,
            FracturePattern pattern = FracturePattern.Planes, FractureNotes notes = FractureNotes.None)
        {
            Pattern = pattern;
            Notes = notes;
            Source = source;
            Fragments = fragments;
            ImpactPoint = impactPoint;
            ImpactDirection = impactDirection;
            ImpactSpeed = impactSpeed;
            Generations = generations;
            TotalMass = totalMass;
        }

        /// <summary>The object that broke (deactivated, or destroyed at the end of the frame if it was set to be).</summary>
        public Destructible Source { get; }

        /// <summary>The fragments, each with a MeshFilter, MeshRenderer, convex MeshCollider and Rigidbody.</summary>
        public IReadOnlyList<Fragment> Fragments { get; }

        /// <summary>Where the object was hit (world space).</summary>
        public Vector3 ImpactPoint { get; }

        /// <summary>Direction of the hit into the object (world space, unit length or zero).</summary>
        public Vector3 ImpactDirection { get; }

        /// <summary>Impact speed (m/s) that caused the fracture.</summary>
        public float ImpactSpeed { get; }

        /// <summary>How the object broke: recursive planes, or Voronoi cells (as many as the plane cuts of
        /// <see cref="Generations"/> would make pieces, <see cref="ImpactResponse.VoronoiCells"/>).</summary>
        public FracturePattern Pattern { get; }

        /// <summary>Generations of cuts the fracture made (for a Voronoi fracture, the generations its cells stand for).</summary>
        public int Generations { get; }

        /// <summary>Sum of the fragments' Rigidbody masses (kg): density x world volume.</summary>
        public float TotalMass { get; }

        /// <summary>The documented fallbacks the fracture took with this object's mesh (<see cref="FractureNotes"/>): an
        /// inside-out mesh fractured as its outward self, an open mesh whose masses are estimates, parts kept together
        /// within the budget, a Voronoi section left uncapped. <see cref="FractureNotes.None"/> for a closed,
        /// outward-wound mesh.</summary>
        public FractureNotes Notes { get; }
    }
}
