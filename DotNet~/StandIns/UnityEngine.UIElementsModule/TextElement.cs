// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/TextElement.cs (TextElement, text).
// Written for the .NET stand-in: text is stored, never measured; the INotifyValueChanged<string> side is left out.
namespace UnityEngine.UIElements
{
    /// <summary>An element that shows text.</summary>
    public partial class TextElement : BindableElement
    {
        string m_Text = string.Empty;

        public virtual string text
        {
            get => m_Text;
            set => m_Text = value ?? string.Empty;
        }
    }
}
