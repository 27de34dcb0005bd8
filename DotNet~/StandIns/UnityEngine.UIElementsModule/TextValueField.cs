// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/TextValueField.cs
// (TextValueField<TValueType>).
// Written for the .NET stand-in: no text parsing or dragging.
namespace UnityEngine.UIElements
{
    /// <summary>A numeric field edited as text.</summary>
    public abstract class TextValueField<TValueType> : TextInputBaseField<TValueType>
    {
        internal TextValueField(string label) : base(label) {}
    }
}
