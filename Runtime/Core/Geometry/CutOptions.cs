// Settings of one plane cut: tolerance, split kind, cap appearance and where caps go.
using System;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>Settings for <see cref="PlaneCut.Cut"/>. Start from <see cref="Default"/>.</summary>
    [Serializable]
    public struct CutOptions
    {
        /// <summary>
        /// Vertices no farther from the plane than this fraction of the mesh's size (a distance of exactly the
        /// tolerance included) count as on the plane (they are not moved). The size is the larger of the bounding box diagonal and the largest absolute
        /// coordinate, so meshes far from the origin keep a tolerance above float rounding. Default 1e-5.
        /// </summary>
        public float RelativeTolerance;
        public SplitMode Split;
        /// <summary>Whether to fill the cross-section. Without caps the pieces are open.</summary>
        public bool GenerateCaps;
        /// <summary>Metres of object space per unit of cap UV (a planar projection on the cut plane). Default 1.</summary>
        public float CapMetresPerUv;
        /// <summary>Added to the projected cap UVs.</summary>
        public float2 CapUvOffset;
        /// <summary>Vertex colour of cap vertices (linear RGBA), when the mesh has colours.</summary>
        public float4 CapColor;
        /// <summary>
        /// The submesh that receives cap triangles. -1 appends a new, last submesh (outputs then have one
        /// more submesh than the input); a valid index adds caps to that existing submesh, which is how the
        /// pieces of an earlier cut are cut again without adding a submesh each time.
        /// </summary>
        public int InteriorSubMesh;

        public static CutOptions Default => new CutOptions
        {
            RelativeTolerance = 1e-5f,
            Split = SplitMode.FourWay,
            GenerateCaps = true,
            CapMetresPerUv = 1f,
            CapUvOffset = float2.zero,
            CapColor = new float4(1f, 1f, 1f, 1f),
            InteriorSubMesh = -1,
        };
    }
}
