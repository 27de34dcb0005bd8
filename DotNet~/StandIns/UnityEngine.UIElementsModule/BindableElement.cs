// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/BindableElement.cs (BindableElement,
// bindingPath).
// Written for the .NET stand-in: the binding itself (IBindable.binding) is left out.
namespace UnityEngine.UIElements
{
    /// <summary>An element that can be bound to a property.</summary>
    public class BindableElement : VisualElement
    {
        public string bindingPath { get; set; }
    }
}
