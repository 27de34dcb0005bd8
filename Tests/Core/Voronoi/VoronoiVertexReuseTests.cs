// The Voronoi local kernel writes each vertex once: a triangle kept as it is and a clipped one sharing an input vertex
// share its output vertex.
using System.Collections.Generic;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;

namespace RealtimeDestruction.Tests.Core.Voronoi
{
    [Timeout(120000)]
    public class VoronoiVertexReuseTests
    {
        /// <summary>
        /// No piece's surface (its submeshes but the interior one, whose cap vertices repeat the section's positions
        /// with the cap's attributes) uses two vertices equal in position and in every attribute (the input holds none
        /// either): the kernel writes the triangles inside every cell plane straight from the input's vertices and makes
        /// surface points only for the clipped ones, so an input vertex that both use must come out as one vertex. A
        /// second copy would still be closed at the weld and add up, so only this count sees it. (The snap moves close
        /// vertices onto one position and keeps them apart, so a piece it changed may repeat a position: the open
        /// bunny's first piece into 64 cells does; these meshes' pieces are not snapped.)
        /// </summary>
        [TestCase("icosphere-5", 64)]
        [TestCase("spot.obj", 64)]
        [TestCase("cow.obj", 32)]
        [TestCase("fandisk.obj", 64)]
        [TestCase("rocker-arm.obj", 64)]
        public void NoPieceHoldsTwoEqualVertices(string name, int cells)
        {
            var mesh = name == "icosphere-5" ? IcosphereShape.Create(1f, 5, Allocator.Persistent) : TestMeshes.Load(name, Allocator.Persistent);
            var operation = new FractureOperation();
            try
            {
                Assert.That(EqualPairs(mesh.Positions.AsArray(), mesh.Attributes.AsArray(), mesh.Indices.AsArray(), 0,
                    new SubMeshRange(0, mesh.IndexCount), mesh.Layout.Stride), Is.EqualTo(0), name + ": the input's own equal vertices");
                var settings = VoronoiInvariants.SettingsFor(mesh, cells, 1u, 0.5f);
                var result = operation.Run(mesh, settings).CompleteInPlace();
                Assert.That(result.Count, Is.GreaterThan(cells / 2), name + ": pieces");
                int stride = result.Meshes.Layout.Stride, surfaces = 0;
                for (int i = 0; i < result.Count; i++)
                {
                    MeshBatchEntry entry = result.Meshes.Entries[i];
                    // The surface: every submesh before the interior one (the last), back to back from the piece's first
                    // index (submesh ranges are the piece's own).
                    SubMeshRange interior = result.Meshes.SubMeshes[entry.SubMeshStart + entry.SubMeshCount - 1];
                    var surface = new SubMeshRange(entry.IndexStart, interior.IndexStart);
                    surfaces += surface.IndexCount > 0 ? 1 : 0;
                    Assert.That(EqualPairs(result.Meshes.Positions.AsArray(), result.Meshes.Attributes.AsArray(),
                        result.Meshes.Indices.AsArray(), entry.VertexStart, surface, stride), Is.EqualTo(0),
                        name + ": piece " + i + "'s equal surface vertices");
                }
                // A cell inside the mesh gives a piece of caps alone; most pieces hold some of the surface.
                Assert.That(surfaces, Is.GreaterThan(result.Count / 2), name + ": pieces with some of the surface");
            }
            finally
            {
                operation.Dispose();
                mesh.Dispose();
            }
        }

        // How many of the vertices the triangles of `range` use (indices relative to `vertexStart`) equal another of them
        // in position and attributes.
        static int EqualPairs(NativeArray<Unity.Mathematics.float3> positions, NativeArray<float> attributes, NativeArray<int> indices,
            int vertexStart, SubMeshRange range, int stride)
        {
            var used = new HashSet<int>();
            for (int i = range.IndexStart; i < range.IndexStart + range.IndexCount; i++)
                used.Add(vertexStart + indices[i]);
            var seen = new HashSet<string>();
            int equal = 0;
            var key = new System.Text.StringBuilder();
            foreach (int v in used)
            {
                key.Clear();
                Unity.Mathematics.float3 p = positions[v];
                key.Append(Unity.Mathematics.math.asint(p.x)).Append(',')
                    .Append(Unity.Mathematics.math.asint(p.y)).Append(',')
                    .Append(Unity.Mathematics.math.asint(p.z));
                for (int a = 0; a < stride; a++)
                    key.Append(',').Append(Unity.Mathematics.math.asint(attributes[v * stride + a]));
                if (!seen.Add(key.ToString()))
                    equal++;
            }
            return equal;
        }
    }
}
