// Whole fractures of closed meshes: every piece closed, inside the input's bounds, volumes adding up.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class FractureInvariantTests
    {
        internal static FractureSettings SettingsFor(in MeshBuffers mesh, int generations, uint seed)
        {
            var bounds = MeshStats.Bounds(mesh);
            var settings = FractureSettings.Default;
            settings.Generations = generations;
            settings.Seed = seed;
            settings.ImpactPoint = new float3(bounds.Center.x, bounds.Max.y, bounds.Center.z);
            settings.ImpactDirection = new float3(0f, -1f, 0f);
            settings.Density = 2500f;
            return settings;
        }

        /// <summary>The plane cuts' absolute tolerance on this input (relative tolerance times the input's scale); the
        /// pieces are smaller, so their cuts' tolerance is at most this.</summary>
        internal static float CutTolerance(in MeshBuffers input, in FractureSettings settings)
        {
            var bounds = MeshStats.Bounds(input);
            float scale = math.max(math.length(bounds.Max - bounds.Min), math.cmax(math.max(math.abs(bounds.Min), math.abs(bounds.Max))));
            return settings.Cut.RelativeTolerance * scale;
        }

        /// <summary>Every piece closed and oriented, one component (or one and dust joined to it, see
        /// <see cref="CheckDustJoinedToLargest"/>), inside the input's bounds, well formed (unit normals and tangents,
        /// tangent signs +-1), caps facing out (with normals), its own id, bounds and exact mass; the result's batch
        /// tiled entry after entry; the volumes add up to the input's within <paramref name="volumeTolerance"/> of it,
        /// and the masses.</summary>
        internal static void CheckPieces(in MeshBuffers input, in FractureSettings settings, in FractureResult result, string context,
            double volumeTolerance = 1e-5)
        {
            Assert.That(result.Status, Is.EqualTo(CutStatus.Valid), context);
            Assert.That(result.Count, Is.GreaterThan(0), context);
            Assert.That(result.Count, Is.LessThanOrEqualTo(settings.MaxPieces), context + ": piece budget");
            double volume = MeshStats.SignedVolume(input);
            var bounds = MeshStats.Bounds(input);
            float slack = 1e-4f * math.length(bounds.Max - bounds.Min);
            double sumVolume = 0, sumMass = 0;
            MeshAssert.BatchIsWellFormed(result.Meshes, context);
            Assert.That(result.Meshes.Count, Is.EqualTo(result.Count), context + ": one mesh per piece");
            // A cap sliver no higher than twice the cuts' tolerance may face any way; so may one no higher than eight
            // welds: a snapped vertex (PieceSnap) moves by up to the weld in each coordinate, which tilts a triangle of
            // that height past the check's 8 degrees.
            float tolerance = math.max(CutTolerance(input, settings), 4f * PieceSnap.Weld);
            var ids = new System.Collections.Generic.HashSet<int>();
            var piece = new MeshBuffers(input.Layout, 64, 64, 4, Allocator.Persistent);
            try
            {
                for (int i = 0; i < result.Count; i++)
                {
                    result.Meshes.CopyTo(i, ref piece);
                    string at = context + ": piece " + i;
                    Assert.That(piece.SubMeshCount, Is.EqualTo(input.SubMeshCount + 1), at + " submeshes");
                    MeshAssert.IsWellFormed(piece, at);
                    if (piece.Layout.HasNormals)
                        CutAssert.CapsFaceTheirNormals(piece, input.SubMeshCount, tolerance, at);
                    FracturePiece info = result.Pieces[i];
                    Assert.That(ids.Add(info.Id), Is.True, at + " has an id of its own");
                    Assert.That(info.Generation, Is.InRange(0, settings.Generations), at + " generation");
                    var pieceBounds = MeshStats.Bounds(piece);
                    // Exactly: a piece's bounds are those of its final positions, after the snap moved any.
                    Assert.That(info.Bounds.Min, Is.EqualTo(pieceBounds.Min), at + " bounds are its mesh's (min)");
                    Assert.That(info.Bounds.Max, Is.EqualTo(pieceBounds.Max), at + " bounds are its mesh's (max)");
                    // Exactly closed: every edge shared by two triangles with bit-identical positions (no weld
                    // tolerance at all, so no crack of any size hides).
                    float weld = 0f;
                    var edges = MeshStats.AnalyzeEdges(piece, weld, Allocator.Temp);
                    Assert.That(edges.IsClosedAndOriented, Is.True, context + ": piece " + i + " closed (boundary " + edges.BoundaryEdges + ", non-manifold " + edges.NonManifoldEdges + ")");
                    if (edges.Components != 1)
                        CheckDustJoinedToLargest(piece, volume, context + ": piece " + i);
                    Assert.That(bounds.Contains(pieceBounds, slack), Is.True, context + ": piece " + i + " inside the input's bounds");
                    double v = MeshStats.SignedVolume(piece);
                    Assert.That(v, Is.GreaterThan(0.0), context + ": piece " + i + " volume");
                    sumVolume += v;
                    Assert.That(info.Mass.IsFallback, Is.False, context + ": piece " + i + " exact mass");
                    Assert.That(info.Mass.Volume, Is.EqualTo(v).Within(1e-5 * System.Math.Abs(volume) + 1e-9), context + ": piece " + i + " mass volume");
                    sumMass += info.Mass.Mass;
                }
            }
            finally
            {
                piece.Dispose();
            }
            Assert.That(sumVolume, Is.EqualTo(volume).Within(volumeTolerance * System.Math.Abs(volume)), context + ": volumes add up");
            Assert.That(sumMass, Is.EqualTo(volume * settings.Density).Within(System.Math.Max(1e-4, volumeTolerance) * System.Math.Abs(volume) * settings.Density),
                context + ": masses add up");
        }

        /// <summary>A piece of several components is one component and dust that stayed with it: every component
        /// but the largest holds less than the volume floor of the input's volume, the largest at least the floor.</summary>
        internal static void CheckDustJoinedToLargest(in MeshBuffers piece, double inputVolume, string context)
        {
            double floor = FractureSettings.MinPieceVolumeFraction * System.Math.Abs(inputVolume);
            var parts = new MeshBatch(piece.Layout, 64, 64, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            var part = new MeshBuffers(piece.Layout, 64, 64, 4, Allocator.Persistent);
            try
            {
                int count = IslandSplitter.Split(piece, ref parts, ref scratch);
                Assert.That(count, Is.GreaterThan(1), context + ": components");
                double largest = 0;
                int belowFloor = 0;
                for (int p = 0; p < count; p++)
                {
                    parts.CopyTo(p, ref part);
                    double v = System.Math.Abs(MeshStats.SignedVolume(part));
                    largest = System.Math.Max(largest, v);
                    if (v < floor)
                        belowFloor++;
                }
                Assert.That(largest, Is.GreaterThanOrEqualTo(floor), context + ": its largest component");
                Assert.That(belowFloor, Is.EqualTo(count - 1), context + ": every other component is dust");
            }
            finally
            {
                part.Dispose();
                scratch.Dispose();
                parts.Dispose();
            }
        }

        [Test]
        public void RealClosedMeshes_Seeds1To20_Generations1To6_PiecesClosedAndVolumeConserved(
            [Values("spot.obj", "cow.obj", "fandisk.obj", "rocker-arm.obj")] string file)
        {
            var mesh = TestMeshes.Load(file, Allocator.Persistent);
            var operation = new FractureOperation();
            try
            {
                for (uint seed = 1; seed <= 20; seed++)
                {
                    int generations = 1 + (int)(seed - 1) % 6;
                    var settings = SettingsFor(mesh, generations, seed);
                    operation.Run(mesh, settings);
                    var result = operation.Complete(Allocator.Persistent);
                    try
                    {
                        CheckPieces(mesh, settings, result, file + " seed " + seed + " generations " + generations);
                    }
                    finally
                    {
                        result.Dispose();
                    }
                }
            }
            finally
            {
                operation.Dispose();
                mesh.Dispose();
            }
        }

        [Test]
        public void ProceduralShapes_EveryGeneration_PiecesClosedAndVolumeConserved([Values(1, 2, 3, 4, 5, 6)] int generations)
        {
            var shapes = new[]
            {
                BoxShape.Create(new float3(1f, 0.5f, 2f), Allocator.Persistent),
                TorusShape.Create(1f, 0.3f, 32, 16, Allocator.Persistent),
                BoxWithHoleShape.Create(new float3(2f, 1f, 1.5f), new float2(1f, 0.5f), Allocator.Persistent),
                UvSphereShape.Create(1f, 24, 12, Allocator.Persistent),
                IcosphereShape.Create(1f, 2, Allocator.Persistent),
            };
            try
            {
                for (int s = 0; s < shapes.Length; s++)
                for (uint seed = 1; seed <= 3; seed++)
                {
                    var settings = SettingsFor(shapes[s], generations, seed);
                    var result = RealtimeDestruction.Core.Fracture.Run(shapes[s], settings, Allocator.Persistent);
                    try
                    {
                        CheckPieces(shapes[s], settings, result, "shape " + s + " seed " + seed);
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

        // A tetrahedron whose apex is its last vertex, the only one at the top: every piece's bounds are its mesh's,
        // the apex included, from the uncut input (generation 0) through the cut pieces.
        [Test]
        public void Tetrahedron_ApexLast_EveryGeneration_PiecesClosedWithTheirOwnBounds([Values(0, 1, 2, 4)] int generations)
        {
            var positions = new[]
            {
                new float3(-1f, 0f, -1f), new float3(1f, 0f, -1f), new float3(0f, 0f, 1.2f), new float3(0.1f, 1.5f, -0.2f),
            };
            var indices = new[] { 0, 1, 2, 0, 3, 1, 1, 3, 2, 2, 3, 0 };
            var tetrahedron = ArrayMesh.Create(positions, indices, Allocator.Persistent);
            try
            {
                Assert.That(MeshStats.SignedVolume(tetrahedron), Is.GreaterThan(0.0), "wound outward");
                for (uint seed = 1; seed <= 4; seed++)
                {
                    var settings = SettingsFor(tetrahedron, generations, seed);
                    var result = RealtimeDestruction.Core.Fracture.Run(tetrahedron, settings, Allocator.Persistent);
                    try
                    {
                        CheckPieces(tetrahedron, settings, result, "tetrahedron, generations " + generations + ", seed " + seed);
                        if (generations == 0)
                            Assert.That(result.Pieces[0].Bounds.Max.y, Is.EqualTo(1.5f), "the apex is in the bounds");
                    }
                    finally
                    {
                        result.Dispose();
                    }
                }
            }
            finally
            {
                tetrahedron.Dispose();
            }
        }
    }
}
