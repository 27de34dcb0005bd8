// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Renderer/UIRMeshGenerationContext.cs
// (MeshGenerationContext: visualElement, painter2D).
// Written for the .NET stand-in: made only by the internal constructor (tests); the painter records its paths.
namespace UnityEngine.UIElements
{
    /// <summary>What an element's generateVisualContent callback draws with.</summary>
    public class MeshGenerationContext
    {
        Painter2D m_Painter2D;

        internal MeshGenerationContext(VisualElement visualElement)
        {
            this.visualElement = visualElement;
        }

        public VisualElement visualElement { get; }

        public Painter2D painter2D => m_Painter2D ?? (m_Painter2D = new Painter2D());
    }
}
