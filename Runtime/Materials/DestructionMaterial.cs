// The asset that says how strong an object is, how finely it shatters and what its fragments look like.
#if UNITY_6000_0_OR_NEWER
using FragmentPhysicsMaterial = UnityEngine.PhysicsMaterial;
#else
using FragmentPhysicsMaterial = UnityEngine.PhysicMaterial;
#endif
using RealtimeDestruction.Core;
using UnityEngine;

namespace RealtimeDestruction
{
    /// <summary>
    /// A destructible material (glass, concrete, wood ...), shared by any number of <see cref="Destructible"/>
    /// objects. It wraps one blittable <see cref="DestructionMaterialSettings"/> (copied into the fracture jobs) plus
    /// the two object references a fragment needs: the material of its cut faces and its physics material.
    /// The package ships presets with real densities in Runtime/Presets; <see cref="CreatePreset"/> makes the same at
    /// run time. Values are kept in range by <see cref="Reset"/> and <see cref="OnValidate"/> in the editor and by the
    /// <see cref="Settings"/> setter from scripts.
    /// </summary>
    [CreateAssetMenu(fileName = "New Destruction Material", menuName = "Realtime Destruction/Destruction Material", order = 400)]
    [HelpURL(DocumentationLinks.DestructionMaterial)]
    public sealed class DestructionMaterial : ScriptableObject
    {
        [SerializeField, Tooltip("Strength, shatter and fragment settings of this material.")]
        DestructionMaterialSettings m_Settings = DestructionMaterialSettings.Default;

        [SerializeField, Tooltip("Material of the cut faces, tinted with the cap colour. Empty: a copy of the object's own first material, without its texture, tinted.")]
        Material m_InteriorMaterial;

        [SerializeField, Tooltip("Physics material of the fragments' colliders. Empty: the object's own collider's.")]
        FragmentPhysicsMaterial m_FragmentPhysicsMaterial;

        /// <summary>The settings, sanitized on assignment (<see cref="DestructionMaterialSettings.Sanitized"/>).</summary>
        public DestructionMaterialSettings Settings
        {
            get => m_Settings;
            set => m_Settings = value.Sanitized();
        }

        /// <summary>Shortcut for <see cref="DestructionMaterialSettings.Properties"/>.</summary>
        public DestructionProperties Properties => m_Settings.Properties;

        /// <summary>Material of the cut faces (tinted per object); null uses the object's own first material.</summary>
        public Material InteriorMaterial
        {
            get => m_InteriorMaterial;
            set => m_InteriorMaterial = value;
        }

        /// <summary>Physics material of the fragments' colliders; null uses the original collider's.
        /// (PhysicMaterial in Unity 2022.3, PhysicsMaterial from Unity 6.)</summary>
        public FragmentPhysicsMaterial FragmentPhysicsMaterial
        {
            get => m_FragmentPhysicsMaterial;
            set => m_FragmentPhysicsMaterial = value;
        }

        /// <summary>A new material with the settings of preset <paramref name="id"/>
        /// (<see cref="DestructionMaterialSettings.FromPreset"/>), named after it. The caller owns it (Destroy it when
        /// done, or save it with AssetDatabase.CreateAsset in the editor).</summary>
        public static DestructionMaterial CreatePreset(MaterialPresetId id)
        {
            var material = CreateInstance<DestructionMaterial>();
            material.name = id.ToString();
            material.m_Settings = DestructionMaterialSettings.FromPreset(id).Sanitized();
            return material;
        }

        void Reset()
        {
            m_Settings = DestructionMaterialSettings.Default;
            m_InteriorMaterial = null;
            m_FragmentPhysicsMaterial = null;
        }

        void OnValidate()
        {
            m_Settings = m_Settings.Sanitized();
        }
    }
}
