// Mirrors: UnityCsReference 2022.3 Editor/Mono/UIElements/Controls/PropertyField.cs (PropertyField(),
// PropertyField(SerializedProperty), PropertyField(SerializedProperty, string label), bindingPath, label).
// Written for the .NET stand-in: the field stores its binding path (the property's path, as in Unity) and label; no
// child controls are made.
using UnityEngine.UIElements;

namespace UnityEditor.UIElements
{
    /// <summary>The default editor control of a serialized property, once bound.</summary>
    public class PropertyField : VisualElement
    {
        public PropertyField() : this(null, null) {}

        public PropertyField(SerializedProperty property) : this(property, null) {}

        public PropertyField(SerializedProperty property, string label)
        {
            this.label = label;
            if (property == null)
                return;
            bindingPath = property.propertyPath;
        }

        public string bindingPath { get; set; }

        public string label { get; set; }
    }
}
