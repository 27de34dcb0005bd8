// Converts between raw vertex buffers (interleaved or split over streams, float, half or normalized) and MeshBuffers.
using System;
using System.Diagnostics;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Decodes raw vertex buffers laid out by a <see cref="VertexStreamLayout"/> into <see cref="MeshBuffers"/>
    /// (positions as float3, the rest as the floats of <see cref="VertexStreamLayout.ToVertexLayout"/>), and encodes
    /// the other way. Each component goes through <see cref="VertexFormatCodec"/>, whose precision this keeps:
    /// decoding then encoding with the same layout gives back the same bytes for every format.
    /// <para>How an element's components map to the MeshBuffers floats, when the dimensions differ: position, normal
    /// take x, y, z (a fourth component is dropped on decode and written as 1 for a position, 0 for a normal); a
    /// tangent or colour with fewer than 4 components gets w = 1 on decode; a 1-component UV becomes a 2-component one
    /// with v = 0; components an element lacks are 0 on decode and not written on encode.</para>
    /// <para>Attributes the MeshBuffers lack are written as defaults on encode: normal (0, 0, 1), tangent (1, 0, 0, 1),
    /// colour (1, 1, 1, 1), UVs 0. Bytes of a stream no element covers are written as 0.</para>
    /// <para>Misuse (a layout without a position to decode, a negative vertex count, a missing stream) throws where
    /// collection checks are on (ENABLE_UNITY_COLLECTIONS_CHECKS: the Editor); where they are off (a player, whose
    /// Burst jobs call this) the call changes nothing.</para>
    /// </summary>
    public static unsafe class VertexStreamCodec
    {
        /// <summary>
        /// Decodes <paramref name="vertexCount"/> vertices from <paramref name="streams"/> (one pointer per stream, at
        /// least <see cref="VertexStreamLayout.Stride"/> x <paramref name="vertexCount"/> bytes each; streams without
        /// elements may be null) into <paramref name="target"/>: its layout becomes
        /// <see cref="VertexStreamLayout.ToVertexLayout"/> and its positions and attributes are replaced; its indices
        /// and submeshes are left as they are. The layout must hold a position.
        /// </summary>
        public static void Unpack(in VertexStreamLayout layout, byte** streams, int vertexCount, ref MeshBuffers target)
        {
            int error = UnpackError(layout, streams, vertexCount);
            ThrowStreamsError(error);
            if (error != 0)
                return;
            VertexLayout floats = layout.ToVertexLayout();
            target.Layout = floats;
            target.Positions.ResizeUninitialized(vertexCount);
            target.Attributes.ResizeUninitialized(vertexCount * floats.Stride);
            Unpack(layout, streams, vertexCount, floats, (float3*)target.Positions.GetUnsafePtr(),
                (float*)target.Attributes.GetUnsafePtr());
        }

        /// <summary>
        /// Decodes into caller-owned memory: <paramref name="positions"/> (vertexCount float3) and
        /// <paramref name="attributes"/> (vertexCount x <paramref name="floats"/>.Stride), <paramref name="floats"/> being
        /// <see cref="VertexStreamLayout.ToVertexLayout"/> of this layout.
        /// </summary>
        public static void Unpack(in VertexStreamLayout layout, byte** streams, int vertexCount, in VertexLayout floats,
            float3* positions, float* attributes)
        {
            for (int e = 0; e < layout.ElementCount; e++)
            {
                var element = new ElementInStreams(layout, streams, e, floats, true);
                for (int v = 0; v < vertexCount; v++)
                    element.Decode(v, positions, attributes);
            }
        }

        /// <summary>
        /// Encodes every vertex of <paramref name="source"/> into <paramref name="streams"/> (one pointer per stream, at
        /// least <see cref="VertexStreamLayout.Stride"/> x vertex count bytes each; streams without elements may be
        /// null). See the type's summary for missing attributes and differing dimensions.
        /// </summary>
        public static void Pack(in VertexStreamLayout layout, in MeshBuffers source, byte** streams)
        {
            Pack(layout, source.Layout, (float3*)source.Positions.GetUnsafeReadOnlyPtr(),
                (float*)source.Attributes.GetUnsafeReadOnlyPtr(), source.VertexCount, streams);
        }

        /// <summary>
        /// Encodes <paramref name="vertexCount"/> vertices, <paramref name="positions"/> and <paramref name="attributes"/>
        /// (laid out by <paramref name="sourceLayout"/>), into <paramref name="streams"/>.
        /// </summary>
        public static void Pack(in VertexStreamLayout layout, in VertexLayout sourceLayout, float3* positions,
            float* attributes, int vertexCount, byte** streams)
        {
            int error = vertexCount < 0 ? 2 : MissingStream(layout, streams, vertexCount) ? 3 : 0;
            ThrowStreamsError(error);
            if (error != 0 || vertexCount == 0)
                return;
            int streamCount = layout.StreamCount;
            for (int s = 0; s < streamCount; s++)
                if (streams[s] != null)
                    UnsafeUtility.MemClear(streams[s], (long)layout.Stride(s) * vertexCount);

            for (int e = 0; e < layout.ElementCount; e++)
            {
                var element = new ElementInStreams(layout, streams, e, sourceLayout, false);
                for (int v = 0; v < vertexCount; v++)
                    element.Encode(v, positions, attributes);
            }
        }

        // One element of a layout, where it lies in the caller's streams and where its floats lie in the MeshBuffers
        // layout: the decode and encode loops walk it vertex by vertex.
        readonly struct ElementInStreams
        {
            readonly VertexChannel m_Channel;
            readonly VertexElementFormat m_Format;
            readonly int m_Dimension;
            readonly int m_ComponentSize;
            readonly int m_VertexStride;
            readonly byte* m_First;
            readonly int m_FloatStride;
            readonly int m_FloatOffset;
            readonly int m_FloatCount;
            // Decoding: what the value holds before its components are read; encoding: what is written where the
            // floats lack the attribute.
            readonly float4 m_Fill;

            public ElementInStreams(in VertexStreamLayout layout, byte** streams, int index, in VertexLayout floats,
                bool decoding)
            {
                VertexStreamElement element = layout.GetElement(index);
                m_Channel = element.Channel;
                m_Format = element.Format;
                m_Dimension = element.Dimension;
                m_ComponentSize = VertexFormatCodec.ComponentSize(element.Format);
                m_VertexStride = layout.Stride(element.Stream);
                m_First = streams[element.Stream] + element.Offset;
                m_FloatStride = floats.Stride;
                m_FloatOffset = FloatOffset(floats, element.Channel, out m_FloatCount);
                m_Fill = decoding ? DecodePadding(element.Channel) : EncodeDefault(element.Channel);
            }

            // Reads vertex v's components into its position or its attribute floats.
            public void Decode(int v, float3* positions, float* attributes)
            {
                float4 value = m_Fill;
                float* components = (float*)&value;
                byte* p = m_First + (long)v * m_VertexStride;
                for (int k = 0; k < m_Dimension; k++)
                    components[k] = VertexFormatCodec.DecodeComponent(p + k * m_ComponentSize, m_Format);
                if (m_Channel == VertexChannel.Position)
                {
                    positions[v] = value.xyz;
                    return;
                }
                float* destination = attributes + (long)v * m_FloatStride + m_FloatOffset;
                for (int k = 0; k < m_FloatCount; k++)
                    destination[k] = components[k];
            }

            // Writes vertex v's position or attribute floats (the defaults where the floats lack them) as its
            // components.
            public void Encode(int v, float3* positions, float* attributes)
            {
                float4 value = m_Fill;
                float* components = (float*)&value;
                if (m_Channel == VertexChannel.Position)
                {
                    value.xyz = positions[v];
                }
                else if (m_FloatOffset >= 0)
                {
                    float* source = attributes + (long)v * m_FloatStride + m_FloatOffset;
                    for (int k = 0; k < m_FloatCount; k++)
                        components[k] = source[k];
                }
                byte* p = m_First + (long)v * m_VertexStride;
                for (int k = 0; k < m_Dimension; k++)
                    VertexFormatCodec.EncodeComponent(components[k], m_Format, p + k * m_ComponentSize);
            }
        }

        static int UnpackError(in VertexStreamLayout layout, byte** streams, int vertexCount)
        {
            if (layout.IndexOf(VertexChannel.Position) < 0)
                return 1;
            if (vertexCount < 0)
                return 2;
            return MissingStream(layout, streams, vertexCount) ? 3 : 0;
        }

        // True when vertices are to be read or written and a stream that holds an element has no memory.
        static bool MissingStream(in VertexStreamLayout layout, byte** streams, int vertexCount)
        {
            if (vertexCount <= 0)
                return false;
            for (int i = 0; i < layout.ElementCount; i++)
                if (streams[layout.GetElement(i).Stream] == null)
                    return true;
            return false;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void ThrowStreamsError(int error)
        {
            switch (error)
            {
                case 1: throw new ArgumentException("the vertex stream layout has no position", "layout");
                case 2: throw new ArgumentOutOfRangeException("vertexCount", "negative vertex count");
                case 3: throw new ArgumentNullException("streams", "a stream that holds an element is null");
            }
        }

        /// <summary>Offset and float count of <paramref name="channel"/> in <paramref name="floats"/>; -1 and 0 when absent
        /// (3 for a position, which lives outside the attribute stream, at offset -1).</summary>
        static int FloatOffset(in VertexLayout floats, VertexChannel channel, out int count)
        {
            switch (channel)
            {
                case VertexChannel.Position:
                    count = 3;
                    return -1;
                case VertexChannel.Normal:
                    count = floats.HasNormals ? 3 : 0;
                    return floats.NormalOffset;
                case VertexChannel.Tangent:
                    count = floats.HasTangents ? 4 : 0;
                    return floats.TangentOffset;
                case VertexChannel.Color:
                    count = floats.HasColors ? 4 : 0;
                    return floats.ColorOffset;
                default:
                    int uv = channel - VertexChannel.TexCoord0;
                    count = floats.UvDimension(uv);
                    return floats.UvOffset(uv);
            }
        }

        /// <summary>What a decoded value holds before its components are read: w = 1 for tangents and colours.</summary>
        static float4 DecodePadding(VertexChannel channel)
        {
            return channel == VertexChannel.Tangent || channel == VertexChannel.Color
                ? new float4(0f, 0f, 0f, 1f)
                : float4.zero;
        }

        /// <summary>What is encoded where the MeshBuffers lack the attribute (and for a position's w).</summary>
        static float4 EncodeDefault(VertexChannel channel)
        {
            switch (channel)
            {
                case VertexChannel.Position: return new float4(0f, 0f, 0f, 1f);
                case VertexChannel.Normal: return new float4(0f, 0f, 1f, 0f);
                case VertexChannel.Tangent: return new float4(1f, 0f, 0f, 1f);
                case VertexChannel.Color: return new float4(1f, 1f, 1f, 1f);
                default: return float4.zero;
            }
        }
    }
}
