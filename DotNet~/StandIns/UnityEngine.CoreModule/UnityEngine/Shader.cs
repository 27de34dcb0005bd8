// Mirrors: UnityCsReference 2022.3 Runtime/Export/Shaders/Shader.bindings.cs (Shader.PropertyToID).
// Written for the .NET stand-in: property ids are handed out per distinct name (thread-safe, stable for the process).
using System.Collections.Generic;

namespace UnityEngine
{
    /// <summary>A shader program.</summary>
    public sealed partial class Shader : Object
    {
        static readonly Dictionary<string, int> s_Ids = new Dictionary<string, int>();

        Shader()
        {
        }

        public static int PropertyToID(string name)
        {
            lock (s_Ids)
            {
                if (!s_Ids.TryGetValue(name, out int id))
                {
                    id = s_Ids.Count + 1;
                    s_Ids.Add(name, id);
                }
                return id;
            }
        }
    }
}
