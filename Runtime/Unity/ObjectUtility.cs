// Destroying engine objects the package created, in Play Mode and in Edit Mode alike.
using UnityEngine;

namespace RealtimeDestruction
{
    static class ObjectUtility
    {
        /// <summary>Object.Destroy in Play Mode; Object.DestroyImmediate in Edit Mode, where Destroy is not allowed.
        /// Null is ignored.</summary>
        public static void Destroy(Object target)
        {
            if (target == null)
                return;
            if (Application.isPlaying)
                Object.Destroy(target);
            else
                Object.DestroyImmediate(target);
        }
    }
}
