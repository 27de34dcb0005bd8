// Where the colour of a fragment's cut faces comes from.
namespace RealtimeDestruction
{
    /// <summary>How <see cref="DestructionMaterial"/> colours the interior (cap) faces of fragments.</summary>
    public enum CapColorMode
    {
        /// <summary>The average colour of the object's own material: its main texture (_BaseMap or _MainTex)
        /// averaged in linear light, times its base colour (_BaseColor or _Color). Computed once per material.</summary>
        SampledFromMaterial = 0,
        /// <summary>The fixed <see cref="DestructionMaterialSettings.CapColor"/>.</summary>
        Fixed = 1,
    }
}
