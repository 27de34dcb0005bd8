// One submesh of MeshBuffers: a contiguous run of the index list.
using System;

namespace RealtimeDestruction.Core
{
    /// <summary>A submesh: <see cref="IndexCount"/> indices (a multiple of 3, triangles) from <see cref="IndexStart"/>.</summary>
    [Serializable]
    public struct SubMeshRange : IEquatable<SubMeshRange>
    {
        public int IndexStart;
        public int IndexCount;

        public SubMeshRange(int indexStart, int indexCount)
        {
            IndexStart = indexStart;
            IndexCount = indexCount;
        }

        public int TriangleCount => IndexCount / 3;

        public bool Equals(SubMeshRange other) => IndexStart == other.IndexStart && IndexCount == other.IndexCount;
        public override bool Equals(object obj) => obj is SubMeshRange other && Equals(other);
        public override int GetHashCode() => IndexStart * 397 ^ IndexCount;
    }
}
