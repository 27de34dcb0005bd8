// What a fracture knows about one piece besides its mesh: lineage, mass properties, bounds.
using System;

namespace RealtimeDestruction.Core
{
    /// <summary>One piece of a <see cref="FractureResult"/>; its mesh is the entry of the same index in
    /// <see cref="FractureResult.Meshes"/>.</summary>
    [Serializable]
    public struct FracturePiece
    {
        /// <summary>The generation whose cut made this piece (0 for the uncut input).</summary>
        public int Generation;
        /// <summary>Identifier of this piece, stable for a given input, settings and seed.</summary>
        public int Id;
        /// <summary><see cref="Id"/> of the piece it was cut from; -1 for the input itself.</summary>
        public int Parent;
        /// <summary>Volume, mass (at <see cref="FractureSettings.Density"/>), centre of mass and inertia, local space.</summary>
        public MassProperties Mass;
        /// <summary>Local-space bounds.</summary>
        public Aabb Bounds;
    }
}
