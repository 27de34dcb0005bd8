// FractureOperation's documented contract: a result under any allocator is the same pieces, misuse throws the
// documented exceptions (and leaves a running fracture intact), and a disposed operation refuses work.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class FractureOperationContractTests
    {
        static void AssertSamePieces(in FractureResult expected, in FractureResult actual, string context)
        {
            Assert.That(actual.Status, Is.EqualTo(expected.Status), context + ": status");
            Assert.That(actual.Notes, Is.EqualTo(expected.Notes), context + ": notes");
            Assert.That(actual.Count, Is.EqualTo(expected.Count), context + ": pieces");
            Assert.That(actual.Meshes.Count, Is.EqualTo(expected.Meshes.Count), context + ": meshes");
            Assert.That(actual.Meshes.Positions.AsArray().ToArray(), Is.EqualTo(expected.Meshes.Positions.AsArray().ToArray()), context + ": positions");
            Assert.That(actual.Meshes.Attributes.AsArray().ToArray(), Is.EqualTo(expected.Meshes.Attributes.AsArray().ToArray()), context + ": attributes");
            Assert.That(actual.Meshes.Indices.AsArray().ToArray(), Is.EqualTo(expected.Meshes.Indices.AsArray().ToArray()), context + ": indices");
            Assert.That(actual.Meshes.SubMeshes.AsArray().ToArray(), Is.EqualTo(expected.Meshes.SubMeshes.AsArray().ToArray()), context + ": submeshes");
            Assert.That(actual.Meshes.Entries.AsArray().ToArray(), Is.EqualTo(expected.Meshes.Entries.AsArray().ToArray()), context + ": entries");
            for (int i = 0; i < expected.Count; i++)
            {
                FracturePiece e = expected.Pieces[i], a = actual.Pieces[i];
                Assert.That(a.Id, Is.EqualTo(e.Id), context + ": piece " + i + " id");
                Assert.That(a.Parent, Is.EqualTo(e.Parent), context + ": piece " + i + " parent");
                Assert.That(a.Generation, Is.EqualTo(e.Generation), context + ": piece " + i + " generation");
                Assert.That(a.Bounds, Is.EqualTo(e.Bounds), context + ": piece " + i + " bounds");
                Assert.That(a.Mass.Mass, Is.EqualTo(e.Mass.Mass), context + ": piece " + i + " mass");
            }
        }

        // An inside-out box, so the result carries a note that the copy must keep.
        static MeshBuffers InsideOutBox()
        {
            var box = BoxShape.Create(new float3(2f, 1f, 1f), Allocator.Persistent);
            for (int t = 0; t + 2 < box.IndexCount; t += 3)
            {
                int b = box.Indices[t + 1];
                box.Indices[t + 1] = box.Indices[t + 2];
                box.Indices[t + 2] = b;
            }
            return box;
        }

        [Test]
        public void Complete_WithAnotherAllocator_CopiesTheSamePiecesStatusAndNotes([Values(0, 3)] int generations)
        {
            var box = InsideOutBox();
            var settings = FractureInvariantTests.SettingsFor(box, generations, 4u);
            var operation = new FractureOperation();
            FractureResult handedOver = default, copied = default;
            try
            {
                handedOver = operation.Run(box, settings).Complete(Allocator.Persistent);
                Assert.That(handedOver.Notes, Is.EqualTo(FractureNotes.InputReoriented));
                copied = operation.Run(box, settings).Complete(Allocator.TempJob);
                Assert.That(copied.IsBorrowed, Is.False);
                AssertSamePieces(handedOver, copied, "TempJob copy, generations " + generations);
                double volume = 0;
                for (int i = 0; i < copied.Count; i++)
                    volume += copied.Pieces[i].Mass.Volume;
                Assert.That(volume, Is.EqualTo(2.0).Within(1e-5), "the outward-wound pieces' volumes add up to the box's");
            }
            finally
            {
                handedOver.Dispose();
                copied.Dispose();
                operation.Dispose();
                box.Dispose();
            }
        }

        [Test]
        public void Complete_WithNothingScheduled_Throws_AndIsCompletedHolds()
        {
            using (var operation = new FractureOperation())
            {
                Assert.That(operation.IsCompleted, Is.True, "nothing scheduled");
                Assert.That(() => operation.Complete(Allocator.Persistent), Throws.InvalidOperationException);
                Assert.That(() => operation.CompleteInPlace(), Throws.InvalidOperationException);
            }
        }

        [Test]
        public void Schedule_WhileAFractureRuns_Throws_AndTheRunningOneCompletesIntact()
        {
            var sphere = UvSphereShape.Create(1f, 16, 8, Allocator.Persistent);
            var settings = FractureInvariantTests.SettingsFor(sphere, 3, 2u);
            var operation = new FractureOperation();
            FractureResult result = default;
            try
            {
                operation.Schedule(sphere, settings);
                Assert.That(() => operation.Schedule(sphere, settings), Throws.InvalidOperationException);
                Assert.That(() => operation.Run(sphere, settings), Throws.InvalidOperationException);
                result = operation.Complete(Allocator.Persistent);
                Assert.That(operation.IsCompleted, Is.True);
                FractureInvariantTests.CheckPieces(sphere, settings, result, "after a refused Schedule");
                Assert.That(() => operation.Complete(Allocator.Persistent), Throws.InvalidOperationException, "taken");
            }
            finally
            {
                result.Dispose();
                operation.Dispose();
                sphere.Dispose();
            }
        }

        [Test]
        public void UncreatedInput_Throws_AndTheOperationStaysUsable()
        {
            var sphere = UvSphereShape.Create(1f, 16, 8, Allocator.Persistent);
            var settings = FractureInvariantTests.SettingsFor(sphere, 2, 2u);
            var operation = new FractureOperation();
            FractureResult result = default;
            try
            {
                Assert.That(() => operation.Run(default(MeshBuffers), settings), Throws.ArgumentException);
                Assert.That(() => operation.Schedule(default(MeshBuffers), settings), Throws.ArgumentException);
                Assert.That(operation.IsCompleted, Is.True);
                result = operation.Schedule(sphere, settings).Complete(Allocator.Persistent);
                FractureInvariantTests.CheckPieces(sphere, settings, result, "after refused inputs");
            }
            finally
            {
                result.Dispose();
                operation.Dispose();
                sphere.Dispose();
            }
        }

        [Test]
        public void DisposedOperation_RefusesWork_AndDisposeTwiceIsHarmless()
        {
            var box = BoxShape.Create(new float3(1f), Allocator.Persistent);
            var settings = FractureInvariantTests.SettingsFor(box, 2, 1u);
            var operation = new FractureOperation();
            try
            {
                operation.Run(box, settings);
                Assert.That(operation.IsDisposed, Is.False);
                operation.Dispose();
                Assert.That(operation.IsDisposed, Is.True);
                Assert.That(() => operation.Dispose(), Throws.Nothing);
                Assert.That(() => operation.Run(box, settings), Throws.TypeOf<ObjectDisposedException>());
                Assert.That(() => operation.Schedule(box, settings), Throws.TypeOf<ObjectDisposedException>());
                Assert.That(() => operation.Complete(Allocator.Persistent), Throws.TypeOf<ObjectDisposedException>());
                Assert.That(() => operation.CompleteInPlace(), Throws.TypeOf<ObjectDisposedException>());
            }
            finally
            {
                operation.Dispose();
                box.Dispose();
            }
        }

        // Generations and budget outside their ranges are clamped, never an error: more than MaxGenerations cuts at
        // most MaxGenerations deep, a negative count cuts nothing, and a budget below one keeps the input whole.
        [Test]
        public void OutOfRangeGenerationsAndBudget_AreClamped()
        {
            var box = BoxShape.Create(new float3(1f), Allocator.Persistent);
            try
            {
                var settings = FractureInvariantTests.SettingsFor(box, -3, 1u);
                using (var none = new FractureResultScope(RealtimeDestruction.Core.Fracture.Run(box, settings, Allocator.Persistent)))
                {
                    Assert.That(none.Result.Status, Is.EqualTo(CutStatus.Valid));
                    Assert.That(none.Result.Count, Is.EqualTo(1));
                    Assert.That(none.Result.Pieces[0].Generation, Is.EqualTo(0));
                }

                settings = FractureInvariantTests.SettingsFor(box, 4, 1u);
                settings.MaxPieces = -5;
                using (var whole = new FractureResultScope(RealtimeDestruction.Core.Fracture.Run(box, settings, Allocator.Persistent)))
                {
                    Assert.That(whole.Result.Count, Is.EqualTo(1), "a budget below one is one piece");
                    Assert.That(whole.Result.Pieces[0].Mass.Volume, Is.EqualTo(1f).Within(1e-5f));
                }

                settings = FractureInvariantTests.SettingsFor(box, FractureSettings.MaxGenerations + 5, 1u);
                settings.MaxPieces = 8;
                using (var deep = new FractureResultScope(RealtimeDestruction.Core.Fracture.Run(box, settings, Allocator.Persistent)))
                {
                    Assert.That(deep.Result.Status, Is.EqualTo(CutStatus.Valid));
                    Assert.That(deep.Result.Count, Is.InRange(2, 8));
                    for (int i = 0; i < deep.Result.Count; i++)
                        Assert.That(deep.Result.Pieces[i].Generation, Is.InRange(1, FractureSettings.MaxGenerations));
                }
            }
            finally
            {
                box.Dispose();
            }
        }

        // Disposes a result at the end of a using block.
        struct FractureResultScope : IDisposable
        {
            public FractureResult Result;
            public FractureResultScope(FractureResult result) { Result = result; }
            public void Dispose() => Result.Dispose();
        }
    }
}
