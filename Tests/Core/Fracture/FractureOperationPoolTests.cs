// The pool of fracture operations: reuse, its bound, returning running or broken operations, and freeing memory.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    [SynchronousBurst] // Run and Schedule are compared bit for bit: both must be Burst-compiled code
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class FractureOperationPoolTests
    {
        [Test]
        public void Rent_AfterReturn_GivesTheSameOperation_WhichFracturesAsANewOne()
        {
            var sphere = UvSphereShape.Create(1f, 24, 12, Allocator.Persistent);
            var first = FractureInvariantTests.SettingsFor(sphere, 4, 5u);
            var second = FractureInvariantTests.SettingsFor(sphere, 3, 6u);
            var expected = RealtimeDestruction.Core.Fracture.Run(sphere, second, Allocator.Persistent);
            var pool = new FractureOperationPool();
            try
            {
                FractureOperation operation = pool.Rent();
                operation.Schedule(sphere, first).CompleteInPlace();
                pool.Return(operation);
                Assert.That(pool.IdleCount, Is.EqualTo(1));
                Assert.That(() => operation.CompleteInPlace(), Throws.InvalidOperationException, "its result was dropped");

                FractureOperation again = pool.Rent();
                Assert.That(again, Is.SameAs(operation));
                Assert.That(pool.IdleCount, Is.EqualTo(0));
                FractureBehaviourTests.AssertIdentical(expected, again.Schedule(sphere, second).CompleteInPlace());
                pool.Return(again);
            }
            finally
            {
                pool.Dispose();
                expected.Dispose();
                sphere.Dispose();
            }
        }

        [Test]
        public void Return_BeyondMaxIdle_DisposesTheOperation()
        {
            var pool = new FractureOperationPool(1);
            try
            {
                FractureOperation a = pool.Rent();
                FractureOperation b = pool.Rent();
                Assert.That(b, Is.Not.SameAs(a));
                pool.Return(a);
                pool.Return(b);
                Assert.That(pool.IdleCount, Is.EqualTo(1));
                Assert.That(a.IsDisposed, Is.False, "kept");
                Assert.That(b.IsDisposed, Is.True, "the pool was full");

                pool.MaxIdle = 0;
                Assert.That(pool.IdleCount, Is.EqualTo(0));
                Assert.That(a.IsDisposed, Is.True, "lowering the bound frees the extra operations");
            }
            finally
            {
                pool.Dispose();
            }
        }

        // A fracture still running when its operation comes back (an object disabled mid-fracture) is waited for,
        // so nothing leaks and the operation is reusable at once.
        [Test]
        public void Return_OfARunningFracture_WaitsForItsJobs()
        {
            var torus = TorusShape.Create(1f, 0.4f, 48, 24, Allocator.Persistent);
            var settings = FractureInvariantTests.SettingsFor(torus, 6, 2u);
            var pool = new FractureOperationPool();
            try
            {
                FractureOperation operation = pool.Rent();
                operation.Schedule(torus, settings);
                pool.Return(operation);
                Assert.That(operation.IsCompleted, Is.True);
                Assert.That(pool.Rent().Run(torus, settings).CompleteInPlace().Count, Is.GreaterThan(1));
                pool.Return(operation);
            }
            finally
            {
                pool.Dispose();
                torus.Dispose();
            }
        }

        [Test]
        public void Return_IgnoresNullAndDisposed_AndRefusesADuplicate()
        {
            var pool = new FractureOperationPool();
            var disposed = new FractureOperation();
            disposed.Dispose();
            try
            {
                pool.Return(null);
                pool.Return(disposed);
                Assert.That(pool.IdleCount, Is.EqualTo(0));
                FractureOperation operation = pool.Rent();
                pool.Return(operation);
                Assert.That(() => pool.Return(operation), Throws.InvalidOperationException);
                Assert.That(pool.IdleCount, Is.EqualTo(1));
            }
            finally
            {
                pool.Dispose();
            }
        }

        [Test]
        public void Rent_SkipsAnIdleOperationDisposedMeanwhile()
        {
            var pool = new FractureOperationPool();
            try
            {
                FractureOperation operation = pool.Rent();
                pool.Return(operation);
                operation.Dispose();
                FractureOperation next = pool.Rent();
                Assert.That(next, Is.Not.SameAs(operation));
                Assert.That(next.IsDisposed, Is.False);
                pool.Return(next);
            }
            finally
            {
                pool.Dispose();
            }
        }

        [Test]
        public void MaxIdle_IsAtLeastZero_AndLoweringItKeepsExactlyTheNewBound()
        {
            var none = new FractureOperationPool(-3);
            Assert.That(none.MaxIdle, Is.EqualTo(0), "a negative bound is zero");
            FractureOperation returned = none.Rent();
            none.Return(returned);
            Assert.That(returned.IsDisposed, Is.True, "a pool of bound zero keeps nothing");
            Assert.That(none.IdleCount, Is.EqualTo(0));
            none.Dispose();

            var pool = new FractureOperationPool(3);
            try
            {
                Assert.That(pool.MaxIdle, Is.EqualTo(3));
                FractureOperation a = pool.Rent(), b = pool.Rent(), c = pool.Rent();
                pool.Return(a);
                pool.Return(b);
                pool.Return(c);
                Assert.That(pool.IdleCount, Is.EqualTo(3), "up to the bound, all kept");
                Assert.That(c.IsDisposed, Is.False);
                pool.MaxIdle = 1;
                Assert.That(pool.MaxIdle, Is.EqualTo(1));
                Assert.That(pool.IdleCount, Is.EqualTo(1), "lowered to one: one stays");
                int disposed = (a.IsDisposed ? 1 : 0) + (b.IsDisposed ? 1 : 0) + (c.IsDisposed ? 1 : 0);
                Assert.That(disposed, Is.EqualTo(2));
                pool.MaxIdle = -1;
                Assert.That(pool.MaxIdle, Is.EqualTo(0));
                Assert.That(pool.IdleCount, Is.EqualTo(0));
            }
            finally
            {
                pool.Dispose();
            }
        }

        [Test]
        public void ClearAndDispose_FreeTheIdleOperations()
        {
            var pool = new FractureOperationPool();
            FractureOperation a = pool.Rent();
            FractureOperation b = pool.Rent();
            pool.Return(a);
            pool.Clear();
            Assert.That(a.IsDisposed, Is.True);
            Assert.That(pool.IdleCount, Is.EqualTo(0));
            FractureOperation c = pool.Rent();
            Assert.That(c, Is.Not.SameAs(a), "still usable after Clear, with a new operation");
            c.Dispose();

            pool.Dispose();
            pool.Return(b);
            Assert.That(b.IsDisposed, Is.True, "returned after Dispose");
            Assert.That(() => pool.Rent(), Throws.TypeOf<ObjectDisposedException>());
        }
    }
}
