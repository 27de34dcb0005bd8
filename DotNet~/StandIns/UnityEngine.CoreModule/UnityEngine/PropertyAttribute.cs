// Mirrors: UnityCsReference 2022.3 Runtime/Export/PropertyDrawer/PropertyAttribute.cs (PropertyAttribute,
// TooltipAttribute).
// Written for the .NET stand-in; only the attributes the package uses.
using System;

namespace UnityEngine
{
    [AttributeUsage(AttributeTargets.Field, Inherited = true, AllowMultiple = false)]
    public abstract class PropertyAttribute : Attribute
    {
        public int order { get; set; }
    }

    [AttributeUsage(AttributeTargets.All, Inherited = true, AllowMultiple = false)]
    public class TooltipAttribute : PropertyAttribute
    {
        public readonly string tooltip;

        public TooltipAttribute(string tooltip)
        {
            this.tooltip = tooltip;
        }
    }
}
