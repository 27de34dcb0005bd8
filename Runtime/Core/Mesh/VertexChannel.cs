// Which vertex attribute a raw vertex-stream element holds; numbered as Unity's VertexAttribute.
namespace RealtimeDestruction.Core
{
    /// <summary>
    /// A vertex attribute of a raw vertex buffer (<see cref="VertexStreamLayout"/>). The values are those of
    /// UnityEngine.Rendering.VertexAttribute (Position = 0 ... TexCoord7 = 11), so the glue converts either way with a
    /// cast; skinning attributes (BlendWeight, BlendIndices) have no counterpart because fracture does not carry them.
    /// </summary>
    public enum VertexChannel
    {
        Position = 0,
        Normal = 1,
        Tangent = 2,
        Color = 3,
        TexCoord0 = 4,
        TexCoord1 = 5,
        TexCoord2 = 6,
        TexCoord3 = 7,
        TexCoord4 = 8,
        TexCoord5 = 9,
        TexCoord6 = 10,
        TexCoord7 = 11,
    }
}
