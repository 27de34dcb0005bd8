// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/Foldout.cs (Foldout(), text, value).
// Written for the .NET stand-in: children are added to the foldout itself (Unity adds them to its content
// container); value is stored without a ChangeEvent.
namespace UnityEngine.UIElements
{
    /// <summary>A collapsible section.</summary>
    public class Foldout : BindableElement, INotifyValueChanged<bool>
    {
        bool m_Value = true;

        public Foldout()
        {
        }

        public string text { get; set; }

        public bool value
        {
            get => m_Value;
            set => m_Value = value;
        }

        public void SetValueWithoutNotify(bool newValue) => m_Value = newValue;
    }
}
