// One attribute of a raw vertex buffer: what it is, how it is stored, in which stream and at which byte offset.
using System;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// An attribute of a <see cref="VertexStreamLayout"/>: <see cref="Dimension"/> components (1 to 4) of
    /// <see cref="Format"/>, at <see cref="Offset"/> bytes from the start of each vertex in stream
    /// <see cref="Stream"/>. The counterpart of UnityEngine.Rendering.VertexAttributeDescriptor plus the offset that
    /// Mesh.MeshData.GetVertexAttributeOffset reports.
    /// </summary>
    [Serializable]
    public struct VertexStreamElement : IEquatable<VertexStreamElement>
    {
        public VertexChannel Channel;
        public VertexElementFormat Format;
        public int Dimension;
        public int Stream;
        public int Offset;

        public VertexStreamElement(VertexChannel channel, VertexElementFormat format, int dimension, int stream, int offset)
        {
            Channel = channel;
            Format = format;
            Dimension = dimension;
            Stream = stream;
            Offset = offset;
        }

        /// <summary>Bytes the element takes in a vertex: dimension x component size.</summary>
        public int Size => Dimension * VertexFormatCodec.ComponentSize(Format);

        public bool Equals(VertexStreamElement other) =>
            Channel == other.Channel && Format == other.Format && Dimension == other.Dimension &&
            Stream == other.Stream && Offset == other.Offset;

        public override bool Equals(object obj) => obj is VertexStreamElement other && Equals(other);

        public override int GetHashCode() =>
            ((((int)Channel * 31 + (int)Format) * 31 + Dimension) * 31 + Stream) * 31 + Offset;
    }
}
