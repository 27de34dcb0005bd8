// No Voronoi piece holds two distinct vertices closer than the closedness weld (1e-6), so a weld never joins them.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Voronoi
{
    [Timeout(120000)]
    public class VoronoiSnapTests
    {
        /// <summary>How many pairs of vertices of <paramref name="mesh"/> lie within <paramref name="weld"/> of each
        /// other in every coordinate without being the same position.</summary>
        public static int ClosePairs(in MeshBuffers mesh, float weld)
        {
            int n = mesh.Positions.Length;
            var order = new int[n];
            var xs = new float[n];
            for (int i = 0; i < n; i++)
            {
                order[i] = i;
                xs[i] = mesh.Positions[i].x;
            }
            Array.Sort(xs, order);
            int pairs = 0;
            for (int a = 0; a < n; a++)
            {
                for (int b = a + 1; b < n && xs[b] - xs[a] <= weld; b++)
                {
                    float3 p = mesh.Positions[order[a]], q = mesh.Positions[order[b]];
                    if (!math.all(p == q) && math.cmax(math.abs(p - q)) <= weld)
                        pairs++;
                }
            }
            return pairs;
        }

        // A tetrahedron whose outer face is split around a point 4e-7 from its corner b: the snap moves that point onto
        // b, drops the two triangles that then have no area, and leaves the tetrahedron, closed, its volume kept.
        [Test]
        public void Snap_JoinsAPointWithinTheWeld_DropsTheFlatTriangles()
        {
            var positions = new[]
            {
                new float3(0f, 0f, 0f), new float3(1f, 0f, 0f), new float3(0f, 1f, 0f), new float3(0f, 0f, 1f),
                new float3(1f - 4e-7f, 2e-7f, 2e-7f),
            };
            var indices = new[] { 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 4, 2, 3, 4, 3, 1, 4 };
            var mesh = ArrayMesh.Create(positions, indices, Allocator.Persistent);
            var scratch = new VoronoiSnapScratch(Allocator.Persistent);
            try
            {
                Assert.That(ClosePairs(mesh, VoronoiSnap.Weld), Is.EqualTo(1));
                Assert.That(VoronoiSnap.Snap(ref mesh, ref scratch), Is.EqualTo(1), "one vertex moved");
                Assert.That(ClosePairs(mesh, VoronoiSnap.Weld), Is.EqualTo(0));
                Assert.That(mesh.IndexCount, Is.EqualTo(12), "the tetrahedron's four triangles are left");
                Assert.That(mesh.SubMeshes[0].IndexCount, Is.EqualTo(12));
                Assert.That(mesh.Positions[4], Is.EqualTo(mesh.Positions[1]), "the point is on b");
                var edges = MeshStats.AnalyzeEdges(mesh, 0f, Allocator.Temp);
                Assert.That(edges.IsClosedAndOriented, Is.True, "closed without a weld");
                Assert.That(MeshStats.SignedVolume(mesh), Is.EqualTo(1.0 / 6.0).Within(1e-6));
            }
            finally
            {
                scratch.Dispose();
                mesh.Dispose();
            }
        }

        [Test]
        public void Snap_LeavesAMeshWithoutClosePointsAlone()
        {
            var mesh = ArrayMesh.Cube(new float3(1f), float3.zero, Allocator.Persistent);
            var scratch = new VoronoiSnapScratch(Allocator.Persistent);
            try
            {
                Assert.That(VoronoiSnap.Snap(ref mesh, ref scratch), Is.EqualTo(0));
                Assert.That(mesh.IndexCount, Is.EqualTo(36));
            }
            finally
            {
                scratch.Dispose();
                mesh.Dispose();
            }
        }

        // The settings of `shatter cow.obj --pattern voronoi --pieces 128 -s 4` (the CLI's defaults: impact at the top
        // centre, downwards) and fandisk into 128 cells, seeds 1 to 3: cut points closer than 1e-6 left pieces that a
        // 1e-6 weld made non-manifold. Every piece closed after the weld, and no two distinct vertices within it.
        [TestCase("cow.obj", 4u)]
        [TestCase("fandisk.obj", 1u)]
        [TestCase("fandisk.obj", 2u)]
        [TestCase("fandisk.obj", 3u)]
        public void ManyCells_NoDistinctVerticesWithinTheWeld(string file, uint seed)
        {
            var mesh = TestMeshes.Load(file, Allocator.Persistent);
            var bounds = MeshStats.Bounds(mesh);
            var settings = FractureSettings.Default;
            settings.Pattern = FracturePattern.Voronoi;
            settings.CellCount = 128;
            settings.Seed = seed;
            settings.ImpactPoint = new float3(bounds.Center.x, bounds.Max.y, bounds.Center.z);
            settings.ImpactDirection = new float3(0f, -1f, 0f);
            var result = RealtimeDestruction.Core.Fracture.Run(mesh, settings, Allocator.Persistent);
            var piece = new MeshBuffers(mesh.Layout, 64, 64, 4, Allocator.Persistent);
            try
            {
                VoronoiInvariants.Check(mesh, settings, result, file + " seed " + seed, 1e-6, 1e-4f, false);
                for (int i = 0; i < result.Count; i++)
                {
                    result.Meshes.CopyTo(i, ref piece);
                    Assert.That(ClosePairs(piece, VoronoiInvariants.Weld), Is.EqualTo(0),
                        file + " seed " + seed + ": piece " + i + " distinct vertices within the weld");
                }
            }
            finally
            {
                piece.Dispose();
                result.Dispose();
                mesh.Dispose();
            }
        }
    }
}
