// Mirrors: UnityCsReference 2022.3 Modules/Physics/Managed/Dynamics.cs (RigidbodyInterpolation,
// CollisionDetectionMode, Collision: relativeVelocity, impulse, contactCount, GetContact).
// Written for the .NET stand-in: nothing is simulated, so the engine never makes a Collision; tests and tools can
// build one with the internal constructor.
using System;

namespace UnityEngine
{
    public enum RigidbodyInterpolation
    {
        None = 0,
        Interpolate = 1,
        Extrapolate = 2
    }

    public enum CollisionDetectionMode
    {
        Discrete = 0,
        Continuous = 1,
        ContinuousDynamic = 2,
        ContinuousSpeculative = 3
    }

    /// <summary>What OnCollisionEnter receives: the other body, the relative velocity, the impulse and the contacts.</summary>
    public partial class Collision
    {
        readonly Vector3 m_RelativeVelocity;
        readonly Vector3 m_Impulse;
        readonly ContactPoint[] m_Contacts;

        internal Collision(Vector3 relativeVelocity, Vector3 impulse, ContactPoint[] contacts)
        {
            m_RelativeVelocity = relativeVelocity;
            m_Impulse = impulse;
            m_Contacts = contacts ?? Array.Empty<ContactPoint>();
        }

        /// <summary>Sum of the contact impulses (N s) that resolved the collision in this step.</summary>
        public Vector3 impulse => m_Impulse;

        /// <summary>Velocity of the two bodies relative to each other (m/s).</summary>
        public Vector3 relativeVelocity => m_RelativeVelocity;

        public int contactCount => m_Contacts.Length;

        /// <summary>Contact <paramref name="index"/>, without allocating.</summary>
        public ContactPoint GetContact(int index)
        {
            if (index < 0 || index >= m_Contacts.Length)
                throw new ArgumentOutOfRangeException(nameof(index), $"Cannot get contact at index {index}. There are {m_Contacts.Length} contact(s).");
            return m_Contacts[index];
        }
    }
}
