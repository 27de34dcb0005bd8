// Checks mesh buffers before a kernel touches them, so bad input gets a status, not a crash.
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>Validation shared by the kernels: every failure maps to one <see cref="CutStatus"/> error.</summary>
    public static unsafe class MeshValidation
    {
        /// <summary>
        /// <see cref="CutStatus.Valid"/> when <paramref name="mesh"/> is usable: created, non-empty, finite positions,
        /// whole triangles, indices in range, submeshes tiling the index list in order, attribute stream of
        /// the layout's length, and <paramref name="interiorSubMesh"/> -1 or an existing submesh.
        /// Otherwise the first error found. O(vertices + indices).
        /// </summary>
        public static CutStatus Validate(in MeshBuffers mesh, int interiorSubMesh)
        {
            if (!mesh.IsCreated)
                return CutStatus.InvalidArguments;
            return Validate(MeshSource.From(mesh), interiorSubMesh);
        }

        /// <summary><see cref="Validate(in MeshBuffers, int)"/> of a mesh read in place.</summary>
        internal static CutStatus Validate(in MeshSource mesh, int interiorSubMesh)
        {
            int vertexCount = mesh.VertexCount;
            int indexCount = mesh.IndexCount;
            if (vertexCount == 0 || indexCount == 0)
                return CutStatus.EmptyMesh;
            if (indexCount % 3 != 0)
                return CutStatus.IndexCountNotMultipleOfThree;
            if (mesh.AttributeCount != vertexCount * mesh.Layout.Stride)
                return CutStatus.AttributeCountMismatch;

            float3* p = mesh.Positions;
            for (int i = 0; i < vertexCount; i++)
                if (!math.all(math.isfinite(p[i])))
                    return CutStatus.NonFinitePosition;

            int* indices = mesh.Indices;
            uint limit = (uint)vertexCount;
            for (int i = 0; i < indexCount; i++)
                if ((uint)indices[i] >= limit)
                    return CutStatus.IndexOutOfRange;

            int subMeshCount = mesh.SubMeshCount;
            if (subMeshCount == 0 || interiorSubMesh < -1 || interiorSubMesh >= subMeshCount)
                return CutStatus.InvalidSubMeshes;
            int expectedStart = 0;
            for (int s = 0; s < subMeshCount; s++)
            {
                SubMeshRange range = mesh.SubMeshes[s];
                if (range.IndexStart != expectedStart || range.IndexCount < 0 || range.IndexCount % 3 != 0)
                    return CutStatus.InvalidSubMeshes;
                expectedStart += range.IndexCount;
            }
            if (expectedStart != indexCount)
                return CutStatus.InvalidSubMeshes;
            return CutStatus.Valid;
        }
    }
}
