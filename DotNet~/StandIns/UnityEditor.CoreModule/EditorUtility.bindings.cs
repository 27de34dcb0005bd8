// Mirrors: UnityCsReference 2022.3 Editor/Mono/EditorUtility.bindings.cs (DisplayDialog(string, string, string,
// string), DisplayDialog(string, string, string), SetDirty(Object)).
// Written for the .NET stand-in: there is no user, so DisplayDialog answers cancel (false) unless the internal
// DialogAnswer is set; SetDirty counts.
using UnityEngine;

namespace UnityEditor
{
    public partial class EditorUtility
    {
        /// <summary>What DisplayDialog returns (stand-in helper; false = cancel).</summary>
        internal static bool DialogAnswer { get; set; }

        /// <summary>How many times SetDirty was called (stand-in helper).</summary>
        internal static int DirtyCount;

        public static bool DisplayDialog(string title, string message, string ok, string cancel) => DialogAnswer;

        public static bool DisplayDialog(string title, string message, string ok) => DisplayDialog(title, message, ok, "");

        public static void SetDirty(Object target)
        {
            if (target == null)
                throw new System.ArgumentNullException(nameof(target));
            DirtyCount++;
        }
    }
}
