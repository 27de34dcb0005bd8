// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/VisualElementTooltip.cs (tooltip).
// Written for the .NET stand-in.
namespace UnityEngine.UIElements
{
    public partial class VisualElement
    {
        public string tooltip { get; set; } = string.Empty;
    }
}
