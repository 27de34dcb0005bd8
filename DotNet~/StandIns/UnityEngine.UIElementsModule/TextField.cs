// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/InputField/TextField.cs (TextField(),
// TextField(string label)).
// Written for the .NET stand-in.
namespace UnityEngine.UIElements
{
    /// <summary>A text field.</summary>
    public class TextField : TextInputBaseField<string>
    {
        public TextField() : this(null) {}

        public TextField(string label) : base(label)
        {
            SetValueWithoutNotify(string.Empty);
        }
    }
}
