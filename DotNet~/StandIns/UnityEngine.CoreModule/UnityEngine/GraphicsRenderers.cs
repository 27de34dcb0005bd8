// Mirrors: UnityCsReference 2022.3 Runtime/Export/Graphics/GraphicsRenderers.bindings.cs (Renderer.bounds,
// shadowCastingMode, receiveShadows, material, sharedMaterials, GetSharedMaterials; MeshRenderer).
// Written for the .NET stand-in: materials are stored; bounds are the MeshFilter mesh's bounds under the transform
// (Unity computes them natively from the same data); nothing is rendered. `material` clones the first shared
// material on first access and keeps the clone, as Unity's does.
using System.Collections.Generic;
using UnityEngine.Rendering;

namespace UnityEngine
{
    /// <summary>Base class of the components that draw something.</summary>
    public partial class Renderer : Component
    {
        Material[] m_Materials = System.Array.Empty<Material>();
        Material m_Instantiated;

        public Bounds bounds
        {
            get
            {
                MeshFilter filter = GetComponent<MeshFilter>();
                Mesh mesh = filter != null ? filter.sharedMesh : null;
                if (mesh == null)
                    return new Bounds(transform.position, Vector3.zero);
                Matrix4x4 m = transform.localToWorldMatrix;
                Bounds local = mesh.bounds;
                Vector3 center = m.MultiplyPoint3x4(local.center);
                Vector3 e = local.extents;
                var extents = new Vector3(
                    System.Math.Abs(m.m00) * e.x + System.Math.Abs(m.m01) * e.y + System.Math.Abs(m.m02) * e.z,
                    System.Math.Abs(m.m10) * e.x + System.Math.Abs(m.m11) * e.y + System.Math.Abs(m.m12) * e.z,
                    System.Math.Abs(m.m20) * e.x + System.Math.Abs(m.m21) * e.y + System.Math.Abs(m.m22) * e.z);
                return new Bounds(center, extents * 2F);
            }
        }

        public ShadowCastingMode shadowCastingMode { get; set; } = ShadowCastingMode.On;

        public bool receiveShadows { get; set; } = true;

        public Material material
        {
            get
            {
                if (m_Materials.Length == 0 || m_Materials[0] == null)
                    return null;
                if (m_Instantiated == null || m_Materials[0] != m_Instantiated)
                {
                    m_Instantiated = new Material(m_Materials[0]) { name = m_Materials[0].name + " (Instance)" };
                    m_Materials[0] = m_Instantiated;
                }
                return m_Instantiated;
            }
            set => sharedMaterials = new[] { value };
        }

        public Material[] sharedMaterials
        {
            get => (Material[])m_Materials.Clone();
            set => m_Materials = value != null ? (Material[])value.Clone() : System.Array.Empty<Material>();
        }

        public void GetSharedMaterials(List<Material> m)
        {
            m.Clear();
            m.AddRange(m_Materials);
        }
    }

    /// <summary>Draws the mesh of the GameObject's MeshFilter.</summary>
    public partial class MeshRenderer : Renderer
    {
    }
}
