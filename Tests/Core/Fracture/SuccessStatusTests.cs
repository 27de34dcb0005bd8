// Success has its own status: a valid input and a fracture that ran report CutStatus.Valid, a plane cut Cut or NotCut.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class SuccessStatusTests
    {
        [Test]
        public void Validate_UsableMesh_IsValid()
        {
            var box = BoxShape.Create(new float3(1f), Allocator.Persistent);
            try
            {
                Assert.That(MeshValidation.Validate(box, -1), Is.EqualTo(CutStatus.Valid));
                Assert.That(MeshValidation.Validate(box, 0), Is.EqualTo(CutStatus.Valid), "an existing interior submesh");
                Assert.That(MeshValidation.Validate(box, box.SubMeshCount), Is.EqualTo(CutStatus.InvalidSubMeshes));
            }
            finally
            {
                box.Dispose();
            }
        }

        // A fracture without generations cuts nothing and still succeeds: its status says the input was valid.
        [Test]
        public void Fracture_WithoutGenerations_IsValid_AndHoldsTheInputWhole()
        {
            var box = BoxShape.Create(new float3(1f), Allocator.Persistent);
            var settings = FractureInvariantTests.SettingsFor(box, 0, 1u);
            var result = RealtimeDestruction.Core.Fracture.Run(box, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Status, Is.EqualTo(CutStatus.Valid));
                Assert.That(result.Count, Is.EqualTo(1));
                Assert.That(result.Meshes.Entries[0].IndexCount, Is.EqualTo(box.IndexCount), "every triangle of the input");
            }
            finally
            {
                result.Dispose();
                box.Dispose();
            }
        }

        [Test]
        public void Fracture_OfAnInvalidInput_GivesItsValidationError()
        {
            var box = BoxShape.Create(new float3(1f), Allocator.Persistent);
            var settings = FractureInvariantTests.SettingsFor(box, 2, 1u);
            box.Positions[2] = new float3(float.NaN, 0f, 0f);
            var result = RealtimeDestruction.Core.Fracture.Run(box, settings, Allocator.Persistent);
            try
            {
                Assert.That(result.Status, Is.EqualTo(CutStatus.NonFinitePosition));
                Assert.That(result.Count, Is.EqualTo(0));
                Assert.That(result.Notes, Is.EqualTo(FractureNotes.None));
            }
            finally
            {
                result.Dispose();
                box.Dispose();
            }
        }

        // A plane cut reports what the plane did, never Valid.
        [Test]
        public void PlaneCut_ReportsCutOrNotCut_NeverValid([Values(0f, 0.25f, 5f)] float offset)
        {
            var box = BoxShape.Create(new float3(1f), Allocator.Persistent);
            var positive = new MeshBuffers(box.Layout, 64, 64, 2, Allocator.Persistent);
            var negative = new MeshBuffers(box.Layout, 64, 64, 2, Allocator.Persistent);
            var scratch = new CutScratch(Allocator.Persistent);
            try
            {
                var plane = new CutPlane(new float3(0f, 1f, 0f), offset);
                CutResult result = PlaneCut.Cut(box, plane, CutOptions.Default, ref positive, ref negative, ref scratch);
                Assert.That(result.Status, Is.EqualTo(offset < 1f ? CutStatus.Cut : CutStatus.NotCut));
                Assert.That(result.IsError, Is.False);
            }
            finally
            {
                scratch.Dispose();
                negative.Dispose();
                positive.Dispose();
                box.Dispose();
            }
        }

        // Every status has its own text; IsError holds exactly for the refusals.
        [Test]
        public void EveryStatus_HasItsText_AndOnlyRefusalsAreErrors()
        {
            foreach (CutStatus status in Enum.GetValues(typeof(CutStatus)))
            {
                Assert.That(CutStatusText.Describe(status), Does.Not.StartWith("Unknown"), status.ToString());
                bool refusal = status != CutStatus.Cut && status != CutStatus.NotCut && status != CutStatus.Valid;
                Assert.That(new CutResult { Status = status }.IsError, Is.EqualTo(refusal), status.ToString());
            }
        }
    }
}
