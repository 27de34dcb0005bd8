// The unsafe kernels' bounds checks: live in the configurations the tests run in, absent from Benchmark (as from
// Unity players, which never define ENABLE_UNITY_COLLECTIONS_CHECKS).
using System;
using System.IO;
using System.Linq;
using System.Xml.Linq;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.DotNet.Conventions;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.DotNet.Diagnostics
{
    public class KernelChecksTests
    {
        [Test]
        public void Checks_AreCompiledIn_ForTheTests()
        {
            Assert.That(() => KernelChecks.Index(3, 3), Throws.TypeOf<IndexOutOfRangeException>());
            Assert.That(() => KernelChecks.Index(-1, 3), Throws.TypeOf<IndexOutOfRangeException>());
            Assert.That(() => KernelChecks.Range(2, 2, 3), Throws.TypeOf<IndexOutOfRangeException>());
            Assert.That(() => KernelChecks.Range(-1, 1, 3), Throws.TypeOf<IndexOutOfRangeException>());
            Assert.That(() => { KernelChecks.Index(2, 3); KernelChecks.Range(1, 2, 3); KernelChecks.Range(3, 0, 3); }, Throws.Nothing);
            int left = 2;
            KernelChecks.Step(ref left);
            KernelChecks.Step(ref left);
            Assert.That(left, Is.EqualTo(0));
            Assert.That(() => KernelChecks.Step(ref left), Throws.InvalidOperationException, "a walk longer than its buffer");
        }

        // A kernel handed an id outside its buffer fails with an exception, not an access violation.
        [Test]
        public unsafe void CapLoopBuilder_EdgeToAPointThatDoesNotExist_Throws()
        {
            var cap = new CapScratch(Allocator.Persistent);
            try
            {
                cap.EdgeFrom.Add(0);
                cap.EdgeTo.Add(1);
                cap.EdgeFrom.Add(1);
                cap.EdgeTo.Add(1 << 20);
                float2* points = stackalloc float2[2];
                points[0] = new float2(0f, 0f);
                points[1] = new float2(1f, 0f);
                var pointer = points;
                Assert.That(() => CapLoopBuilder.Build(2, pointer, ref cap), Throws.TypeOf<IndexOutOfRangeException>());
            }
            finally
            {
                cap.Dispose();
            }
        }

        // The cut of a fracture's own piece skips the input's validation, so its classification is what meets a bad
        // index first: it must fail there as an exception (its kernel reads the vertex's side through a raw pointer).
        [Test]
        public void PlaneCut_OwnPieceWithAnIndexPastTheVertices_Throws()
        {
            var cube = BoxShape.Create(new float3(1f), Allocator.Persistent);
            var positive = new MeshBuffers(cube.Layout, 16, 16, 2, Allocator.Persistent);
            var negative = new MeshBuffers(cube.Layout, 16, 16, 2, Allocator.Persistent);
            var scratch = new CutScratch(Allocator.Persistent);
            try
            {
                cube.Indices[4] = cube.VertexCount + 1000;
                var options = CutOptions.Default;
                options.InteriorSubMesh = 0;
                var source = MeshSource.From(cube);
                var plane = new CutPlane(new float3(0f, 1f, 0f), 0.1f);
                Assert.That(() => PlaneCut.CutOwnPiece(source, plane, options, ref positive, ref negative, ref scratch),
                    Throws.TypeOf<IndexOutOfRangeException>());
            }
            finally
            {
                scratch.Dispose();
                negative.Dispose();
                positive.Dispose();
                cube.Dispose();
            }
        }

        // The lowest-index union-find (the edge analysis' components, the tolerance weld) walks parents through a raw
        // pointer: a parent outside the array fails as an exception, whichever end of the walk it is met at.
        [Test]
        public unsafe void UnionFind_LowestIndexParentOutsideTheArray_Throws()
        {
            int* parent = stackalloc int[3];
            parent[0] = 0;
            parent[1] = 0;
            parent[2] = 1 << 20;
            int* p = parent;
            Assert.That(UnionFind.Find(p, 3, 1), Is.EqualTo(0));
            Assert.That(() => UnionFind.Find(p, 3, 2), Throws.TypeOf<IndexOutOfRangeException>());
            Assert.That(() => UnionFind.Find(p, 3, 3), Throws.TypeOf<IndexOutOfRangeException>());
            parent[2] = -1;
            Assert.That(() => UnionFind.UnionByLowestIndex(p, 3, 1, 2), Throws.TypeOf<IndexOutOfRangeException>());
        }

        [Test]
        public void Symbol_IsDefinedForEveryConfigurationButBenchmark()
        {
            string props = Path.Combine(RepositoryLayout.Root, "DotNet~", "Directory.Build.props");
            var defines = XDocument.Load(props).Descendants("DefineConstants")
                .Where(e => e.Value.Contains(KernelChecks.Symbol)).ToList();
            Assert.That(defines, Has.Count.EqualTo(1), "one definition of " + KernelChecks.Symbol);
            Assert.That((string)defines[0].Attribute("Condition"), Is.EqualTo("'$(Configuration)' != 'Benchmark'"));
        }
    }
}
