// Volume, mass, centre of mass and inertia tensor of a solid mesh, as a blittable value.
using System;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Mass properties of a solid of uniform density, in the mesh's local space and units: volume in units cubed,
    /// <see cref="Mass"/> = density x volume (kilograms when the density is in kg per unit cubed), the centre of mass,
    /// and the inertia tensor about the centre of mass along the local axes (mass x units squared),
    /// I = integral of density (|r|^2 E - r r^T) over the solid, so the diagonal holds the moments and the off-diagonal
    /// terms are the negated products of inertia. A unit cube of density 1 has a diagonal of 1/6.
    /// Made by <see cref="MassPropertiesCalculator"/>.
    /// </summary>
    [Serializable]
    public struct MassProperties
    {
        /// <summary>Volume of the solid (units cubed); &gt;= 0 from <see cref="MassPropertiesCalculator.Compute"/>.</summary>
        public float Volume;
        /// <summary>Density x <see cref="Volume"/>.</summary>
        public float Mass;
        /// <summary>Centre of mass in the mesh's local space.</summary>
        public float3 CenterOfMass;
        /// <summary>Inertia tensor about <see cref="CenterOfMass"/>, symmetric, along the local axes.</summary>
        public float3x3 Inertia;
        /// <summary>
        /// True when the values are not the mesh's own: the mesh was open, non-manifold, inconsistently oriented or
        /// of non-positive volume, and the values are those of the solid box of its bounds
        /// (<see cref="MassPropertiesCalculator.FromBox"/>).
        /// </summary>
        public bool IsFallback;

        /// <summary>The diagonal of <see cref="Inertia"/>: the moments about the local axes through the centre of mass.</summary>
        public float3 InertiaDiagonal => new float3(Inertia.c0.x, Inertia.c1.y, Inertia.c2.z);
    }
}
