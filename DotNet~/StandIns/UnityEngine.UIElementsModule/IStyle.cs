// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Style/Generated/IStyle.cs (color,
// flexDirection, flexGrow, height, minWidth, width).
// Written for the .NET stand-in: only the style properties the package sets.
namespace UnityEngine.UIElements
{
    /// <summary>The inline style of an element.</summary>
    public interface IStyle
    {
        StyleColor color { get; set; }
        StyleEnum<FlexDirection> flexDirection { get; set; }
        StyleFloat flexGrow { get; set; }
        StyleLength height { get; set; }
        StyleLength minWidth { get; set; }
        StyleLength width { get; set; }
    }
}
