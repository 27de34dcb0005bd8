// Mirrors: UnityCsReference 2022.3 Runtime/Export/Scripting/ScriptableObject.bindings.cs (constructor,
// CreateInstance<T>).
// Written for the .NET stand-in. Deviation: no Awake/OnEnable/Reset/OnValidate message is sent; field initialisers run.
using System;

namespace UnityEngine
{
    /// <summary>Base class of data assets.</summary>
    public class ScriptableObject : Object
    {
        public ScriptableObject()
        {
        }

        internal static ScriptableObject CreateInstance(Type type) =>
            (ScriptableObject)Activator.CreateInstance(type, true);

        public static T CreateInstance<T>() where T : ScriptableObject => (T)CreateInstance(typeof(T));
    }
}
