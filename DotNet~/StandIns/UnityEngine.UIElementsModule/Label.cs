// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/Label.cs (Label(), Label(string)).
// Written for the .NET stand-in.
namespace UnityEngine.UIElements
{
    /// <summary>A text label.</summary>
    public class Label : TextElement
    {
        public Label() : this(string.Empty) {}

        public Label(string text)
        {
            this.text = text;
        }
    }
}
