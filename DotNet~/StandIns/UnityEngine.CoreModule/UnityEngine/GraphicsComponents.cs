// Mirrors: UnityCsReference 2022.3 Runtime/Export/Graphics/GraphicsComponents.bindings.cs (MeshFilter.sharedMesh,
// Light.type, Light.intensity).
// Written for the .NET stand-in: plain fields; nothing is rendered.
namespace UnityEngine
{
    /// <summary>Holds the mesh a MeshRenderer draws.</summary>
    public sealed partial class MeshFilter : Component
    {
        public Mesh sharedMesh { get; set; }
    }

    /// <summary>A light source.</summary>
    public sealed partial class Light : Behaviour
    {
        public LightType type { get; set; } = LightType.Point;
        public float intensity { get; set; } = 1F;
    }
}
