// IslandSplitter: connected parts through welded positions, on shapes with known answers, plus order, layout and bad input.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    public class IslandSplitterTests
    {
        // ---- helpers ---------------------------------------------------------------------------------------------

        /// <summary>Cuts <paramref name="mesh"/> into new caller-owned pieces (caps in a new last submesh).</summary>
        static void Cut(in MeshBuffers mesh, CutPlane plane, out MeshBuffers positive, out MeshBuffers negative)
        {
            positive = new MeshBuffers(mesh.Layout, 64, 64, 2, Allocator.Persistent);
            negative = new MeshBuffers(mesh.Layout, 64, 64, 2, Allocator.Persistent);
            var scratch = new CutScratch(Allocator.Persistent);
            try
            {
                CutResult result = PlaneCut.Cut(mesh, plane, CutOptions.Default, ref positive, ref negative, ref scratch);
                Assert.That(result.Status, Is.EqualTo(CutStatus.Cut), "the plane cuts the mesh");
            }
            finally
            {
                scratch.Dispose();
            }
        }

        /// <summary>Splits <paramref name="mesh"/> into a new batch, checks every part and returns the part count;
        /// adds the parts' volumes to <paramref name="volume"/>.</summary>
        static int SplitChecked(in MeshBuffers mesh, string what, ref double volume)
        {
            var batch = new MeshBatch(mesh.Layout, 64, 64, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            try
            {
                int parts = IslandSplitter.Split(mesh, ref batch, ref scratch);
                Assert.That(batch.Count, Is.EqualTo(parts), what + ": one entry per part");
                Assert.That(IslandSplitter.Count(mesh, ref scratch), Is.EqualTo(parts), what + ": Count agrees with Split");
                volume += CheckParts(batch, 0, parts, mesh.SubMeshCount, what);
                return parts;
            }
            finally
            {
                scratch.Dispose();
                batch.Dispose();
            }
        }

        /// <summary>Asserts that parts [first, first + count) of the batch are well formed, closed, oriented, of one
        /// component each, with <paramref name="subMeshCount"/> submeshes; returns the sum of their volumes.</summary>
        static double CheckParts(in MeshBatch batch, int first, int count, int subMeshCount, string what)
        {
            double volume = 0.0;
            var part = new MeshBuffers(batch.Layout, 64, 64, 4, Allocator.Persistent);
            try
            {
                for (int i = first; i < first + count; i++)
                {
                    string name = what + " part " + i;
                    batch.CopyTo(i, ref part);
                    Assert.That(part.SubMeshCount, Is.EqualTo(subMeshCount), name + ": submesh count kept");
                    AssertStructure(part, count > 1, name);
                    EdgeReport report = MeshAssert.IsClosedAndOriented(part, 0f, name);
                    Assert.That(report.Components, Is.EqualTo(1), name + ": one connected component");
                    double partVolume = MeshStats.SignedVolume(part);
                    Assert.That(partVolume, Is.GreaterThan(0.0), name + ": positive volume");
                    volume += partVolume;
                }
            }
            finally
            {
                part.Dispose();
            }
            return volume;
        }

        /// <summary>Whole triangles, indices in range, submeshes tiling the index list in order, one attribute
        /// record per vertex and, when <paramref name="compact"/>, every vertex used by a triangle. (Not
        /// <see cref="MeshAssert.IsWellFormed"/>: the attribute values are the cut's, copied bit for bit.)</summary>
        static void AssertStructure(in MeshBuffers mesh, bool compact, string what)
        {
            Assert.That(mesh.IndexCount % 3, Is.EqualTo(0), what + ": whole triangles");
            Assert.That(mesh.Attributes.Length, Is.EqualTo(mesh.VertexCount * mesh.Layout.Stride), what + ": attribute count");
            int expectedStart = 0;
            for (int s = 0; s < mesh.SubMeshCount; s++)
            {
                Assert.That(mesh.SubMeshes[s].IndexStart, Is.EqualTo(expectedStart), what + ": submesh " + s + " start");
                expectedStart += mesh.SubMeshes[s].IndexCount;
            }
            Assert.That(expectedStart, Is.EqualTo(mesh.IndexCount), what + ": submeshes cover the indices");
            var used = new bool[mesh.VertexCount];
            int outOfRange = 0;
            for (int i = 0; i < mesh.IndexCount; i++)
            {
                int v = mesh.Indices[i];
                if ((uint)v >= (uint)mesh.VertexCount)
                    outOfRange++;
                else
                    used[v] = true;
            }
            Assert.That(outOfRange, Is.EqualTo(0), what + ": indices in range");
            if (!compact)
                return;
            int unused = 0;
            for (int v = 0; v < used.Length; v++)
                if (!used[v])
                    unused++;
            Assert.That(unused, Is.EqualTo(0), what + ": every vertex is used");
        }

        /// <summary>A positions-only mesh of <paramref name="count"/> separate triangles (no shared position), one
        /// unused vertex before each triangle's three.</summary>
        static MeshBuffers TriangleSoup(int count)
        {
            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, 4 * count, 3 * count, 1, Allocator.Persistent);
            for (int t = 0; t < count; t++)
            {
                float3 o = new float3(t % 100, t / 100, 0f) * 2f;
                mesh.Positions.Add(o + new float3(0.5f, 0.5f, 1f)); // unused
                int first = mesh.Positions.Length;
                mesh.Positions.Add(o);
                mesh.Positions.Add(o + new float3(1f, 0f, 0f));
                mesh.Positions.Add(o + new float3(0f, 1f, 0f));
                mesh.Indices.Add(first);
                mesh.Indices.Add(first + 1);
                mesh.Indices.Add(first + 2);
            }
            mesh.CloseSubMesh();
            return mesh;
        }

        // ---- shapes with known answers ---------------------------------------------------------------------------

        //   +--+    +--+
        //   |  |    |  |       y = 0.3 crosses both arms: above it the two arm tips (two parts in one
        // --|--|----|--|--     piece), below it the base (one part): three pieces in all.
        //   |  +----+  |
        //   +----------+
        [Test]
        public void UShape_CutAcrossBothArms_GivesThreePieces()
        {
            MeshBuffers u = UShapePrism.Create(2f, 2f, 0.5f, 1f, Allocator.Persistent);
            MeshBuffers positive = default, negative = default;
            try
            {
                Cut(u, new CutPlane(new float3(0f, 1f, 0f), 0.3f), out positive, out negative);
                double volume = 0.0;
                int tips = SplitChecked(positive, "U above the cut", ref volume);
                int bases = SplitChecked(negative, "U below the cut", ref volume);
                Assert.That(tips, Is.EqualTo(2));
                Assert.That(bases, Is.EqualTo(1));
                Assert.That(tips + bases, Is.EqualTo(3));
                Assert.That(volume, Is.EqualTo(UShapePrism.Volume(2f, 2f, 0.5f, 1f)).Within(1e-5));
            }
            finally
            {
                u.Dispose();
                positive.Dispose();
                negative.Dispose();
            }
        }

        [Test]
        public void UShape_ArmTips_AreSeparateAndEachOnItsSide()
        {
            MeshBuffers u = UShapePrism.Create(2f, 2f, 0.5f, 1f, Allocator.Persistent);
            MeshBuffers positive = default, negative = default;
            var batch = new MeshBatch(u.Layout, 64, 64, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            var part = new MeshBuffers(u.Layout, 64, 64, 2, Allocator.Persistent);
            try
            {
                Cut(u, new CutPlane(new float3(0f, 1f, 0f), 0.3f), out positive, out negative);
                Assert.That(IslandSplitter.Split(positive, ref batch, ref scratch), Is.EqualTo(2));
                batch.CopyTo(0, ref part);
                Aabb a = MeshStats.Bounds(part);
                batch.CopyTo(1, ref part);
                Aabb b = MeshStats.Bounds(part);
                // One tip spans x in [-1, -0.5], the other [0.5, 1]; both y in [0.3, 1].
                Assert.That(math.min(a.Max.x, b.Max.x), Is.EqualTo(-0.5f).Within(1e-5f));
                Assert.That(math.max(a.Min.x, b.Min.x), Is.EqualTo(0.5f).Within(1e-5f));
                Assert.That(a.Min.y, Is.EqualTo(0.3f).Within(1e-5f));
                Assert.That(b.Min.y, Is.EqualTo(0.3f).Within(1e-5f));
                Assert.That(batch.Entries[0].VertexCount + batch.Entries[1].VertexCount, Is.EqualTo(positive.VertexCount),
                    "every vertex of the cut piece is used by exactly one tip");
                Assert.That(batch.Entries[0].IndexCount + batch.Entries[1].IndexCount, Is.EqualTo(positive.IndexCount));
            }
            finally
            {
                part.Dispose();
                scratch.Dispose();
                batch.Dispose();
                u.Dispose();
                positive.Dispose();
                negative.Dispose();
            }
        }

        [Test]
        public void TwoDisjointBoxes_MergedInOneMesh_GiveTwoParts_CopiedBitForBit()
        {
            MeshBuffers first = BoxShape.Create(new float3(1f), Allocator.Persistent);
            MeshBuffers second = BoxShape.Create(new float3(1f, 2f, 0.5f), Allocator.Persistent);
            MeshCombine.Translate(ref second, new float3(3f, 0f, 0f));
            MeshBuffers merged = MeshCombine.Merge(first, second, Allocator.Persistent);
            var batch = new MeshBatch(merged.Layout, 64, 64, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            var part = new MeshBuffers(merged.Layout, 64, 64, 2, Allocator.Persistent);
            try
            {
                double volume = 0.0;
                Assert.That(SplitChecked(merged, "two boxes", ref volume), Is.EqualTo(2));
                Assert.That(volume, Is.EqualTo(1.0 + 1.0).Within(1e-6));

                // Parts come in the order of their first triangle: the first box, then the second, each exactly
                // as it was built (same vertices, attributes and triangles, re-indexed from 0).
                Assert.That(IslandSplitter.Split(merged, ref batch, ref scratch), Is.EqualTo(2));
                batch.CopyTo(0, ref part);
                AssertSameMesh(part, first, "first box");
                batch.CopyTo(1, ref part);
                AssertSameMesh(part, second, "second box");
            }
            finally
            {
                part.Dispose();
                scratch.Dispose();
                batch.Dispose();
                merged.Dispose();
                first.Dispose();
                second.Dispose();
            }
        }

        static void AssertSameMesh(in MeshBuffers actual, in MeshBuffers expected, string what)
        {
            Assert.That(actual.VertexCount, Is.EqualTo(expected.VertexCount), what + ": vertex count");
            Assert.That(actual.IndexCount, Is.EqualTo(expected.IndexCount), what + ": index count");
            Assert.That(actual.SubMeshCount, Is.EqualTo(expected.SubMeshCount), what + ": submesh count");
            Assert.That(actual.Attributes.Length, Is.EqualTo(expected.Attributes.Length), what + ": attribute count");
            int mismatches = 0;
            for (int v = 0; v < expected.VertexCount; v++)
                if (!actual.Positions[v].Equals(expected.Positions[v]))
                    mismatches++;
            for (int a = 0; a < expected.Attributes.Length; a++)
                if (actual.Attributes[a] != expected.Attributes[a])
                    mismatches++;
            for (int i = 0; i < expected.IndexCount; i++)
                if (actual.Indices[i] != expected.Indices[i])
                    mismatches++;
            for (int s = 0; s < expected.SubMeshCount; s++)
                if (!actual.SubMeshes[s].Equals(expected.SubMeshes[s]))
                    mismatches++;
            Assert.That(mismatches, Is.EqualTo(0), what + ": positions, attributes, indices and submeshes identical");
        }

        //      ____          A plane through the y axis (x = 0) crosses the ring twice, so the torus falls into two
        //    /  __  \        C-shaped halves, one on each side, each a single part. Two parallel planes x = -0.5 and
        //   |  |  |  |       x = 0.5 (both inside the hole) leave between them the two bars of the ring at z = +-1:
        //    \  --  /        one piece of two parts.
        //      ----
        [Test]
        public void Torus_CutByAPlaneThroughItsAxis_IsSeveredTwiceIntoTwoParts()
        {
            MeshBuffers torus = TorusShape.Create(1f, 0.25f, 32, 12, Allocator.Persistent);
            MeshBuffers positive = default, negative = default;
            try
            {
                Cut(torus, new CutPlane(new float3(1f, 0f, 0f), 0f), out positive, out negative);
                double volume = 0.0;
                int parts = SplitChecked(positive, "torus x > 0", ref volume) + SplitChecked(negative, "torus x < 0", ref volume);
                Assert.That(parts, Is.EqualTo(2));
                Assert.That(volume, Is.EqualTo(MeshStats.SignedVolume(torus)).Within(1e-5));
            }
            finally
            {
                torus.Dispose();
                positive.Dispose();
                negative.Dispose();
            }
        }

        [Test]
        public void Torus_SlabBetweenTwoCutsInsideTheHole_HasTwoParts()
        {
            MeshBuffers torus = TorusShape.Create(1f, 0.25f, 32, 12, Allocator.Persistent);
            MeshBuffers right = default, rest = default, left = default, slab = default;
            try
            {
                Cut(torus, new CutPlane(new float3(1f, 0f, 0f), 0.5f), out right, out rest);
                Cut(rest, new CutPlane(new float3(-1f, 0f, 0f), 0.5f), out left, out slab);
                double volume = 0.0;
                Assert.That(SplitChecked(right, "torus x > 0.5", ref volume), Is.EqualTo(1));
                Assert.That(SplitChecked(left, "torus x < -0.5", ref volume), Is.EqualTo(1));
                Assert.That(SplitChecked(slab, "torus -0.5 < x < 0.5", ref volume), Is.EqualTo(2));
                Assert.That(volume, Is.EqualTo(MeshStats.SignedVolume(torus)).Within(1e-5));
            }
            finally
            {
                torus.Dispose();
                right.Dispose();
                rest.Dispose();
                left.Dispose();
                slab.Dispose();
            }
        }

        // ---- seams do not split ----------------------------------------------------------------------------------

        [Test]
        public void UvSphere_WithSeamAndPoleDuplicates_StaysOnePart()
        {
            MeshBuffers sphere = UvSphereShape.Create(1f, 24, 12, Allocator.Persistent);
            var batch = new MeshBatch(sphere.Layout, 64, 64, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            var part = new MeshBuffers(sphere.Layout, 64, 64, 1, Allocator.Persistent);
            try
            {
                Assert.That(IslandSplitter.Split(sphere, ref batch, ref scratch), Is.EqualTo(1));
                batch.CopyTo(0, ref part);
                AssertSameMesh(part, sphere, "sphere appended as it is");
                double volume = CheckParts(batch, 0, 1, 1, "sphere");
                Assert.That(volume, Is.EqualTo(MeshStats.SignedVolume(sphere)).Within(1e-9));
            }
            finally
            {
                part.Dispose();
                scratch.Dispose();
                batch.Dispose();
                sphere.Dispose();
            }
        }

        // Each face of the box has its own four vertices (hard edges): by index there are six separate faces, by
        // position one closed box.
        [Test]
        public void Box_WithSeparateVerticesPerFace_IsOnePart()
        {
            MeshBuffers box = BoxShape.Create(new float3(1f, 2f, 3f), Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            try
            {
                Assert.That(box.VertexCount, Is.EqualTo(24));
                Assert.That(IslandSplitter.Count(box, ref scratch), Is.EqualTo(1));
            }
            finally
            {
                scratch.Dispose();
                box.Dispose();
            }
        }

        // Two triangles that share one corner position (not index) are one part: touching counts as connected.
        [Test]
        public void TrianglesTouchingAtOnePosition_AreOnePart()
        {
            var positions = new[]
            {
                new float3(0f, 0f, 0f), new float3(1f, 0f, 0f), new float3(0f, 1f, 0f),
                new float3(1f, 0f, 0f), new float3(2f, 0f, 0f), new float3(2f, 1f, 0f),
            };
            MeshBuffers mesh = ArrayMesh.Create(positions, new[] { 0, 1, 2, 3, 4, 5 }, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            try
            {
                Assert.That(IslandSplitter.Count(mesh, ref scratch), Is.EqualTo(1));
                // -0 equals +0.
                mesh.Positions[3] = new float3(1f, -0f, 0f);
                Assert.That(IslandSplitter.Count(mesh, ref scratch), Is.EqualTo(1));
                // Moved by one ulp it no longer touches.
                mesh.Positions[3] = new float3(math.asfloat(math.asuint(1f) + 1u), 0f, 0f);
                Assert.That(IslandSplitter.Count(mesh, ref scratch), Is.EqualTo(2));
            }
            finally
            {
                scratch.Dispose();
                mesh.Dispose();
            }
        }

        // ---- structure of the output -----------------------------------------------------------------------------

        // Box A has one submesh, box B two (alternating faces); merged, submesh 0 holds A and half of B, submesh 1
        // the other half of B. Part A keeps two submeshes, the second empty.
        [Test]
        public void Parts_KeepTheSubMeshCount_WithEmptySubMeshesWhereAPartHasNoTriangle()
        {
            MeshBuffers a = BoxShape.Create(new float3(1f), Allocator.Persistent);
            MeshBuffers b = BoxShape.CreateWithAlternatingSubMeshes(new float3(1f), Allocator.Persistent);
            MeshCombine.Translate(ref b, new float3(0f, 0f, 5f));
            MeshBuffers merged = MeshCombine.Merge(a, b, Allocator.Persistent);
            var batch = new MeshBatch(merged.Layout, 64, 64, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            var part = new MeshBuffers(merged.Layout, 64, 64, 2, Allocator.Persistent);
            try
            {
                Assert.That(merged.SubMeshCount, Is.EqualTo(2));
                Assert.That(IslandSplitter.Split(merged, ref batch, ref scratch), Is.EqualTo(2));
                batch.CopyTo(0, ref part);
                Assert.That(part.SubMeshCount, Is.EqualTo(2));
                Assert.That(part.SubMeshes[0].IndexCount, Is.EqualTo(a.IndexCount));
                Assert.That(part.SubMeshes[1].IndexCount, Is.EqualTo(0));
                Assert.That(part.SubMeshes[1].IndexStart, Is.EqualTo(a.IndexCount));
                batch.CopyTo(1, ref part);
                AssertSameMesh(part, b, "box with two submeshes");
                CheckParts(batch, 0, 2, 2, "boxes with submeshes");
            }
            finally
            {
                part.Dispose();
                scratch.Dispose();
                batch.Dispose();
                merged.Dispose();
                a.Dispose();
                b.Dispose();
            }
        }

        // Extra submeshes (a fracture root's empty interior submesh) follow each part's own, empty, at its index
        // count, and change nothing else: for several parts and for the one-part copy.
        [Test]
        public void ExtraSubMeshes_AreAppendedEmptyToEveryPart_AndChangeNothingElse()
        {
            MeshBuffers a = BoxShape.Create(new float3(1f), Allocator.Persistent);
            MeshBuffers b = BoxShape.CreateWithAlternatingSubMeshes(new float3(1f), Allocator.Persistent);
            MeshCombine.Translate(ref b, new float3(0f, 0f, 5f));
            MeshBuffers merged = MeshCombine.Merge(a, b, Allocator.Persistent);
            var plain = new MeshBatch(merged.Layout, 64, 64, Allocator.Persistent);
            var extra = new MeshBatch(merged.Layout, 64, 64, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            var withExtra = new MeshBuffers(merged.Layout, 64, 64, 2, Allocator.Persistent);
            var without = new MeshBuffers(merged.Layout, 64, 64, 2, Allocator.Persistent);
            try
            {
                Assert.That(IslandSplitter.Split(merged, ref plain, ref scratch), Is.EqualTo(2));
                Assert.That(IslandSplitter.Split(merged, ref extra, ref scratch, 2), Is.EqualTo(2));
                Assert.That(IslandSplitter.Split(b, ref plain, ref scratch), Is.EqualTo(1));
                Assert.That(IslandSplitter.Split(b, ref extra, ref scratch, 2), Is.EqualTo(1));
                for (int p = 0; p < 3; p++)
                {
                    plain.CopyTo(p, ref without);
                    extra.CopyTo(p, ref withExtra);
                    string what = "part " + p;
                    Assert.That(withExtra.SubMeshCount, Is.EqualTo(without.SubMeshCount + 2), what + ": two more submeshes");
                    for (int s = 0; s < without.SubMeshCount; s++)
                        Assert.That(withExtra.SubMeshes[s], Is.EqualTo(without.SubMeshes[s]), what + ": submesh " + s);
                    for (int s = without.SubMeshCount; s < withExtra.SubMeshCount; s++)
                    {
                        Assert.That(withExtra.SubMeshes[s].IndexStart, Is.EqualTo(without.IndexCount), what + ": extra starts at the end");
                        Assert.That(withExtra.SubMeshes[s].IndexCount, Is.EqualTo(0), what + ": extra is empty");
                    }
                    without.SubMeshes.Clear();
                    without.SubMeshes.AddRange(withExtra.SubMeshes.AsArray());
                    AssertSameMesh(withExtra, without, what);
                }
                Assert.That(() => IslandSplitter.Split(merged, ref extra, ref scratch, -1), Throws.ArgumentException);
            }
            finally
            {
                without.Dispose();
                withExtra.Dispose();
                scratch.Dispose();
                extra.Dispose();
                plain.Dispose();
                merged.Dispose();
                a.Dispose();
                b.Dispose();
            }
        }

        // Unit boxes (separate vertices per face, so nothing is joined by index across faces) on random integer
        // grid cells touch exactly when their cells are 26-neighbours, by a shared corner, edge or face position.
        // The parts must be the connected components of that neighbourhood, ordered by their first box.
        [Test]
        public void BoxesOnAGrid_GiveTheComponentsOfTheirNeighbourhood([Values(1, 2, 3, 4, 5)] int seed)
        {
            var random = new Unity.Mathematics.Random((uint)seed * 7919u);
            const int boxes = 60, size = 6;
            var cells = new System.Collections.Generic.List<float3>();
            while (cells.Count < boxes)
            {
                var cell = new float3(random.NextInt(0, size), random.NextInt(0, size), random.NextInt(0, size));
                if (!cells.Contains(cell))
                    cells.Add(cell);
            }
            // Reference: components by flood fill over cells, numbered by first cell.
            var component = new int[boxes];
            for (int i = 0; i < boxes; i++)
                component[i] = -1;
            int components = 0;
            for (int i = 0; i < boxes; i++)
            {
                if (component[i] >= 0)
                    continue;
                var stack = new System.Collections.Generic.Stack<int>();
                component[i] = components;
                stack.Push(i);
                while (stack.Count > 0)
                {
                    int at = stack.Pop();
                    for (int j = 0; j < boxes; j++)
                    {
                        float3 d = math.abs(cells[j] - cells[at]);
                        if (component[j] < 0 && d.x <= 1f && d.y <= 1f && d.z <= 1f)
                        {
                            component[j] = components;
                            stack.Push(j);
                        }
                    }
                }
                components++;
            }

            MeshBuffers merged = default;
            MeshBatch batch = default;
            var scratch = new IslandScratch(Allocator.Persistent);
            var part = default(MeshBuffers);
            try
            {
                for (int i = 0; i < boxes; i++)
                {
                    MeshBuffers box = BoxShape.Create(new float3(1f), Allocator.Persistent);
                    MeshCombine.Translate(ref box, cells[i] + 0.5f);
                    if (!merged.IsCreated)
                    {
                        merged = box;
                        continue;
                    }
                    MeshBuffers next = MeshCombine.Merge(merged, box, Allocator.Persistent);
                    merged.Dispose();
                    box.Dispose();
                    merged = next;
                }
                batch = new MeshBatch(merged.Layout, 64, 64, Allocator.Persistent);
                part = new MeshBuffers(merged.Layout, 64, 64, 2, Allocator.Persistent);
                Assert.That(IslandSplitter.Split(merged, ref batch, ref scratch), Is.EqualTo(components), "one part per component");
                for (int c = 0; c < components; c++)
                {
                    int members = 0;
                    float3 lowest = new float3(float.MaxValue);
                    for (int i = 0; i < boxes; i++)
                    {
                        if (component[i] != c)
                            continue;
                        members++;
                        if (members == 1)
                            lowest = cells[i];
                    }
                    batch.CopyTo(c, ref part);
                    string what = "part " + c;
                    AssertStructure(part, true, what);
                    Assert.That(part.IndexCount, Is.EqualTo(36 * members), what + ": its boxes' triangles");
                    Assert.That(MeshStats.SignedVolume(part), Is.EqualTo((double)members).Within(1e-9), what + ": its boxes' volume");
                    // Its first triangle is its first box's: the parts come in the order of their first box.
                    float3 corner = math.min(math.min(part.Positions[part.Indices[0]], part.Positions[part.Indices[1]]),
                        part.Positions[part.Indices[2]]);
                    Assert.That(math.all(corner >= lowest) && math.all(corner <= lowest + 1f), Is.True, what + ": first box first");
                }
            }
            finally
            {
                if (part.IsCreated) part.Dispose();
                scratch.Dispose();
                if (batch.IsCreated) batch.Dispose();
                if (merged.IsCreated) merged.Dispose();
            }
        }

        [Test]
        public void TriangleSoup_GivesOnePartPerTriangle_InTriangleOrder_WithoutUnusedVertices()
        {
            const int count = 5000;
            MeshBuffers soup = TriangleSoup(count);
            var batch = new MeshBatch(soup.Layout, 64, 64, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            try
            {
                Assert.That(IslandSplitter.Split(soup, ref batch, ref scratch), Is.EqualTo(count));
                Assert.That(batch.Positions.Length, Is.EqualTo(3 * count), "the unused vertices are dropped");
                int wrong = 0;
                for (int t = 0; t < count; t++)
                {
                    MeshBatchEntry e = batch.Entries[t];
                    if (e.VertexCount != 3 || e.IndexCount != 3 || e.SubMeshCount != 1)
                        wrong++;
                    else if (!batch.Positions[e.VertexStart].Equals(soup.Positions[4 * t + 1]) ||
                             batch.Indices[e.IndexStart] != 0 || batch.Indices[e.IndexStart + 1] != 1 ||
                             batch.Indices[e.IndexStart + 2] != 2)
                        wrong++;
                }
                Assert.That(wrong, Is.EqualTo(0), "part t is triangle t, re-indexed 0, 1, 2");
            }
            finally
            {
                scratch.Dispose();
                batch.Dispose();
                soup.Dispose();
            }
        }

        [Test]
        public void Split_AppendsAfterWhatTheBatchHolds()
        {
            MeshBuffers sphere = UvSphereShape.Create(1f, 8, 4, Allocator.Persistent);
            MeshBuffers a = BoxShape.Create(new float3(1f), Allocator.Persistent);
            MeshBuffers b = BoxShape.Create(new float3(1f), Allocator.Persistent);
            MeshCombine.Translate(ref b, new float3(-4f, 0f, 0f));
            MeshBuffers merged = MeshCombine.Merge(a, b, Allocator.Persistent);
            var batch = new MeshBatch(merged.Layout, 64, 64, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            var part = new MeshBuffers(merged.Layout, 64, 64, 2, Allocator.Persistent);
            try
            {
                batch.Add(sphere);
                Assert.That(IslandSplitter.Split(merged, ref batch, ref scratch), Is.EqualTo(2));
                Assert.That(batch.Count, Is.EqualTo(3));
                batch.CopyTo(0, ref part);
                AssertSameMesh(part, sphere, "the mesh already in the batch");
                batch.CopyTo(1, ref part);
                AssertSameMesh(part, a, "first appended part");
                batch.CopyTo(2, ref part);
                AssertSameMesh(part, b, "second appended part");
                Assert.That(batch.Entries[1].VertexStart, Is.EqualTo(sphere.VertexCount));
                Assert.That(batch.Entries[1].IndexStart, Is.EqualTo(sphere.IndexCount));
                Assert.That(batch.Entries[1].SubMeshStart, Is.EqualTo(sphere.SubMeshCount));
            }
            finally
            {
                part.Dispose();
                scratch.Dispose();
                batch.Dispose();
                merged.Dispose();
                a.Dispose();
                b.Dispose();
                sphere.Dispose();
            }
        }

        // Same input, same output, whatever the scratch went through before.
        [Test]
        public void Split_IsDeterministic_WithAReusedScratch()
        {
            MeshBuffers u = UShapePrism.Create(2f, 2f, 0.5f, 1f, Allocator.Persistent);
            MeshBuffers positive = default, negative = default;
            MeshBuffers soup = TriangleSoup(300);
            var fresh = new MeshBatch(u.Layout, 64, 64, Allocator.Persistent);
            var reused = new MeshBatch(u.Layout, 64, 64, Allocator.Persistent);
            var soupBatch = new MeshBatch(soup.Layout, 64, 64, Allocator.Persistent);
            var scratchA = new IslandScratch(Allocator.Persistent);
            var scratchB = new IslandScratch(Allocator.Persistent);
            try
            {
                Cut(u, new CutPlane(math.normalize(new float3(0.1f, 1f, 0.05f)), 0.3f), out positive, out negative);
                IslandSplitter.Split(positive, ref fresh, ref scratchA);
                IslandSplitter.Split(soup, ref soupBatch, ref scratchB);
                IslandSplitter.Split(negative, ref reused, ref scratchB);
                reused.Clear(u.Layout);
                IslandSplitter.Split(positive, ref reused, ref scratchB);
                Assert.That(reused.Count, Is.EqualTo(fresh.Count));
                AssertSameLists(fresh, reused);
            }
            finally
            {
                scratchA.Dispose();
                scratchB.Dispose();
                soupBatch.Dispose();
                fresh.Dispose();
                reused.Dispose();
                soup.Dispose();
                u.Dispose();
                positive.Dispose();
                negative.Dispose();
            }
        }

        static void AssertSameLists(in MeshBatch expected, in MeshBatch actual)
        {
            Assert.That(actual.Positions.Length, Is.EqualTo(expected.Positions.Length));
            Assert.That(actual.Attributes.Length, Is.EqualTo(expected.Attributes.Length));
            Assert.That(actual.Indices.Length, Is.EqualTo(expected.Indices.Length));
            Assert.That(actual.SubMeshes.Length, Is.EqualTo(expected.SubMeshes.Length));
            int mismatches = 0;
            for (int i = 0; i < expected.Positions.Length; i++)
                if (!expected.Positions[i].Equals(actual.Positions[i])) mismatches++;
            for (int i = 0; i < expected.Attributes.Length; i++)
                if (expected.Attributes[i] != actual.Attributes[i]) mismatches++;
            for (int i = 0; i < expected.Indices.Length; i++)
                if (expected.Indices[i] != actual.Indices[i]) mismatches++;
            for (int i = 0; i < expected.SubMeshes.Length; i++)
                if (!expected.SubMeshes[i].Equals(actual.SubMeshes[i])) mismatches++;
            for (int i = 0; i < expected.Entries.Length; i++)
            {
                MeshBatchEntry x = expected.Entries[i], y = actual.Entries[i];
                if (x.VertexStart != y.VertexStart || x.VertexCount != y.VertexCount || x.IndexStart != y.IndexStart ||
                    x.IndexCount != y.IndexCount || x.SubMeshStart != y.SubMeshStart || x.SubMeshCount != y.SubMeshCount)
                    mismatches++;
            }
            Assert.That(mismatches, Is.EqualTo(0), "identical batches");
        }

        // ---- empty and bad input ---------------------------------------------------------------------------------

        [Test]
        public void MeshWithoutTriangles_GivesNoPart()
        {
            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, 4, 4, 1, Allocator.Persistent);
            var batch = new MeshBatch(mesh.Layout, 4, 4, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            try
            {
                Assert.That(IslandSplitter.Split(mesh, ref batch, ref scratch), Is.EqualTo(0));
                mesh.Positions.Add(new float3(1f, 2f, 3f));
                mesh.CloseSubMesh();
                Assert.That(IslandSplitter.Split(mesh, ref batch, ref scratch), Is.EqualTo(0));
                Assert.That(IslandSplitter.Count(mesh, ref scratch), Is.EqualTo(0));
                Assert.That(batch.Count, Is.EqualTo(0));
                Assert.That(batch.Positions.Length, Is.EqualTo(0));
            }
            finally
            {
                scratch.Dispose();
                batch.Dispose();
                mesh.Dispose();
            }
        }

        [Test]
        public void InvalidInput_Throws_AndAppendsNothing()
        {
            MeshBuffers box = BoxShape.Create(new float3(1f), Allocator.Persistent);
            var batch = new MeshBatch(box.Layout, 4, 4, Allocator.Persistent);
            var otherLayout = new MeshBatch(VertexLayout.PositionsOnly, 4, 4, Allocator.Persistent);
            var scratch = new IslandScratch(Allocator.Persistent);
            try
            {
                Assert.Throws<ArgumentException>(() => IslandSplitter.Split(box, ref otherLayout, ref scratch));

                int saved = box.Indices[4];
                box.Indices[4] = box.VertexCount;
                Assert.Throws<ArgumentException>(() => IslandSplitter.Split(box, ref batch, ref scratch));
                box.Indices[4] = saved;

                float3 p = box.Positions[0];
                box.Positions[0] = new float3(float.NaN, 0f, 0f);
                Assert.Throws<ArgumentException>(() => IslandSplitter.Split(box, ref batch, ref scratch));
                box.Positions[0] = p;

                box.SubMeshes[0] = new SubMeshRange(0, box.IndexCount - 3);
                Assert.Throws<ArgumentException>(() => IslandSplitter.Count(box, ref scratch));
                box.SubMeshes[0] = new SubMeshRange(0, box.IndexCount);

                var none = new IslandScratch();
                Assert.Throws<ArgumentException>(() => IslandSplitter.Count(box, ref none));

                Assert.That(batch.Count, Is.EqualTo(0));
                Assert.That(otherLayout.Count, Is.EqualTo(0));
                Assert.That(IslandSplitter.Split(box, ref batch, ref scratch), Is.EqualTo(1), "the repaired mesh splits");
            }
            finally
            {
                scratch.Dispose();
                otherLayout.Dispose();
                batch.Dispose();
                box.Dispose();
            }
        }
    }
}
