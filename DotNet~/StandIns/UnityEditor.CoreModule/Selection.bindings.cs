// Mirrors: UnityCsReference 2022.3 Editor/Mono/Selection.bindings.cs (Selection.activeObject, Selection.objects).
// Written for the .NET stand-in: a static in-memory selection; setting objects makes its first element the active
// object, setting activeObject makes it the only selected object (as in Unity).
using UnityEngine;

namespace UnityEditor
{
    public sealed partial class Selection
    {
        static Object[] s_Objects = new Object[0];

        public static Object activeObject
        {
            get => s_Objects.Length > 0 ? s_Objects[0] : null;
            set => s_Objects = value != null ? new[] { value } : new Object[0];
        }

        public static Object[] objects
        {
            get => (Object[])s_Objects.Clone();
            set => s_Objects = value != null ? (Object[])value.Clone() : new Object[0];
        }
    }
}
