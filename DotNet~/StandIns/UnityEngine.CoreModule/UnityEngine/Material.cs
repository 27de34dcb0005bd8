// Mirrors: UnityCsReference 2022.3 Runtime/Export/Shaders/Material.bindings.cs (the copy constructor, color,
// HasProperty(int)) and Runtime/Export/Shaders/Material.cs (GetColor, SetColor, GetTexture,
// SetTexture by property id).
// Written for the .NET stand-in. Deviation: there are no shaders, so a material "has" exactly the properties set on
// it (or on the material it was copied from); getting a missing property returns the default (black, null) where
// Unity would log an error. `color` uses _BaseColor when the material has it, else _Color (Unity uses the shader's
// [MainColor] property, which is _BaseColor in URP and HDRP shaders and _Color in the built-in ones).
using System.Collections.Generic;

namespace UnityEngine
{
    /// <summary>A shader and its property values.</summary>
    public partial class Material : Object
    {
        readonly Dictionary<int, Color> m_Colors = new Dictionary<int, Color>();
        readonly Dictionary<int, Texture> m_Textures = new Dictionary<int, Texture>();

        public Material(Material source)
        {
            name = source.name;
            foreach (KeyValuePair<int, Color> p in source.m_Colors)
                m_Colors[p.Key] = p.Value;
            foreach (KeyValuePair<int, Texture> p in source.m_Textures)
                m_Textures[p.Key] = p.Value;
        }

        public Color color
        {
            get => GetColor(MainColorId());
            set => SetColor(MainColorId(), value);
        }

        int MainColorId()
        {
            int baseColor = Shader.PropertyToID("_BaseColor");
            return HasProperty(baseColor) ? baseColor : Shader.PropertyToID("_Color");
        }

        public bool HasProperty(int nameID) => m_Colors.ContainsKey(nameID) || m_Textures.ContainsKey(nameID);

        public Color GetColor(int nameID) => m_Colors.TryGetValue(nameID, out Color c) ? c : new Color(0F, 0F, 0F, 0F);

        public void SetColor(int nameID, Color value) => m_Colors[nameID] = value;

        public Texture GetTexture(int nameID) => m_Textures.TryGetValue(nameID, out Texture t) ? t : null;

        public void SetTexture(int nameID, Texture value) => m_Textures[nameID] = value;
    }
}
