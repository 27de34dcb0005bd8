// Where each vertex attribute sits in MeshBuffers.Attributes: a blittable description jobs copy.
using System;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Layout of the per-vertex attribute stream of <see cref="MeshBuffers"/>. Positions live in their own
    /// stream; every other attribute is packed as floats, <see cref="Stride"/> floats per vertex, in this
    /// order: normal (3), tangent (4: xyz direction, w = bitangent sign), colour (4: linear RGBA), then
    /// the UV channels that are present (2 to 4 floats each, in channel order).
    /// An offset of -1 means the attribute is absent.
    /// </summary>
    [Serializable]
    public unsafe struct VertexLayout : IEquatable<VertexLayout>
    {
        /// <summary>Unity meshes have at most eight UV channels (TexCoord0 to TexCoord7).</summary>
        public const int MaxUvChannels = 8;

        /// <summary>Floats per vertex in the attribute stream.</summary>
        public int Stride;
        /// <summary>Offset of the unit normal (3 floats), or -1.</summary>
        public int NormalOffset;
        /// <summary>Offset of the tangent (4 floats), or -1.</summary>
        public int TangentOffset;
        /// <summary>Offset of the colour (4 floats), or -1.</summary>
        public int ColorOffset;

        fixed int m_UvOffset[MaxUvChannels];
        fixed int m_UvDimension[MaxUvChannels];

        /// <summary>Positions only.</summary>
        public static VertexLayout PositionsOnly => Create(false, false, false, 0, 2);

        /// <summary>
        /// A layout with the given attributes and UV channels 0 to <paramref name="uvChannelCount"/>-1, each of
        /// <paramref name="uvDimension"/> floats (2 to 4).
        /// </summary>
        public static VertexLayout Create(bool normals, bool tangents, bool colors, int uvChannelCount, int uvDimension)
        {
            if (uvChannelCount < 0 || uvChannelCount > MaxUvChannels)
                throw new ArgumentOutOfRangeException(nameof(uvChannelCount), "0 to 8 UV channels");
            var dims = new UvDimensions();
            for (int i = 0; i < uvChannelCount; i++)
                dims[i] = uvDimension;
            return Create(normals, tangents, colors, dims);
        }

        /// <summary>A layout with the given attributes; <paramref name="uvDimensions"/> gives each channel's
        /// dimension (0 = absent, else 2 to 4).</summary>
        public static VertexLayout Create(bool normals, bool tangents, bool colors, UvDimensions uvDimensions)
        {
            var layout = new VertexLayout { NormalOffset = -1, TangentOffset = -1, ColorOffset = -1 };
            int offset = 0;
            if (normals) { layout.NormalOffset = offset; offset += 3; }
            if (tangents) { layout.TangentOffset = offset; offset += 4; }
            if (colors) { layout.ColorOffset = offset; offset += 4; }
            for (int i = 0; i < MaxUvChannels; i++)
            {
                int dim = uvDimensions[i];
                if (dim == 0)
                {
                    layout.m_UvOffset[i] = -1;
                    layout.m_UvDimension[i] = 0;
                    continue;
                }
                if (dim < 2 || dim > 4)
                    throw new ArgumentOutOfRangeException(nameof(uvDimensions), "a UV channel has 2 to 4 components");
                layout.m_UvOffset[i] = offset;
                layout.m_UvDimension[i] = dim;
                offset += dim;
            }
            layout.Stride = offset;
            return layout;
        }

        public bool HasNormals => NormalOffset >= 0;
        public bool HasTangents => TangentOffset >= 0;
        public bool HasColors => ColorOffset >= 0;

        /// <summary>Offset of UV channel <paramref name="channel"/> (0 to 7), or -1 when absent.</summary>
        public int UvOffset(int channel) => m_UvOffset[channel];

        /// <summary>Components of UV channel <paramref name="channel"/> (2 to 4), or 0 when absent.</summary>
        public int UvDimension(int channel) => m_UvDimension[channel];

        public bool HasUv(int channel) => m_UvDimension[channel] != 0;

        public bool Equals(VertexLayout other)
        {
            if (Stride != other.Stride || NormalOffset != other.NormalOffset ||
                TangentOffset != other.TangentOffset || ColorOffset != other.ColorOffset)
                return false;
            for (int i = 0; i < MaxUvChannels; i++)
                if (m_UvOffset[i] != other.m_UvOffset[i] || m_UvDimension[i] != other.m_UvDimension[i])
                    return false;
            return true;
        }

        public override bool Equals(object obj) => obj is VertexLayout other && Equals(other);

        public override int GetHashCode()
        {
            int h = Stride * 31 + NormalOffset;
            h = h * 31 + TangentOffset;
            h = h * 31 + ColorOffset;
            for (int i = 0; i < MaxUvChannels; i++)
                h = h * 31 + m_UvDimension[i];
            return h;
        }

        public static bool operator ==(VertexLayout a, VertexLayout b) => a.Equals(b);
        public static bool operator !=(VertexLayout a, VertexLayout b) => !a.Equals(b);
    }
}
