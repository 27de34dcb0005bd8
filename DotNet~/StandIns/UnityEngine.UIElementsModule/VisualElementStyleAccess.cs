// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/VisualElementStyleAccess.cs (style, the inline
// IStyle of an element).
// Written for the .NET stand-in: the inline values are stored, nothing is computed from them.
namespace UnityEngine.UIElements
{
    public partial class VisualElement
    {
        InlineStyle m_InlineStyle;

        public IStyle style => m_InlineStyle ?? (m_InlineStyle = new InlineStyle());

        sealed class InlineStyle : IStyle
        {
            public StyleColor color { get; set; }
            public StyleEnum<FlexDirection> flexDirection { get; set; }
            public StyleFloat flexGrow { get; set; }
            public StyleLength height { get; set; }
            public StyleLength minWidth { get; set; }
            public StyleLength width { get; set; }
        }
    }
}
