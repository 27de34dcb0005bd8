// The Rigidbody members Unity 6 renamed, behind one switch so the rest of the package compiles on 2022.3 and 6.
using UnityEngine;

namespace RealtimeDestruction
{
    /// <summary>Rigidbody.velocity (2022.3) / Rigidbody.linearVelocity (Unity 6, where velocity is obsolete).</summary>
    static class PhysicsCompat
    {
        public static Vector3 GetLinearVelocity(Rigidbody body)
        {
#if UNITY_6000_0_OR_NEWER
            return body.linearVelocity;
#else
            return body.velocity;
#endif
        }

        public static void SetLinearVelocity(Rigidbody body, Vector3 velocity)
        {
#if UNITY_6000_0_OR_NEWER
            body.linearVelocity = velocity;
#else
            body.velocity = velocity;
#endif
        }
    }
}
