// Mirrors: UnityCsReference 2022.3 Editor/Mono/UIElements/Bindings/BindingsInterface.cs (BindingExtensions.Bind,
// BindingExtensions.Unbind).
// Written for the .NET stand-in: Bind remembers the SerializedObject of the element (internal BoundObject) and does
// nothing else; Unbind forgets it.
using System.Runtime.CompilerServices;
using UnityEngine.UIElements;

namespace UnityEditor.UIElements
{
    public static class BindingExtensions
    {
        static readonly ConditionalWeakTable<VisualElement, SerializedObject> s_Bound = new ConditionalWeakTable<VisualElement, SerializedObject>();

        public static void Bind(this VisualElement element, SerializedObject obj)
        {
            s_Bound.Remove(element);
            if (obj != null)
                s_Bound.Add(element, obj);
        }

        public static void Unbind(this VisualElement element) => s_Bound.Remove(element);

        /// <summary>The SerializedObject <paramref name="element"/> was bound to, or null (stand-in helper).</summary>
        internal static SerializedObject BoundObject(VisualElement element) =>
            s_Bound.TryGetValue(element, out SerializedObject obj) ? obj : null;
    }
}
