// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/InputField/TextInputBaseField.cs
// (TextInputBaseField<TValueType>, isDelayed).
// Written for the .NET stand-in: there is no text input element; the constructor takes only the label.
namespace UnityEngine.UIElements
{
    /// <summary>A field edited as text.</summary>
    public abstract class TextInputBaseField<TValueType> : BaseField<TValueType>
    {
        internal TextInputBaseField(string label) : base(label, null) {}

        public bool isDelayed { get; set; }
    }
}
