// A Voronoi cell's input vertices far from its faces: no vertex of the cell's result within the weld of one, none at
// its position but another far one; the snap that leaves them out of its search and the part labelling that looks them
// up only where a part can meet them give the whole search's results.
using System.Collections.Generic;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Voronoi
{
    [Timeout(120000)]
    public class VoronoiFarVertexTests
    {
        /// <summary>
        /// Every cell of the whole input cut by the local kernel (<see cref="VoronoiLocalCut.Cut"/>): every output vertex
        /// it copied from an input vertex far from the cell faces (<see cref="VoronoiLocalScratch.FarOutput"/>, beyond
        /// <see cref="VoronoiLocalCut.FaceReach"/>) has no vertex of the cell's result at another position within the weld
        /// in every coordinate (what <see cref="PieceSnap.Snap(ref MeshBuffers, byte*, ref PieceSnapScratch)"/> takes
        /// on trust) and no vertex that is not far shares a far one's exact position (what
        /// <see cref="IslandLabeler.Label(in MeshBuffers, byte*, ref IslandScratch)"/> takes on trust); the labeller's parts are
        /// <see cref="IslandSplitter.CountCutOutput"/>'s (count, triangle parts and vertex parts); and a one-part result
        /// snapped with those vertices left out of the search is the whole search's result bit for bit, its positions,
        /// attributes, indices and submeshes. The bunny has one-part cells the snap
        /// changes (13 of 48), so the comparison covers a snap that moves vertices; every mesh has far vertices, so it
        /// covers a search that leaves some out.
        /// </summary>
        [TestCase("stanford-bunny.obj", 64, 1u, true)]
        [TestCase("cow.obj", 128, 4u, false)]
        [TestCase("fandisk.obj", 128, 3u, false)]
        [TestCase("spot.obj", 64, 1u, false)]
        [TestCase("rocker-arm.obj", 64, 1u, false)]
        public void FarVerticesApart_LabelsAndSnapMatchTheWholeSearch(string name, int cells, uint seed, bool snaps)
        {
            var mesh = TestMeshes.Load(name, Allocator.Persistent);
            var settings = VoronoiInvariants.SettingsFor(mesh, cells, seed, 0.5f);
            var input = new MeshBatch(mesh.Layout, 64, 64, Allocator.Persistent);
            var sites = new NativeList<float3>(cells, Allocator.Persistent);
            var order = new NativeList<int>(cells, Allocator.Persistent);
            var distanceSq = new NativeList<float>(cells, Allocator.Persistent);
            var work = new VoronoiWorkspace(mesh.Layout, Allocator.Persistent);
            var copies = new MeshBatch(mesh.Layout, 64, 64, Allocator.Persistent);
            var whole = new MeshBuffers(mesh.Layout, 64, 64, 4, Allocator.Persistent);
            var near = new MeshBuffers(mesh.Layout, 64, 64, 4, Allocator.Persistent);
            var wholeSnap = new PieceSnapScratch(Allocator.Persistent);
            var wholeIslands = new IslandScratch(Allocator.Persistent);
            try
            {
                mesh.SubMeshes.Add(new SubMeshRange(mesh.IndexCount, 0));
                input.Add(mesh);
                Aabb bounds = MeshStats.Bounds(mesh);
                VoronoiSites.Generate(settings, bounds, ref sites);
                work.Grid.Build(input);
                var options = settings.Cut;
                options.InteriorSubMesh = mesh.SubMeshCount - 1;
                options.Split = SplitMode.ThreeWay;
                bool closed = name != "stanford-bunny.obj";
                int compared = 0, snapped = 0, far = 0, several = 0;
                for (int cell = 0; cell < sites.Length; cell++)
                {
                    NearestFirst(sites, cell, ref order, ref distanceSq);
                    int result = VoronoiLocalCut.Cut(input, 0, work.Grid, bounds, sites, cell, closed, options, order,
                        distanceSq, ref work.Current, ref work.Local);
                    if (result != VoronoiLocalCut.Clipped)
                        continue;
                    far += work.Local.FarOutput.Length;
                    string what = name + " cell " + cell;
                    var mask = new byte[work.Current.VertexCount];
                    foreach (int v in work.Local.FarOutput)
                        mask[v] = 1;
                    AssertFarVerticesApart(work.Current, work.Local.FarOutput, what);
                    AssertFarPositionsOnlyFar(work.Current, mask, what);
                    int parts = IslandSplitter.CountCutOutput(work.Current, ref wholeIslands), labelled;
                    unsafe
                    {
                        fixed (byte* m = mask)
                            labelled = IslandLabeler.Label(work.Current, m, ref work.Islands);
                    }
                    Assert.That(labelled, Is.EqualTo(parts), what + ": parts");
                    if (parts > 1)
                    {
                        int triangles = work.Current.IndexCount / 3, vertices = work.Current.VertexCount;
                        Assert.That(Prefix(work.Islands.TrianglePart, triangles), Is.EqualTo(Prefix(wholeIslands.TrianglePart, triangles)), what + ": triangle parts");
                        Assert.That(Prefix(work.Islands.VertexPart, vertices), Is.EqualTo(Prefix(wholeIslands.VertexPart, vertices)), what + ": vertex parts");
                        several++;
                    }
                    if (parts != 1)
                        continue;
                    copies.Clear(mesh.Layout);
                    copies.Add(work.Current);
                    copies.CopyTo(0, ref whole);
                    copies.CopyTo(0, ref near);
                    int movedWhole = PieceSnap.Snap(ref whole, ref wholeSnap);
                    int movedNear;
                    unsafe
                    {
                        fixed (byte* m = mask)
                            movedNear = PieceSnap.Snap(ref near, m, ref work.Snap);
                    }
                    Assert.That(movedNear, Is.EqualTo(movedWhole), what + ": vertices moved");
                    Assert.That(Bits(near.Positions.AsArray()), Is.EqualTo(Bits(whole.Positions.AsArray())), what + ": positions");
                    Assert.That(near.Attributes.AsArray().ToArray(), Is.EqualTo(whole.Attributes.AsArray().ToArray()), what + ": attributes");
                    Assert.That(near.Indices.AsArray().ToArray(), Is.EqualTo(whole.Indices.AsArray().ToArray()), what + ": indices");
                    Assert.That(near.SubMeshes.AsArray().ToArray(), Is.EqualTo(whole.SubMeshes.AsArray().ToArray()), what + ": submeshes");
                    compared++;
                    snapped += movedWhole > 0 ? 1 : 0;
                }
                TestContext.Out.WriteLine(name + " into " + cells + " cells: " + compared + " one-part cells compared, " +
                    snapped + " of them snapped, " + several + " cells of several parts, " + far + " far vertices left out");
                Assert.That(compared, Is.GreaterThan(sites.Length / 2), name + ": one-part cells");
                Assert.That(far, Is.GreaterThan(mesh.VertexCount / 2), name + ": vertices the search left out");
                if (snaps)
                    Assert.That(snapped, Is.GreaterThan(0), name + ": cells the snap changed");
            }
            finally
            {
                wholeIslands.Dispose();
                wholeSnap.Dispose();
                near.Dispose();
                whole.Dispose();
                copies.Dispose();
                work.Dispose();
                distanceSq.Dispose();
                order.Dispose();
                sites.Dispose();
                input.Dispose();
                mesh.Dispose();
            }
        }

        /// <summary>A vertex marked apart is left out of the search: a pair within the weld, one of them marked, is not
        /// joined; unmarked, it is.</summary>
        [Test]
        public unsafe void MarkedVertex_LeftOutOfTheSearch()
        {
            // Two triangles sharing no vertex; vertex 3 lies half a weld from vertex 0.
            var positions = new[]
            {
                new float3(0f, 0f, 0f), new float3(1f, 0f, 0f), new float3(0f, 1f, 0f),
                new float3(0.5f * PieceSnap.Weld, 0f, 0f), new float3(0f, 0f, 1f), new float3(1f, 0f, 1f),
            };
            var scratch = new PieceSnapScratch(Allocator.Persistent);
            byte* apart = stackalloc byte[6];
            try
            {
                for (int pass = 0; pass < 2; pass++)
                {
                    var mesh = ArrayMesh.Create(positions, new[] { 0, 1, 2, 3, 4, 5 }, Allocator.Persistent);
                    try
                    {
                        for (int v = 0; v < 6; v++)
                            apart[v] = 0;
                        apart[3] = (byte)pass;
                        int moved = PieceSnap.Snap(ref mesh, apart, ref scratch);
                        Assert.That(moved, Is.EqualTo(1 - pass), pass == 0 ? "unmarked: vertex 3 moved onto vertex 0" : "marked: nothing moved");
                        Assert.That(mesh.Positions[3].x, Is.EqualTo(pass == 0 ? 0f : 0.5f * PieceSnap.Weld));
                    }
                    finally
                    {
                        mesh.Dispose();
                    }
                }
            }
            finally
            {
                scratch.Dispose();
            }
        }

        // The other sites nearest first (ties by index), as VoronoiCell orders them.
        static void NearestFirst(in NativeList<float3> sites, int cell, ref NativeList<int> order, ref NativeList<float> distanceSq)
        {
            var others = new List<(float d, int j)>();
            for (int j = 0; j < sites.Length; j++)
                if (j != cell)
                    others.Add((math.distancesq(sites[j], sites[cell]), j));
            others.Sort((p, q) => p.d != q.d ? p.d.CompareTo(q.d) : p.j.CompareTo(q.j));
            order.Clear();
            distanceSq.Clear();
            foreach (var o in others)
            {
                order.Add(o.j);
                distanceSq.Add(o.d);
            }
        }

        // No vertex of `mesh` lies at another position within the weld of a `far` vertex in every coordinate (a sweep
        // along x over the vertices sorted by it).
        static void AssertFarVerticesApart(in MeshBuffers mesh, in NativeList<int> far, string what)
        {
            int n = mesh.VertexCount;
            var byX = new int[n];
            for (int v = 0; v < n; v++)
                byX[v] = v;
            var positions = mesh.Positions;
            System.Array.Sort(byX, (a, b) => positions[a].x.CompareTo(positions[b].x));
            var rank = new int[n];
            for (int i = 0; i < n; i++)
                rank[byX[i]] = i;
            foreach (int v in far)
            {
                float3 p = positions[v];
                for (int step = -1; step <= 1; step += 2)
                    for (int i = rank[v] + step; i >= 0 && i < n && math.abs(positions[byX[i]].x - p.x) <= PieceSnap.Weld; i += step)
                    {
                        float3 q = positions[byX[i]];
                        if (math.cmax(math.abs(p - q)) <= PieceSnap.Weld)
                            Assert.That(math.all(p == q), Is.True, what + ": far vertex " + v + " has vertex " + byX[i] + " within the weld");
                    }
            }
        }

        static int[] Prefix(NativeList<int> list, int count)
        {
            var values = new int[count];
            for (int i = 0; i < count; i++)
                values[i] = list[i];
            return values;
        }

        // No vertex that is not marked far lies at the exact position of a marked one.
        static void AssertFarPositionsOnlyFar(in MeshBuffers mesh, byte[] far, string what)
        {
            var farPositions = new HashSet<float3>();
            for (int v = 0; v < mesh.VertexCount; v++)
                if (far[v] != 0)
                    farPositions.Add(mesh.Positions[v]);
            for (int v = 0; v < mesh.VertexCount; v++)
                if (far[v] == 0)
                    Assert.That(farPositions.Contains(mesh.Positions[v]), Is.False, what + ": vertex " + v + " at a far vertex's position, not far");
        }

        static uint[] Bits(NativeArray<float3> positions)
        {
            var bits = new uint[3 * positions.Length];
            for (int i = 0; i < positions.Length; i++)
            {
                bits[3 * i] = math.asuint(positions[i].x);
                bits[3 * i + 1] = math.asuint(positions[i].y);
                bits[3 * i + 2] = math.asuint(positions[i].z);
            }
            return bits;
        }
    }
}
