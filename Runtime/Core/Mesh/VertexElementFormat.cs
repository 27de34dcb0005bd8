// How one component of a raw vertex-stream element is stored; numbered as Unity's VertexAttributeFormat.
namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Storage of each component of a <see cref="VertexStreamElement"/>. The values are those of
    /// UnityEngine.Rendering.VertexAttributeFormat for the formats that hold real numbers (Float32 = 0 ... SNorm16 = 5);
    /// the integer formats (UInt8 and up), which Unity uses for blend indices, are not supported.
    /// Normalized formats follow the graphics APIs' rules: UNorm maps 0..max to 0..1; SNorm maps -max..max to -1..1,
    /// and the most negative code (-128, -32768) also decodes to -1.
    /// </summary>
    public enum VertexElementFormat
    {
        /// <summary>IEEE 754 single precision, 4 bytes.</summary>
        Float32 = 0,
        /// <summary>IEEE 754 half precision, 2 bytes (11 significant bits; largest finite value 65504).</summary>
        Float16 = 1,
        /// <summary>Unsigned normalized byte: code / 255.</summary>
        UNorm8 = 2,
        /// <summary>Signed normalized byte: max(code / 127, -1).</summary>
        SNorm8 = 3,
        /// <summary>Unsigned normalized 16-bit: code / 65535.</summary>
        UNorm16 = 4,
        /// <summary>Signed normalized 16-bit: max(code / 32767, -1).</summary>
        SNorm16 = 5,
    }
}
