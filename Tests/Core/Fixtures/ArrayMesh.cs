// Builds small position-only MeshBuffers from managed arrays, for hand-made test meshes.
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fixtures
{
    /// <summary>Hand-made meshes for tests: positions and indices as given, one submesh (or one per range).</summary>
    public static class ArrayMesh
    {
        /// <summary>A positions-only mesh with one submesh of all <paramref name="indices"/>, from
        /// <paramref name="allocator"/>; the caller disposes it. Indices are copied unchecked.</summary>
        public static MeshBuffers Create(float3[] positions, int[] indices, AllocatorManager.AllocatorHandle allocator)
        {
            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, positions.Length, indices.Length, 1, allocator);
            for (int i = 0; i < positions.Length; i++)
                mesh.Positions.Add(positions[i]);
            for (int i = 0; i < indices.Length; i++)
                mesh.Indices.Add(indices[i]);
            mesh.CloseSubMesh();
            return mesh;
        }

        /// <summary>
        /// The unit cube [0, 1]^3 with 8 shared corners and 12 outward triangles (corner i has x = bit 0, y = bit 1,
        /// z = bit 2 of i), optionally scaled by <paramref name="size"/> and moved by <paramref name="offset"/>.
        /// </summary>
        public static MeshBuffers Cube(float3 size, float3 offset, AllocatorManager.AllocatorHandle allocator)
        {
            var positions = new float3[8];
            for (int i = 0; i < 8; i++)
                positions[i] = new float3(i & 1, (i >> 1) & 1, (i >> 2) & 1) * size + offset;
            return Create(positions, CubeIndices, allocator);
        }

        /// <summary>Outward triangles of the 8-corner cube of <see cref="Cube"/>.</summary>
        public static int[] CubeIndices => new[]
        {
            0, 2, 3, 0, 3, 1, // -z
            4, 5, 7, 4, 7, 6, // +z
            0, 4, 6, 0, 6, 2, // -x
            1, 3, 7, 1, 7, 5, // +x
            0, 1, 5, 0, 5, 4, // -y
            2, 6, 7, 2, 7, 3, // +y
        };
    }
}
