// The average colour of a material (main texture x base colour), computed once per material and cached.
using System;
using System.Collections.Generic;
using UnityEngine;
using UnityEngine.Rendering;

namespace RealtimeDestruction
{
    /// <summary>
    /// The colour a material shows on average, for tinting cut faces: the linear-light mean of its main texture
    /// (_BaseMap in URP/HDRP-style shaders, else _MainTex) times its base colour (_BaseColor, else _Color), as
    /// <see cref="ColorAverage"/> computes it. Results are cached per material instance; call
    /// <see cref="ClearCache"/> after changing a material's texture or colour.
    /// <para>Reading the texture: a readable Texture2D is read on the CPU at its first mip level of at most
    /// <see cref="SampleSize"/> pixels a side (the mip chain has already averaged it). A texture that is not readable
    /// is drawn (Graphics.Blit, which picks the mip that matches the small target) into a
    /// <see cref="SampleSize"/>-square sRGB render texture and read back. Without a graphics device (batch mode with
    /// -nographics), or for a texture that is neither, the texture is left out and the base colour alone is used.
    /// The CPU path decodes sRGB only for textures whose data is sRGB (Texture.isDataSRGB); the GPU path's render
    /// texture always holds sRGB-encoded bytes in a linear-space project, and raw texture bytes in a gamma-space
    /// project (exact for colour textures, which are sRGB content).</para>
    /// Main thread only.
    /// </summary>
    public static class ColorSampler
    {
        /// <summary>Side (pixels) of the image that is averaged.</summary>
        public const int SampleSize = 32;

        static readonly int s_BaseMap = Shader.PropertyToID("_BaseMap");
        static readonly int s_MainTex = Shader.PropertyToID("_MainTex");
        static readonly int s_BaseColor = Shader.PropertyToID("_BaseColor");
        static readonly int s_Color = Shader.PropertyToID("_Color");
        static readonly Dictionary<int, Color> s_Cache = new Dictionary<int, Color>();

        /// <summary>The average colour of <paramref name="material"/>, sRGB-encoded (assignable to Material.color);
        /// white for null.</summary>
        public static Color Sample(Material material)
        {
            if (material == null)
                return Color.white;
            int id = material.GetInstanceID();
            if (s_Cache.TryGetValue(id, out Color cached))
                return cached;
            Color color = Compute(material);
            s_Cache[id] = color;
            return color;
        }

        /// <summary>Forgets every cached colour.</summary>
        public static void ClearCache()
        {
            s_Cache.Clear();
        }

        static Color Compute(Material material)
        {
            Color baseColor = Color.white;
            if (material.HasProperty(s_BaseColor))
                baseColor = material.GetColor(s_BaseColor);
            else if (material.HasProperty(s_Color))
                baseColor = material.GetColor(s_Color);

            Texture texture = null;
            if (material.HasProperty(s_BaseMap))
                texture = material.GetTexture(s_BaseMap);
            if (texture == null && material.HasProperty(s_MainTex))
                texture = material.GetTexture(s_MainTex);

            if (texture != null && TryMeanLinear(texture, out Color textureMean))
                return ColorAverage.CapColor(textureMean, baseColor);
            return baseColor;
        }

        static bool TryMeanLinear(Texture texture, out Color meanLinear)
        {
            if (texture is Texture2D texture2D && texture2D.isReadable)
            {
                int mip = SmallMip(texture2D.width, texture2D.height, texture2D.mipmapCount);
                Color32[] pixels;
                try
                {
                    pixels = texture2D.GetPixels32(mip);
                }
                catch (UnityException)
                {
                    pixels = null; // a format the CPU cannot decode: fall through to the GPU
                }
                if (pixels != null && ColorAverage.TryMeanLinear(pixels, texture2D.isDataSRGB, out meanLinear))
                    return true;
            }
            return TryMeanLinearOnGpu(texture, out meanLinear);
        }

        /// <summary>The first mip level whose larger side is at most <see cref="SampleSize"/>, or the last one.</summary>
        static int SmallMip(int width, int height, int mipCount)
        {
            int mip = 0;
            int size = Math.Max(width, height);
            while (size > SampleSize && mip < mipCount - 1)
            {
                size >>= 1;
                mip++;
            }
            return mip;
        }

        static bool TryMeanLinearOnGpu(Texture texture, out Color meanLinear)
        {
            meanLinear = default;
            if (SystemInfo.graphicsDeviceType == GraphicsDeviceType.Null)
                return false;
            RenderTexture target = RenderTexture.GetTemporary(SampleSize, SampleSize, 0, RenderTextureFormat.ARGB32,
                RenderTextureReadWrite.sRGB);
            RenderTexture previous = RenderTexture.active;
            Texture2D readback = null;
            try
            {
                Graphics.Blit(texture, target);
                RenderTexture.active = target;
                readback = new Texture2D(SampleSize, SampleSize, TextureFormat.RGBA32, false, false);
                readback.ReadPixels(new Rect(0, 0, SampleSize, SampleSize), 0, 0, false);
                return ColorAverage.TryMeanLinear(readback.GetPixels32(), true, out meanLinear);
            }
            finally
            {
                RenderTexture.active = previous;
                RenderTexture.ReleaseTemporary(target);
                if (readback != null)
                    ObjectUtility.Destroy(readback);
            }
        }
    }
}
