// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/FloatField.cs (FloatField(),
// FloatField(string label, int maxLength = kMaxValueFieldLength)).
// Written for the .NET stand-in.
namespace UnityEngine.UIElements
{
    /// <summary>A float field.</summary>
    public class FloatField : TextValueField<float>
    {
        internal const int kMaxValueFieldLength = 1000;

        public FloatField() : this((string)null) {}

        public FloatField(string label, int maxLength = kMaxValueFieldLength) : base(label) {}
    }
}
