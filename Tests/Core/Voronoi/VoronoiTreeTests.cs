// The tree a Voronoi fracture crops the input by: its shape covers every cell once, and every box holds its cells.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Voronoi
{
    public class VoronoiTreeTests
    {
        static readonly Aabb s_Box = new Aabb(new float3(-1f, -0.5f, -2f), new float3(1f, 0.5f, 2f));

        [Test]
        public void Layout_ChildrenSplitTheirParent_EveryRankInOneLeaf([Values(1, 2, 3, 7, 64, 100, 256)] int cells,
            [Values(1000, 100000)] int triangles)
        {
            int leafSize = VoronoiTree.LeafSize(cells, triangles);
            Assert.That(leafSize, Is.GreaterThanOrEqualTo(VoronoiTree.LeafCells));
            var nodes = new NativeList<int3>(8, Allocator.Persistent);
            var leafOf = new NativeList<int>(8, Allocator.Persistent);
            try
            {
                VoronoiTree.Layout(cells, triangles, ref nodes, ref leafOf);
                Assert.That(nodes[0], Is.EqualTo(new int3(0, cells, -1)));
                Assert.That(leafOf.Length, Is.EqualTo(cells));
                for (int n = 1; n < nodes.Length; n++)
                {
                    int3 node = nodes[n], parent = nodes[node.z];
                    Assert.That(node.z, Is.LessThan(n), "a parent comes before its children");
                    Assert.That(parent.y - parent.x, Is.GreaterThan(leafSize), "only a node above the leaf size splits");
                    Assert.That(node.x >= parent.x && node.y <= parent.y && node.y > node.x, Is.True, "node " + n + " within its parent");
                }
                for (int r = 0; r < cells; r++)
                {
                    int3 leaf = nodes[leafOf[r]];
                    Assert.That(r >= leaf.x && r < leaf.y, Is.True, "rank " + r + " in its leaf");
                    Assert.That(leaf.y - leaf.x, Is.LessThanOrEqualTo(leafSize), "rank " + r + "'s leaf is small");
                }
            }
            finally
            {
                nodes.Dispose();
                leafOf.Dispose();
            }
        }

        // Points scattered in the bounds, each in the cell of its nearest site: inside the box of every node above that
        // cell's leaf, with the margin to spare, so cropping to the boxes never cuts a cell.
        [Test]
        public void Build_EveryBoxHoldsItsCells([Values(2, 9, 64, 200)] int cells, [Values(0f, 0.8f)] float focus)
        {
            var settings = FractureSettings.Default;
            settings.Pattern = FracturePattern.Voronoi;
            settings.CellCount = cells;
            settings.ImpactFocus = focus;
            settings.Seed = 5u;
            settings.ImpactPoint = new float3(0.3f, 0.5f, 1f);
            var sites = new NativeList<float3>(8, Allocator.Persistent);
            var nodes = new NativeList<int3>(8, Allocator.Persistent);
            var leafOf = new NativeList<int>(8, Allocator.Persistent);
            var cellOfRank = new NativeList<int>(8, Allocator.Persistent);
            var boxes = new NativeList<Aabb>(8, Allocator.Persistent);
            var scratch = new VoronoiTreeScratch(Allocator.Persistent);
            try
            {
                VoronoiSites.Generate(settings, s_Box, ref sites);
                VoronoiTree.Layout(cells, 1000000, ref nodes, ref leafOf);
                VoronoiTree.Build(sites, s_Box, nodes, ref cellOfRank, ref boxes, ref scratch);
                Assert.That(boxes.Length, Is.EqualTo(nodes.Length));
                var rankOf = new int[cells];
                var seen = new bool[cells];
                for (int r = 0; r < cells; r++)
                {
                    Assert.That(seen[cellOfRank[r]], Is.False, "each cell has one rank");
                    seen[cellOfRank[r]] = true;
                    rankOf[cellOfRank[r]] = r;
                }
                float margin = 0.5f * VoronoiTree.MarginFraction * math.length(s_Box.Size);
                var random = new Random(11u);
                for (int i = 0; i < 4000; i++)
                {
                    float3 p = random.NextFloat3(s_Box.Min, s_Box.Max);
                    int cell = 0;
                    for (int j = 1; j < sites.Length; j++)
                        if (math.distancesq(p, sites[j]) < math.distancesq(p, sites[cell]))
                            cell = j;
                    for (int n = leafOf[rankOf[cell]]; n > 0; n = nodes[n].z)
                        Assert.That(boxes[n].Contains(p, -margin), Is.True, "point " + p + " of cell " + cell + " in node " + n + "'s box");
                }
            }
            finally
            {
                sites.Dispose();
                nodes.Dispose();
                leafOf.Dispose();
                cellOfRank.Dispose();
                boxes.Dispose();
                scratch.Dispose();
            }
        }
    }
}
