// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/HelpBox.cs (HelpBoxMessageType;
// HelpBox(), HelpBox(string, HelpBoxMessageType), text, messageType).
// Written for the .NET stand-in.
namespace UnityEngine.UIElements
{
    public enum HelpBoxMessageType
    {
        None = 0,
        Info = 1,
        Warning = 2,
        Error = 3,
    }

    /// <summary>A box with a message and an icon.</summary>
    public class HelpBox : VisualElement
    {
        public HelpBox() : this(string.Empty, HelpBoxMessageType.None) {}

        public HelpBox(string text, HelpBoxMessageType messageType)
        {
            this.text = text;
            this.messageType = messageType;
        }

        public string text { get; set; }
        public HelpBoxMessageType messageType { get; set; }
    }
}
