// The piece budget holds for inputs of many separate parts: the largest parts are pieces, the smallest stay together.
using System.Collections.Generic;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class PieceBudgetTests
    {
        // `count` disjoint triangles on a grid (a triangle soup), each with its own three vertices.
        static MeshBuffers Soup(int count)
        {
            var positions = new float3[3 * count];
            var indices = new int[3 * count];
            for (int t = 0; t < count; t++)
            {
                var o = new float3(t % 50, (t / 50) % 50, t / 2500) * 2f;
                positions[3 * t] = o;
                positions[3 * t + 1] = o + new float3(1f, 0f, 0f);
                positions[3 * t + 2] = o + new float3(0f, 1f, 0f);
                indices[3 * t] = 3 * t;
                indices[3 * t + 1] = 3 * t + 1;
                indices[3 * t + 2] = 3 * t + 2;
            }
            return ArrayMesh.Create(positions, indices, Allocator.Persistent);
        }

        static int Triangles(in FractureResult result, int piece) => result.Meshes.Entries[piece].IndexCount / 3;

        [Test]
        public void TriangleSoup_OfMorePartsThanTheBudget_GivesAtMostTheBudget([Values(0, 3)] int generations)
        {
            var soup = Soup(2000);
            var settings = FractureInvariantTests.SettingsFor(soup, generations, 1u);
            Assert.That(settings.MaxPieces, Is.EqualTo(256), "the default budget");
            var result = RealtimeDestruction.Core.Fracture.Run(soup, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Status, Is.EqualTo(CutStatus.Valid));
                Assert.That(result.Count, Is.EqualTo(settings.MaxPieces), "the budget, not 2,000 pieces");
                Assert.That((result.Notes & FractureNotes.PartsMerged) != 0, Is.True, "the merge is reported");
                int triangles = 0, largest = 0;
                for (int i = 0; i < result.Count; i++)
                {
                    triangles += Triangles(result, i);
                    largest = math.max(largest, Triangles(result, i));
                }
                if (generations == 0)
                {
                    Assert.That(triangles, Is.EqualTo(2000), "no triangle lost or added");
                    Assert.That(largest, Is.EqualTo(2000 - 255), "255 parts of their own, the other 1,745 together");
                }
                else
                {
                    Assert.That(triangles, Is.GreaterThanOrEqualTo(2000), "cuts only add triangles");
                }
            }
            finally
            {
                result.Dispose();
                soup.Dispose();
            }
        }

        // Parts of different sizes: first 20 single triangles, then 10 cubes. With a budget of 5, the first four
        // cubes (the largest parts, ties taken in order) are pieces; the triangles and the other six cubes are one
        // piece, numbered by its first triangle, so it comes first.
        [Test]
        public void MixedParts_OverTheBudget_TheLargestStay_TheSmallestAreOnePiece()
        {
            var positions = new List<float3>();
            var indices = new List<int>();
            for (int t = 0; t < 20; t++)
            {
                var o = new float3(3f * t, -5f, 0f);
                indices.AddRange(new[] { positions.Count, positions.Count + 1, positions.Count + 2 });
                positions.AddRange(new[] { o, o + new float3(1f, 0f, 0f), o + new float3(0f, 1f, 0f) });
            }
            for (int c = 0; c < 10; c++)
            {
                int start = positions.Count;
                for (int i = 0; i < 8; i++)
                    positions.Add(new float3(i & 1, (i >> 1) & 1, (i >> 2) & 1) + new float3(3f * c, 0f, 0f));
                foreach (int i in ArrayMesh.CubeIndices)
                    indices.Add(start + i);
            }
            var mesh = ArrayMesh.Create(positions.ToArray(), indices.ToArray(), Allocator.Persistent);
            var settings = FractureInvariantTests.SettingsFor(mesh, 0, 1u);
            settings.MaxPieces = 5;
            var result = RealtimeDestruction.Core.Fracture.Run(mesh, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Count, Is.EqualTo(5));
                Assert.That(Triangles(result, 0), Is.EqualTo(20 + 6 * 12), "the merged piece: 20 triangles and 6 cubes");
                for (int i = 1; i < 5; i++)
                {
                    Assert.That(Triangles(result, i), Is.EqualTo(12), "piece " + i + " is one cube");
                    var bounds = result.Pieces[i].Bounds;
                    Assert.That(bounds.Min.x, Is.EqualTo(3f * (i - 1)), "piece " + i + " is cube " + (i - 1));
                }
                Assert.That((result.Notes & FractureNotes.PartsMerged) != 0, Is.True);
            }
            finally
            {
                result.Dispose();
                mesh.Dispose();
            }
        }

        [Test]
        public void PartsWithinTheBudget_AreNotMerged()
        {
            var soup = Soup(40);
            var settings = FractureInvariantTests.SettingsFor(soup, 0, 1u);
            var result = RealtimeDestruction.Core.Fracture.Run(soup, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Count, Is.EqualTo(40));
                Assert.That(result.Notes & FractureNotes.PartsMerged, Is.EqualTo(FractureNotes.None));
            }
            finally
            {
                result.Dispose();
                soup.Dispose();
            }
        }

        [Test]
        public void ABudgetOfOne_KeepsTheWholeInputAsOnePiece()
        {
            var soup = Soup(30);
            var settings = FractureInvariantTests.SettingsFor(soup, 4, 1u);
            settings.MaxPieces = 1;
            var result = RealtimeDestruction.Core.Fracture.Run(soup, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Count, Is.EqualTo(1));
                Assert.That(Triangles(result, 0), Is.EqualTo(30));
                Assert.That((result.Notes & FractureNotes.PartsMerged) != 0, Is.True);
            }
            finally
            {
                result.Dispose();
                soup.Dispose();
            }
        }

        // A convex piece always cuts into exactly two, so with generations to spare a fracture of a convex shape fills
        // its budget exactly: not one piece over it, and not one under (a cut that would make the count equal to the
        // budget is allowed). Odd budgets split unevenly between the two halves of a generation's pieces.
        [Test]
        public void ConvexShape_WithGenerationsToSpare_FillsTheBudgetExactly([Values(2, 3, 5, 8, 13, 21)] int maxPieces)
        {
            var shapes = new[]
            {
                IcosphereShape.Create(1f, 2, Allocator.Persistent),
                BoxShape.Create(new float3(2f, 1f, 0.5f), Allocator.Persistent),
            };
            try
            {
                for (int s = 0; s < shapes.Length; s++)
                for (uint seed = 1; seed <= 3; seed++)
                {
                    var settings = FractureInvariantTests.SettingsFor(shapes[s], FractureSettings.MaxGenerations, seed);
                    settings.MaxPieces = maxPieces;
                    var result = RealtimeDestruction.Core.Fracture.Run(shapes[s], settings, Allocator.Persistent);
                    try
                    {
                        string context = "shape " + s + " seed " + seed + " budget " + maxPieces;
                        Assert.That(result.Status, Is.EqualTo(CutStatus.Valid), context);
                        Assert.That(result.Count, Is.EqualTo(maxPieces), context + ": the budget filled exactly");
                        FractureInvariantTests.CheckPieces(shapes[s], settings, result, context);
                    }
                    finally
                    {
                        result.Dispose();
                    }
                }
            }
            finally
            {
                foreach (var shape in shapes)
                    shape.Dispose();
            }
        }
    }
}
