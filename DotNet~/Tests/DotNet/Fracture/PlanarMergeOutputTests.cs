// The pieces the benchmark fracture makes on .NET, pinned by a hash of their buffers: the planar-region merge is
// tuned for speed only, and any change to its output (vertices, attributes, indices, submeshes or their order)
// shows here. Float bit patterns are those of this build (Burst may round differently), so the test lives here and
// not in the package's Tests.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using RealtimeDestruction.Tests.Core.Fracture;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.DotNet.Fracture
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class PlanarMergeOutputTests
    {
        // FNV-1a over 32-bit words.
        static ulong Mix(ulong h, uint word)
        {
            for (int i = 0; i < 4; i++)
            {
                h ^= (word >> (8 * i)) & 0xFFu;
                h *= 1099511628211ul;
            }
            return h;
        }

        static unsafe ulong Mix(ulong h, float f) => Mix(h, *(uint*)&f);

        /// <summary>A hash of every piece in order: its positions and attributes (bit patterns), its indices and its
        /// submesh ranges.</summary>
        internal static ulong Hash(in FractureResult result)
        {
            ulong h = 14695981039346656037ul;
            MeshBatch m = result.Meshes;
            int stride = m.Layout.Stride;
            h = Mix(h, (uint)result.Count);
            for (int k = 0; k < result.Count; k++)
            {
                MeshBatchEntry e = m.Entries[k];
                h = Mix(h, (uint)e.VertexCount);
                h = Mix(h, (uint)e.IndexCount);
                h = Mix(h, (uint)e.SubMeshCount);
                for (int v = 0; v < e.VertexCount; v++)
                {
                    var q = m.Positions[e.VertexStart + v];
                    h = Mix(Mix(Mix(h, q.x), q.y), q.z);
                    for (int j = 0; j < stride; j++)
                        h = Mix(h, m.Attributes[(e.VertexStart + v) * stride + j]);
                }
                for (int i = 0; i < e.IndexCount; i++)
                    h = Mix(h, (uint)m.Indices[e.IndexStart + i]);
                for (int sm = 0; sm < e.SubMeshCount; sm++)
                {
                    SubMeshRange r = m.SubMeshes[e.SubMeshStart + sm];
                    h = Mix(Mix(h, (uint)r.IndexStart), (uint)r.IndexCount);
                }
            }
            return h;
        }

        // The hashes are those of the pieces of the current merge (PlanarRegionMerger) and snap (PieceSnap, which
        // joins the bunny's cut points within 1e-6, the densest first): README's benchmark fracture (seed 1, impact
        // at the top centre, straight down), 6 generations.
        [TestCase("icosphere-5", 0x7324E54DC5A0092Eul)]
        [TestCase("spot.obj", 0x6960B24D2158D4ABul)]
        [TestCase("stanford-bunny.obj", 0x80BB1B2C3AF174EBul)]
        // rocker-arm: caps crossing caps of many directions; the box: flat faces of its own, so the merge searches every
        // submesh (the input's planar check answers yes); the teapot: several parts, checked on the root's pieces.
        [TestCase("rocker-arm.obj", 0xA2D296B75522E073ul)]
        [TestCase("box", 0xF4B7573CB20F3288ul)]
        [TestCase("teapot.obj", 0xD22A3EEEA60DD864ul)]
        public void BenchmarkFracture_GivesThePinnedPieces(string name, ulong expected)
        {
            var mesh = name == "icosphere-5" ? IcosphereShape.Create(1f, 5, Allocator.Persistent)
                : name == "box" ? BoxShape.Create(new float3(1f), Allocator.Persistent)
                : TestMeshes.Load(name, Allocator.Persistent);
            try
            {
                var settings = FractureInvariantTests.SettingsFor(mesh, 6, 1);
                var result = RealtimeDestruction.Core.Fracture.Run(mesh, settings, Allocator.Persistent);
                try
                {
                    ulong hash = Hash(result);
                    TestContext.WriteLine(name + ": " + result.Count + " pieces, hash 0x" + hash.ToString("X16"));
                    Assert.That(hash, Is.EqualTo(expected), name);
                }
                finally
                {
                    result.Dispose();
                }
            }
            finally
            {
                mesh.Dispose();
            }
        }
    }
}
