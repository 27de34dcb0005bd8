// The layout of a raw vertex buffer: which attributes, in which format, in which stream at which offset.
using System;
using System.Diagnostics;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// The layout of a raw vertex buffer as a GPU sees it: up to <see cref="MaxElements"/> attributes
    /// (<see cref="VertexStreamElement"/>) spread over up to <see cref="MaxStreams"/> streams, each stream an array of
    /// vertices of <see cref="Stride"/> bytes. All attributes in one stream is "interleaved"; one attribute per stream
    /// is "multi-stream" (split). Blittable, so jobs can copy it. <see cref="VertexStreamCodec"/> decodes such a
    /// buffer into <see cref="MeshBuffers"/> and encodes the other way.
    /// <para>Misuse (an index, stream or format out of range, an element the layout cannot hold) throws where
    /// collection checks are on (ENABLE_UNITY_COLLECTIONS_CHECKS: the Editor); where they are off (a player, whose
    /// Burst jobs call this) the call changes nothing and a getter returns 0 or a default element.
    /// <see cref="TryAdd"/> and <see cref="TrySetStride"/> report the same refusals as false.</para>
    /// </summary>
    [Serializable]
    public unsafe struct VertexStreamLayout
    {
        /// <summary>Position, normal, tangent, colour and eight UV channels.</summary>
        public const int MaxElements = 12;
        /// <summary>Enough for one attribute per stream. (Unity's meshes have at most 4 streams.)</summary>
        public const int MaxStreams = MaxElements;

        fixed int m_Channel[MaxElements];
        fixed int m_Format[MaxElements];
        fixed int m_Dimension[MaxElements];
        fixed int m_Stream[MaxElements];
        fixed int m_Offset[MaxElements];
        fixed int m_Stride[MaxStreams];
        fixed byte m_StrideIsExplicit[MaxStreams];
        int m_ElementCount;

        /// <summary>Number of elements added.</summary>
        public int ElementCount => m_ElementCount;

        /// <summary>One more than the highest stream any element uses (0 for an empty layout).</summary>
        public int StreamCount
        {
            get
            {
                int count = 0;
                for (int i = 0; i < m_ElementCount; i++)
                    count = math.max(count, m_Stream[i] + 1);
                return count;
            }
        }

        /// <summary>Element <paramref name="index"/> (0 to <see cref="ElementCount"/> - 1), in the order added.</summary>
        public VertexStreamElement GetElement(int index)
        {
            CheckElementIndex(index);
            if ((uint)index >= (uint)m_ElementCount)
                return default;
            return new VertexStreamElement((VertexChannel)m_Channel[index], (VertexElementFormat)m_Format[index],
                m_Dimension[index], m_Stream[index], m_Offset[index]);
        }

        /// <summary>Index of the element holding <paramref name="channel"/>, or -1.</summary>
        public int IndexOf(VertexChannel channel)
        {
            for (int i = 0; i < m_ElementCount; i++)
                if (m_Channel[i] == (int)channel)
                    return i;
            return -1;
        }

        /// <summary>Bytes per vertex of <paramref name="stream"/>: the explicit stride if one was set, else the end of
        /// the stream's last element (0 for a stream without elements).</summary>
        public int Stride(int stream)
        {
            CheckStream(stream);
            return (uint)stream < MaxStreams ? m_Stride[stream] : 0;
        }

        /// <summary>
        /// Appends an element packed right after the elements already in <paramref name="stream"/> (no padding, as
        /// Unity packs the attributes of SetVertexBufferParams). Throws ArgumentException for a channel already present,
        /// a dimension outside 1 to 4, an element whose size is not a multiple of 4 bytes (Unity's rule, e.g. Float16 x 3
        /// or UNorm8 x 2 are refused), or a stream outside 0 to <see cref="MaxStreams"/> - 1.
        /// </summary>
        public void Add(VertexChannel channel, VertexElementFormat format, int dimension, int stream)
        {
            int error = PackedError(format, dimension, stream);
            ThrowPackedError(error);
            if (error == 0)
                Add(new VertexStreamElement(channel, format, dimension, stream, NextOffset(stream)));
        }

        // 0, or why an element packed into stream would be refused before its own checks.
        static int PackedError(VertexElementFormat format, int dimension, int stream)
        {
            if ((uint)stream >= MaxStreams)
                return 1;
            if (VertexFormatCodec.ComponentSize(format) == 0)
                return 2;
            return dimension * VertexFormatCodec.ComponentSize(format) % 4 != 0 ? 3 : 0;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void ThrowPackedError(int error)
        {
            switch (error)
            {
                case 1: throw new ArgumentOutOfRangeException("stream", "stream 0 to 11");
                case 2: throw new ArgumentOutOfRangeException("format", "not a real-number vertex format");
                case 3: throw new ArgumentException("a vertex attribute's size must be a multiple of 4 bytes", "dimension");
            }
        }

        // The end of the last element in stream (0 for an empty stream).
        int NextOffset(int stream)
        {
            int offset = 0;
            for (int i = 0; i < m_ElementCount; i++)
                if (m_Stream[i] == stream)
                    offset = math.max(offset, m_Offset[i] + m_Dimension[i] * VertexFormatCodec.ComponentSize((VertexElementFormat)m_Format[i]));
            return offset;
        }

        /// <summary>
        /// Appends an element at its own <see cref="VertexStreamElement.Offset"/> (as read from an existing buffer).
        /// The stream's stride grows to cover the element unless <see cref="SetStride"/> fixed it. Throws
        /// ArgumentException for a duplicate channel, a dimension outside 1 to 4, a negative offset, an element past
        /// an explicit stride, or a stream out of range.
        /// </summary>
        public void Add(VertexStreamElement element)
        {
            int error = ElementError(element);
            ThrowElementError(error);
            if (error == 0)
                Append(element);
        }

        /// <summary><see cref="Add(VertexStreamElement)"/> that never throws: false, with the layout unchanged, for an
        /// element it would refuse.</summary>
        public bool TryAdd(VertexStreamElement element)
        {
            int error = ElementError(element);
            if (error == 0)
                Append(element);
            return error == 0;
        }

        // 0, or why element cannot be added (the order of the checks decides which is reported).
        int ElementError(in VertexStreamElement element)
        {
            if (m_ElementCount >= MaxElements)
                return 1;
            if ((uint)element.Channel > (uint)VertexChannel.TexCoord7)
                return 2;
            if (IndexOf(element.Channel) >= 0)
                return 3;
            if (element.Dimension < 1 || element.Dimension > 4)
                return 4;
            if ((uint)element.Stream >= MaxStreams)
                return 5;
            if (element.Offset < 0)
                return 6;
            if (VertexFormatCodec.ComponentSize(element.Format) == 0)
                return 8;
            int s = element.Stream;
            if (m_StrideIsExplicit[s] != 0 && element.Offset + element.Size > m_Stride[s])
                return 7;
            return 0;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void ThrowElementError(int error)
        {
            switch (error)
            {
                case 1: throw new ArgumentException("too many vertex stream elements", "element");
                case 2: throw new ArgumentOutOfRangeException("element", "unknown vertex channel");
                case 3: throw new ArgumentException("the layout already holds this channel", "element");
                case 4: throw new ArgumentOutOfRangeException("element", "an attribute has 1 to 4 components");
                case 5: throw new ArgumentOutOfRangeException("element", "stream 0 to 11");
                case 6: throw new ArgumentOutOfRangeException("element", "negative offset");
                case 7: throw new ArgumentException("the element ends past the stream's stride", "element");
                case 8: throw new ArgumentOutOfRangeException("element", "not a real-number vertex format");
            }
        }

        void Append(in VertexStreamElement element)
        {
            int end = element.Offset + element.Size;
            int s = element.Stream;
            int i = m_ElementCount++;
            m_Channel[i] = (int)element.Channel;
            m_Format[i] = (int)element.Format;
            m_Dimension[i] = element.Dimension;
            m_Stream[i] = element.Stream;
            m_Offset[i] = element.Offset;
            if (m_StrideIsExplicit[s] == 0)
                m_Stride[s] = math.max(m_Stride[s], end);
        }

        /// <summary>Fixes the stride of <paramref name="stream"/> (bytes per vertex, as Mesh.MeshData.GetVertexBufferStride
        /// reports it); it must cover the stream's elements.</summary>
        public void SetStride(int stream, int bytes)
        {
            int error = StrideError(stream, bytes);
            ThrowStrideError(error);
            if (error == 0)
                FixStride(stream, bytes);
        }

        /// <summary><see cref="SetStride"/> that never throws: false, with the layout unchanged, for a stream out of
        /// range or a stride that does not cover the stream's elements.</summary>
        public bool TrySetStride(int stream, int bytes)
        {
            int error = StrideError(stream, bytes);
            if (error == 0)
                FixStride(stream, bytes);
            return error == 0;
        }

        int StrideError(int stream, int bytes)
        {
            if ((uint)stream >= MaxStreams)
                return 1;
            for (int i = 0; i < m_ElementCount; i++)
                if (m_Stream[i] == stream && m_Offset[i] + m_Dimension[i] * VertexFormatCodec.ComponentSize((VertexElementFormat)m_Format[i]) > bytes)
                    return 2;
            return 0;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void ThrowStrideError(int error)
        {
            if (error == 1)
                throw new ArgumentOutOfRangeException("stream", "stream 0 to 11");
            if (error == 2)
                throw new ArgumentException("the stride does not cover the stream's elements", "bytes");
        }

        void FixStride(int stream, int bytes)
        {
            m_Stride[stream] = bytes;
            m_StrideIsExplicit[stream] = 1;
        }

        /// <summary>
        /// The Float32 layout that holds exactly what <paramref name="layout"/> holds: position (3) in stream 0; normal
        /// (3), tangent (4), colour (4) and the UV channels present (their dimensions) in channel order, in stream 1 when
        /// <paramref name="separatePositionStream"/> is set, else after the position in stream 0.
        /// </summary>
        public static VertexStreamLayout ForMeshBuffers(in VertexLayout layout, bool separatePositionStream)
        {
            var result = new VertexStreamLayout();
            int rest = separatePositionStream ? 1 : 0;
            result.Add(VertexChannel.Position, VertexElementFormat.Float32, 3, 0);
            if (layout.HasNormals) result.Add(VertexChannel.Normal, VertexElementFormat.Float32, 3, rest);
            if (layout.HasTangents) result.Add(VertexChannel.Tangent, VertexElementFormat.Float32, 4, rest);
            if (layout.HasColors) result.Add(VertexChannel.Color, VertexElementFormat.Float32, 4, rest);
            for (int c = 0; c < VertexLayout.MaxUvChannels; c++)
                if (layout.HasUv(c))
                    result.Add(VertexChannel.TexCoord0 + c, VertexElementFormat.Float32, layout.UvDimension(c), rest);
            return result;
        }

        /// <summary>The <see cref="VertexLayout"/> of the MeshBuffers this layout decodes into: the attributes present,
        /// each UV channel with max(2, its dimension) floats.</summary>
        public VertexLayout ToVertexLayout()
        {
            var uv = new UvDimensions();
            for (int i = 0; i < m_ElementCount; i++)
            {
                int channel = m_Channel[i] - (int)VertexChannel.TexCoord0;
                if (channel >= 0)
                    uv[channel] = math.max(2, m_Dimension[i]);
            }
            return VertexLayout.Create(IndexOf(VertexChannel.Normal) >= 0, IndexOf(VertexChannel.Tangent) >= 0,
                IndexOf(VertexChannel.Color) >= 0, uv);
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        void CheckElementIndex(int index)
        {
            if ((uint)index >= (uint)m_ElementCount)
                throw new ArgumentOutOfRangeException("index", "no such vertex stream element");
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckStream(int stream)
        {
            if ((uint)stream >= MaxStreams)
                throw new ArgumentOutOfRangeException("stream", "stream 0 to 11");
        }
    }
}
