// The cap triangles of a fracture's pieces, as corner positions, for tests that measure the cut planes.
using System.Collections.Generic;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fixtures
{
    /// <summary>Reads the triangles of the interior submesh (the caps) of every piece of a fracture result.</summary>
    public static class CapTriangles
    {
        /// <summary>Every cap triangle of every piece of <paramref name="result"/>, corners in index order; the
        /// interior submesh is the one after <paramref name="input"/>'s submeshes.</summary>
        public static List<float3x3> Of(in MeshBuffers input, in FractureResult result)
        {
            var triangles = new List<float3x3>();
            var piece = new MeshBuffers(input.Layout, 64, 64, 4, Allocator.Persistent);
            try
            {
                for (int i = 0; i < result.Count; i++)
                {
                    result.Meshes.CopyTo(i, ref piece);
                    SubMeshRange interior = piece.SubMeshes[input.SubMeshCount];
                    for (int t = interior.IndexStart; t < interior.IndexStart + interior.IndexCount; t += 3)
                        triangles.Add(new float3x3(piece.Positions[piece.Indices[t]], piece.Positions[piece.Indices[t + 1]],
                            piece.Positions[piece.Indices[t + 2]]));
                }
            }
            finally
            {
                piece.Dispose();
            }
            return triangles;
        }
    }
}
