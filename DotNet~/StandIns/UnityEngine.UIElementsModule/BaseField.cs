// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/InputField/BaseField.cs
// (BaseField<TValueType>(string label, VisualElement visualInput), value, SetValueWithoutNotify, label).
// Written for the .NET stand-in: setting value to a different value sends a ChangeEvent<TValueType> to the
// field's callbacks (Unity sends it only to fields in a panel).
using System.Collections.Generic;

namespace UnityEngine.UIElements
{
    /// <summary>A labelled control holding a value.</summary>
    public abstract class BaseField<TValueType> : BindableElement, INotifyValueChanged<TValueType>
    {
        TValueType m_Value;

        protected BaseField(string label, VisualElement visualInput)
        {
            this.label = label;
            if (visualInput != null)
                Add(visualInput);
        }

        public virtual TValueType value
        {
            get => m_Value;
            set
            {
                if (EqualityComparer<TValueType>.Default.Equals(m_Value, value))
                    return;
                TValueType previousValue = m_Value;
                SetValueWithoutNotify(value);
                using (ChangeEvent<TValueType> evt = ChangeEvent<TValueType>.GetPooled(previousValue, m_Value))
                    SendEvent(evt);
            }
        }

        public virtual void SetValueWithoutNotify(TValueType newValue) => m_Value = newValue;

        public string label { get; set; }
    }
}
