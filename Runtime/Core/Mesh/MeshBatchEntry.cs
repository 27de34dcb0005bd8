// Where one mesh of a MeshBatch lives in the batch's shared buffers.
using System;

namespace RealtimeDestruction.Core
{
    /// <summary>Ranges of one mesh inside a <see cref="MeshBatch"/>. Indices of the mesh are local (0 is its
    /// first vertex); its submesh ranges are relative to <see cref="IndexStart"/>.</summary>
    [Serializable]
    public struct MeshBatchEntry
    {
        public int VertexStart;
        public int VertexCount;
        public int IndexStart;
        public int IndexCount;
        public int SubMeshStart;
        public int SubMeshCount;
    }
}
