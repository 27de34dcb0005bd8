// Marks a GameObject made by a fracture: owns its generated mesh, remembers its piece, and expires after its lifetime.
using RealtimeDestruction.Core;
using UnityEngine;

namespace RealtimeDestruction
{
    /// <summary>
    /// A fragment spawned by <see cref="Destructible"/>. It owns the mesh generated for it (destroyed with it or when it
    /// goes back to the pool), knows the <see cref="FracturePiece"/> it was made from, and returns itself to the
    /// <see cref="FragmentPool"/> when its lifetime ends. Added by the package; not meant to be added by hand.
    /// </summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("")]
    public sealed class Fragment : MonoBehaviour
    {
        Mesh m_Mesh;
        FracturePiece m_Piece;
        float m_ExpiresAt;
        string m_SourceName;

        /// <summary>The generated mesh, shared by this fragment's MeshFilter and MeshCollider.</summary>
        public Mesh Mesh => m_Mesh;

        /// <summary>The piece of the fracture: generation, lineage, mass properties and bounds in the mesh's local
        /// space (the mass in it uses the material density and local volume; the Rigidbody's mass is in world units).</summary>
        public FracturePiece Piece => m_Piece;

        /// <summary>Name of the object this fragment broke off.</summary>
        public string SourceName => m_SourceName;

        /// <summary>Time.time at which it returns to the pool; 0 for never.</summary>
        public float ExpiresAt => m_ExpiresAt;

        internal void Initialise(Mesh mesh, FracturePiece piece, string sourceName, float expiresAt)
        {
            m_Mesh = mesh;
            m_Piece = piece;
            m_SourceName = sourceName;
            m_ExpiresAt = expiresAt;
        }

        /// <summary>Destroys the owned mesh (the pool calls it before reusing the object).</summary>
        internal void ReleaseMesh()
        {
            if (m_Mesh != null)
                ObjectUtility.Destroy(m_Mesh);
            m_Mesh = null;
        }

        void Update()
        {
            if (m_ExpiresAt > 0f && Time.time >= m_ExpiresAt)
                FragmentPool.Release(this);
        }

        void OnDestroy()
        {
            ReleaseMesh();
        }
    }
}
