// Mirrors: UnityCsReference 2022.3 Runtime/Export/Graphics/Texture.bindings.cs (Texture.width, height, mipmapCount,
// isReadable, isDataSRGB; Texture2D.isReadable, GetPixels32, ReadPixels; RenderTexture.active, ReleaseTemporary) and
// Runtime/Export/Graphics/Texture.cs (the Texture2D constructor from size, format, mip chain and colour space;
// RenderTexture.GetTemporary with size, depth, format and read/write mode).
// Written for the .NET stand-in. A Texture2D holds RGBA32 pixels for each mip level, all zero on creation (the
// package only reads pixels). RenderTextures hold no pixels and ReadPixels throws NotSupportedException: there is no
// GPU.
using System;

namespace UnityEngine
{
    /// <summary>Base class of textures.</summary>
    public partial class Texture : Object
    {
        internal int m_Width;
        internal int m_Height;
        internal int m_MipCount = 1;
        internal bool m_Srgb = true;

        protected Texture()
        {
        }

        public virtual int width { get => m_Width; set => throw new NotImplementedException(); }
        public virtual int height { get => m_Height; set => throw new NotImplementedException(); }
        public int mipmapCount => m_MipCount;
        public virtual bool isReadable => false;
        public bool isDataSRGB => m_Srgb;
    }

    /// <summary>A 2D texture with CPU-side pixels.</summary>
    public sealed partial class Texture2D : Texture
    {
        Color32[][] m_Pixels;
        bool m_Readable = true;

        public Texture2D(int width, int height, TextureFormat textureFormat, bool mipChain, bool linear)
        {
            if (width <= 0 || height <= 0)
                throw new ArgumentException("Texture dimensions must be positive");
            m_Width = width;
            m_Height = height;
            m_Srgb = !linear;
            int levels = 1;
            if (mipChain)
                for (int size = Math.Max(width, height); size > 1; size >>= 1)
                    levels++;
            m_MipCount = levels;
            m_Pixels = new Color32[levels][];
            for (int mip = 0; mip < levels; mip++)
                m_Pixels[mip] = new Color32[MipWidth(mip) * MipHeight(mip)];
        }

        public override bool isReadable => m_Readable;

        int MipWidth(int mip) => Math.Max(1, m_Width >> mip);
        int MipHeight(int mip) => Math.Max(1, m_Height >> mip);

        public Color32[] GetPixels32(int miplevel)
        {
            if (!m_Readable)
                throw new UnityException($"Texture '{name}' is not readable, the texture memory can not be accessed from scripts. You can make the texture readable in the Texture Import Settings.");
            if (miplevel < 0 || miplevel >= m_MipCount)
                throw new ArgumentException("Invalid mip level");
            return (Color32[])m_Pixels[miplevel].Clone();
        }

        public Color32[] GetPixels32() => GetPixels32(0);

        public void ReadPixels(Rect source, int destX, int destY, bool recalculateMipMaps) =>
            throw new NotSupportedException("Texture2D.ReadPixels reads from the GPU; there is none in the .NET stand-ins.");

        /// <summary>Stand-in helper (Unity: the texture importer's Read/Write setting).</summary>
        internal void MarkNotReadable() => m_Readable = false;
    }

    /// <summary>A texture the GPU renders into.</summary>
    public partial class RenderTexture : Texture
    {
        static RenderTexture s_Active;

        RenderTexture(int width, int height, RenderTextureReadWrite readWrite)
        {
            m_Width = width;
            m_Height = height;
            m_Srgb = readWrite != RenderTextureReadWrite.Linear;
        }

        public override int width { get => m_Width; set => m_Width = value; }
        public override int height { get => m_Height; set => m_Height = value; }

        public static RenderTexture active
        {
            get => s_Active;
            set => s_Active = value;
        }

        public static RenderTexture GetTemporary(int width, int height, int depthBuffer, RenderTextureFormat format,
            RenderTextureReadWrite readWrite)
        {
            if (width <= 0 || height <= 0)
                throw new ArgumentException("RenderTexture dimensions must be positive");
            return new RenderTexture(width, height, readWrite);
        }

        public static void ReleaseTemporary(RenderTexture temp) => Destroy(temp);
    }
}
