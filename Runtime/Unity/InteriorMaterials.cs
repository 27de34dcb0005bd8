// The tinted materials of fragments' cut faces, made once per template material and colour and shared.
using System.Collections.Generic;
using UnityEngine;

namespace RealtimeDestruction
{
    /// <summary>
    /// Copies of an interior material with their base colour (_BaseColor and _Color, whichever the shader has) set to
    /// a cap colour, shared by all fragments that need the same pair. With no interior
    /// material the object's own first material is the template, and its main texture is removed so the cut faces
    /// show the flat average colour rather than the surface texture stretched over them. Main thread only.
    /// </summary>
    static class InteriorMaterials
    {
        struct Key : System.IEquatable<Key>
        {
            public int Template;
            public Color32 Tint;
            public bool StripTexture;

            public bool Equals(Key other) =>
                Template == other.Template && StripTexture == other.StripTexture && Tint.r == other.Tint.r &&
                Tint.g == other.Tint.g && Tint.b == other.Tint.b && Tint.a == other.Tint.a;

            public override bool Equals(object obj) => obj is Key other && Equals(other);

            public override int GetHashCode() =>
                (Template * 397) ^ (Tint.r | Tint.g << 8 | Tint.b << 16 | Tint.a << 24) ^ (StripTexture ? 1 : 0);
        }

        static readonly Dictionary<Key, Material> s_Materials = new Dictionary<Key, Material>();
        static readonly int s_BaseColor = Shader.PropertyToID("_BaseColor");
        static readonly int s_Color = Shader.PropertyToID("_Color");
        static readonly int s_BaseMap = Shader.PropertyToID("_BaseMap");
        static readonly int s_MainTex = Shader.PropertyToID("_MainTex");

        /// <summary>The material for cut faces: <paramref name="interior"/> (or, when null,
        /// <paramref name="fallback"/> without its texture) tinted with <paramref name="tint"/> (sRGB). Null when both
        /// are null.</summary>
        public static Material Get(Material interior, Material fallback, Color tint)
        {
            Material template = interior != null ? interior : fallback;
            if (template == null)
                return null;
            var key = new Key { Template = template.GetInstanceID(), Tint = tint, StripTexture = interior == null };
            if (s_Materials.TryGetValue(key, out Material cached) && cached != null)
                return cached;
            var material = new Material(template) { name = template.name + " (interior)" };
            // Only the properties the shader has: setting a missing one logs an error.
            if (key.StripTexture)
            {
                if (material.HasProperty(s_BaseMap)) material.SetTexture(s_BaseMap, null);
                if (material.HasProperty(s_MainTex)) material.SetTexture(s_MainTex, null);
            }
            if (material.HasProperty(s_BaseColor)) material.SetColor(s_BaseColor, tint);
            if (material.HasProperty(s_Color)) material.SetColor(s_Color, tint);
            s_Materials[key] = material;
            return material;
        }
    }
}
