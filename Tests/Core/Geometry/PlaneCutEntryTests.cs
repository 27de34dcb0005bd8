// PlaneCut.Cut's entry contract: every refused call (bad mesh, plane, options, outputs or scratch) empties outputs
// that held an earlier cut, reports no counts and does not touch the scratch; a tolerance of zero and the plane's
// scale are accepted; a plane that misses says which side holds the mesh.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    public class PlaneCutEntryTests
    {
        static readonly CutPlane k_Across = new CutPlane(math.normalize(new float3(0.3f, 1f, 0.2f)), 0.05f);

        // Cuts the box once (filling both outputs), then makes the call under test into the same outputs.
        static CutResult CutAfterAFullCut(MeshBuffers input, CutPlane plane, CutOptions options, bool createOutputs,
            bool createScratch, out int positiveLeft, out int negativeLeft)
        {
            var box = BoxShape.Create(new float3(1f), Allocator.Persistent);
            var positive = new MeshBuffers(box.Layout, 16, 16, 2, Allocator.Persistent);
            var negative = new MeshBuffers(box.Layout, 16, 16, 2, Allocator.Persistent);
            var scratch = new CutScratch(Allocator.Persistent);
            try
            {
                CutResult first = PlaneCut.Cut(box, k_Across, CutOptions.Default, ref positive, ref negative, ref scratch);
                Assert.That(first.Status, Is.EqualTo(CutStatus.Cut));
                Assert.That(positive.IndexCount, Is.GreaterThan(0));
                Assert.That(negative.IndexCount, Is.GreaterThan(0));
                var noScratch = default(CutScratch);
                var noMesh = default(MeshBuffers);
                CutResult result = createOutputs
                    ? createScratch
                        ? PlaneCut.Cut(input.IsCreated ? input : box, plane, options, ref positive, ref negative, ref scratch)
                        : PlaneCut.Cut(input.IsCreated ? input : box, plane, options, ref positive, ref negative, ref noScratch)
                    : PlaneCut.Cut(box, plane, options, ref positive, ref noMesh, ref scratch);
                positiveLeft = positive.VertexCount + positive.IndexCount;
                negativeLeft = negative.VertexCount + negative.IndexCount;
                return result;
            }
            finally
            {
                scratch.Dispose();
                negative.Dispose();
                positive.Dispose();
                box.Dispose();
            }
        }

        static void ExpectRefused(CutResult result, CutStatus status, int positiveLeft, int negativeLeft, string context)
        {
            Assert.That(result.Status, Is.EqualTo(status), context);
            Assert.That(result.IsError, Is.True, context);
            Assert.That(positiveLeft, Is.EqualTo(0), context + ": the positive output is emptied");
            Assert.That(negativeLeft, Is.EqualTo(0), context + ": the negative output is emptied");
            Assert.That(result.SplitTriangleCount + result.CapLoopCount + result.CapTriangleCount + result.NudgeCount +
                        result.OnPlaneVertexCount + result.WholeSide, Is.EqualTo(0), context + ": no counts");
        }

        [Test]
        public void RefusedOptions_EmptyOutputsThatHeldACut(
            [Values("negative tolerance", "NaN tolerance", "zero uv scale", "NaN uv scale", "interior -2", "interior 1")]
            string bad)
        {
            var options = CutOptions.Default;
            CutStatus expected = CutStatus.InvalidArguments;
            switch (bad)
            {
                case "negative tolerance": options.RelativeTolerance = -1e-6f; break;
                case "NaN tolerance": options.RelativeTolerance = float.NaN; break;
                case "zero uv scale": options.CapMetresPerUv = 0f; break;
                case "NaN uv scale": options.CapMetresPerUv = float.NaN; break;
                case "interior -2": options.InteriorSubMesh = -2; expected = CutStatus.InvalidSubMeshes; break;
                case "interior 1": options.InteriorSubMesh = 1; expected = CutStatus.InvalidSubMeshes; break;
            }
            CutResult result = CutAfterAFullCut(default, k_Across, options, true, true, out int p, out int n);
            ExpectRefused(result, expected, p, n, bad);
        }

        [Test]
        public void RefusedPlane_EmptiesOutputsThatHeldACut()
        {
            CutResult result = CutAfterAFullCut(default, new CutPlane(new float3(0f, float.NaN, 1f), 0f), CutOptions.Default,
                true, true, out int p, out int n);
            ExpectRefused(result, CutStatus.InvalidPlane, p, n, "NaN normal");
        }

        [Test]
        public void RefusedMesh_EmptiesOutputsThatHeldACut()
        {
            var bad = BoxShape.Create(new float3(1f), Allocator.Persistent);
            try
            {
                bad.Indices[4] = bad.VertexCount;
                CutResult result = CutAfterAFullCut(bad, k_Across, CutOptions.Default, true, true, out int p, out int n);
                ExpectRefused(result, CutStatus.IndexOutOfRange, p, n, "index out of range");
            }
            finally
            {
                bad.Dispose();
            }
        }

        [Test]
        public void UncreatedScratchOrOutput_IsInvalidArguments()
        {
            CutResult result = CutAfterAFullCut(default, k_Across, CutOptions.Default, true, false, out int p, out int n);
            ExpectRefused(result, CutStatus.InvalidArguments, p, n, "no scratch");

            result = CutAfterAFullCut(default, k_Across, CutOptions.Default, false, true, out p, out _);
            Assert.That(result.Status, Is.EqualTo(CutStatus.InvalidArguments), "no negative output");
            Assert.That(p, Is.EqualTo(0), "the created positive output is emptied");
        }

        [Test]
        public void UncreatedInput_IsInvalidArguments_AndEmptiesTheOutputs()
        {
            var positive = new MeshBuffers(VertexLayout.PositionsOnly, 16, 16, 2, Allocator.Persistent);
            var negative = new MeshBuffers(VertexLayout.PositionsOnly, 16, 16, 2, Allocator.Persistent);
            var scratch = new CutScratch(Allocator.Persistent);
            try
            {
                positive.Indices.Add(0);
                negative.Positions.Add(float3.zero);
                CutResult result = PlaneCut.Cut(default(MeshBuffers), k_Across, CutOptions.Default, ref positive, ref negative, ref scratch);
                Assert.That(result.Status, Is.EqualTo(CutStatus.InvalidArguments));
                Assert.That(positive.IndexCount, Is.EqualTo(0));
                Assert.That(negative.VertexCount, Is.EqualTo(0));
            }
            finally
            {
                scratch.Dispose();
                negative.Dispose();
                positive.Dispose();
            }
        }

        [Test]
        public void ZeroTolerance_AndAnUnnormalisedPlane_CutLikeTheUnitPlane()
        {
            var box = BoxShape.Create(new float3(1f), Allocator.Persistent);
            try
            {
                var options = CutOptions.Default;
                options.RelativeTolerance = 0f;
                var unit = new CutPlane(new float3(0f, 1f, 0f), 0.25f);
                var scaled = new CutPlane(new float3(0f, 4f, 0f), 1f);
                using (var a = CutOutcome.Run(box, unit, options))
                using (var b = CutOutcome.Run(box, scaled, CutOptions.Default))
                {
                    Assert.That(a.Result.Status, Is.EqualTo(CutStatus.Cut), "a tolerance of zero is allowed");
                    Assert.That(b.Result.Status, Is.EqualTo(CutStatus.Cut));
                    Assert.That(MeshStats.SignedVolume(a.Positive), Is.EqualTo(0.25).Within(1e-6));
                    Assert.That(MeshStats.SignedVolume(b.Positive), Is.EqualTo(0.25).Within(1e-6), "the distance scales with the normal");
                    Assert.That(MeshStats.SignedVolume(b.Negative), Is.EqualTo(0.75).Within(1e-6));
                    Assert.That(b.Result.NudgeCount, Is.EqualTo(0));
                }
            }
            finally
            {
                box.Dispose();
            }
        }

        [Test]
        public void MissingPlane_PutsTheMeshWholeOnItsSide([Values(1, -1)] int side)
        {
            var box = BoxShape.Create(new float3(1f), Allocator.Persistent);
            try
            {
                using (var o = CutOutcome.Run(box, new CutPlane(new float3(0f, 1f, 0f), -2f * side), CutOptions.Default))
                {
                    Assert.That(o.Result.Status, Is.EqualTo(CutStatus.NotCut));
                    Assert.That(o.Result.IsError, Is.False);
                    Assert.That(o.Result.WholeSide, Is.EqualTo(side));
                    MeshBuffers whole = side > 0 ? o.Positive : o.Negative;
                    MeshBuffers empty = side > 0 ? o.Negative : o.Positive;
                    Assert.That(MeshStats.SignedVolume(whole), Is.EqualTo(1.0).Within(1e-6));
                    Assert.That(empty.IndexCount, Is.EqualTo(0));
                }
            }
            finally
            {
                box.Dispose();
            }
        }
    }
}
