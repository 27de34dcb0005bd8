// EdgeAnalysisScratch at its boundaries: the exact edge analysis in a reused scratch whose buffers hold stale values
// (the same small value in every element, up to each list's whole capacity) reports what a fresh analysis does, so it
// initialises every element it reads; and it writes nothing past the length it gives each list, so a list that has
// only the room the analysis asked for is never overrun.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Analysis
{
    public unsafe class EdgeAnalysisScratchBoundaryTests
    {
        // Larger than any list the meshes below need, so the analysis resizes within the capacity and the pointers
        // read before and after it are the same buffers.
        const int k_Room = 8192;

        static void Fill<T>(ref NativeList<T> list, T value) where T : unmanaged
        {
            list.ResizeUninitialized(k_Room);
            T* p = list.GetUnsafePtr();
            for (int i = 0; i < list.Capacity; i++)
                p[i] = value;
            list.Clear();
        }

        static void Poison(ref EdgeAnalysisScratch scratch, int value)
        {
            Fill(ref scratch.WeldTable, value);
            Fill(ref scratch.Ids, value);
            Fill(ref scratch.Start, value);
            Fill(ref scratch.Entries, value);
            Fill(ref scratch.Stamp, value);
            Fill(ref scratch.Uses, new int2(value + 5, value + 2));
            Fill(ref scratch.Components, value);
        }

        // The first element past the list's length that the analysis changed, or -1.
        static int FirstWrittenPastTheEnd<T>(NativeList<T> list, T value) where T : unmanaged, System.IEquatable<T>
        {
            T* p = list.GetUnsafePtr();
            for (int i = list.Length; i < list.Capacity; i++)
                if (!p[i].Equals(value))
                    return i;
            return -1;
        }

        static void AssertNothingPastTheEnds(in EdgeAnalysisScratch scratch, int value, string what)
        {
            Assert.That(scratch.Ids.Capacity, Is.EqualTo(k_Room), "the buffers were not reallocated");
            Assert.That(FirstWrittenPastTheEnd(scratch.WeldTable, value), Is.EqualTo(-1), what + ": WeldTable");
            Assert.That(FirstWrittenPastTheEnd(scratch.Ids, value), Is.EqualTo(-1), what + ": Ids");
            Assert.That(FirstWrittenPastTheEnd(scratch.Start, value), Is.EqualTo(-1), what + ": Start");
            Assert.That(FirstWrittenPastTheEnd(scratch.Entries, value), Is.EqualTo(-1), what + ": Entries");
            Assert.That(FirstWrittenPastTheEnd(scratch.Stamp, value), Is.EqualTo(-1), what + ": Stamp");
            Assert.That(FirstWrittenPastTheEnd(scratch.Uses, new int2(value + 5, value + 2)), Is.EqualTo(-1), what + ": Uses");
            Assert.That(FirstWrittenPastTheEnd(scratch.Components, value), Is.EqualTo(-1), what + ": Components");
        }

        static MeshBuffers[] Meshes()
        {
            return new[]
            {
                // Seams: 24 vertices welded to 8 corners.
                BoxShape.Create(new float3(1f, 2f, 3f), Allocator.Persistent),
                IcosphereShape.Create(1f, 2, Allocator.Persistent),
                TorusShape.Create(2f, 0.5f, 12, 8, Allocator.Persistent),
                // Open and non-manifold, with an unused vertex and three degenerate triangles, one per pair of
                // corners that can coincide (first and second, second and third, third and first).
                ArrayMesh.Create(
                    new[] { new float3(0f), new float3(1f, 0f, 0f), new float3(0f, 1f, 0f), new float3(0f, 0f, 1f), new float3(5f) },
                    new[] { 0, 1, 2, 0, 1, 3, 1, 0, 2, 2, 2, 3, 0, 1, 3, 1, 3, 3, 3, 0, 3 }, Allocator.Persistent),
                CubeWithATrailingPartialTriangle(),
                // No vertices: the one triangle is invalid.
                ArrayMesh.Create(new float3[0], new[] { 0, 1, 2 }, Allocator.Persistent),
            };
        }

        // The unit cube's 8 corners and 12 triangles, then a partial triangle (7, 1) whose third index, 2, lies in the
        // list's capacity just past its length: read as a 13th triangle it would open three edges of the cube.
        static MeshBuffers CubeWithATrailingPartialTriangle()
        {
            int[] cube = ArrayMesh.CubeIndices;
            var indices = new int[cube.Length + 2];
            System.Array.Copy(cube, indices, cube.Length);
            indices[cube.Length] = 7;
            indices[cube.Length + 1] = 1;
            var positions = new float3[8];
            for (int i = 0; i < 8; i++)
                positions[i] = new float3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
            MeshBuffers mesh = ArrayMesh.Create(positions, indices, Allocator.Persistent);
            mesh.Indices.Capacity = 64;
            mesh.Indices.GetUnsafePtr()[indices.Length] = 2;
            return mesh;
        }

        static EdgeReport Report(int triangles, int degenerate, int welded, int used, int edges, int boundary,
            int nonManifold, int misoriented, int components)
        {
            return new EdgeReport
            {
                TriangleCount = triangles, DegenerateTriangles = degenerate, WeldedVertexCount = welded,
                UsedVertexCount = used, EdgeCount = edges, BoundaryEdges = boundary, NonManifoldEdges = nonManifold,
                MisorientedEdges = misoriented, Components = components,
            };
        }

        // The meshes' reports, from their known topology: the box's 8 corners, 18 edges and 12 triangles; the
        // icosphere of 2 subdivisions, V = 162, E = 480, F = 320; the 12 x 8 torus, V = 96, E = 288, F = 192 (genus 1);
        // the open mesh's edge 0-1 used by four triangles (three of them 0 -> 1), 1-2 and 0-2 once each way, 1-3
        // and 0-3 twice the same way; the cube with a trailing partial triangle, the cube's; no vertices, one invalid
        // triangle and nothing else.
        static readonly EdgeReport[] k_Expected =
        {
            Report(12, 0, 8, 8, 18, 0, 0, 0, 1),
            Report(320, 0, 162, 162, 480, 0, 0, 0, 1),
            Report(192, 0, 96, 96, 288, 0, 0, 0, 1),
            Report(7, 3, 5, 4, 5, 0, 1, 3, 1),
            Report(12, 0, 8, 8, 18, 0, 0, 0, 1),
            new EdgeReport { TriangleCount = 1, InvalidTriangles = 1 },
        };

        // Expected reports are literals, not a fresh analysis: an analysis that overruns a list crashes when its
        // lists have only the room it asked for, and this test must fail as an assertion first.
        [Test]
        public void StaleScratch_GivesTheKnownReport_AndNothingIsWrittenPastTheLengths([Values(0, 1, 2, 3)] int stale)
        {
            MeshBuffers[] meshes = Meshes();
            var scratch = new EdgeAnalysisScratch(Allocator.Persistent);
            try
            {
                for (int i = 0; i < meshes.Length; i++)
                {
                    Poison(ref scratch, stale);
                    EdgeReport actual = MeshStats.AnalyzeEdgesExact(meshes[i], ref scratch);
                    AssertNothingPastTheEnds(scratch, stale, "mesh " + i);
                    Assert.That(actual, Is.EqualTo(k_Expected[i]), "mesh " + i);

                    Poison(ref scratch, stale);
                    bool closed = MeshStats.IsClosedAndOrientedExact(meshes[i], ref scratch);
                    AssertNothingPastTheEnds(scratch, stale, "closedness only, mesh " + i);
                    Assert.That(closed, Is.EqualTo(k_Expected[i].IsClosedAndOriented), "closedness only, mesh " + i);
                }
            }
            finally
            {
                scratch.Dispose();
                for (int i = 0; i < meshes.Length; i++)
                    meshes[i].Dispose();
            }
        }

        [Test]
        public void MeshNeverCreated_IsNotClosed_AndHasAnEmptyReport()
        {
            var scratch = new EdgeAnalysisScratch(Allocator.Persistent);
            try
            {
                Assert.That(MeshStats.IsClosedAndOrientedExact(default(MeshBuffers), ref scratch), Is.False);
                Assert.That(MeshStats.AnalyzeEdgesExact(default(MeshBuffers), ref scratch), Is.EqualTo(default(EdgeReport)));
            }
            finally
            {
                scratch.Dispose();
            }
        }

        [Test]
        public void FreshAnalysis_GivesTheKnownReports()
        {
            MeshBuffers[] meshes = Meshes();
            try
            {
                for (int i = 0; i < meshes.Length; i++)
                    Assert.That(MeshStats.AnalyzeEdges(meshes[i], 0f, Allocator.Persistent), Is.EqualTo(k_Expected[i]), "mesh " + i);
                Assert.That(k_Expected[2].Genus, Is.EqualTo(1), "the torus");
            }
            finally
            {
                for (int i = 0; i < meshes.Length; i++)
                    meshes[i].Dispose();
            }
        }
    }
}
