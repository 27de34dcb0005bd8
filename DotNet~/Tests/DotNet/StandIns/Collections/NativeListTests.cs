using System;
using NUnit.Framework;
using RealtimeDestruction.Tests.Support;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;

namespace RealtimeDestruction.Tests.StandIns.Collections
{
    public class NativeListTests : LeakCheckedFixture
    {
        [Test]
        public void GrowthKeepsContents()
        {
            var list = new NativeList<int>(Allocator.Persistent);
            Assert.That(list.IsEmpty, Is.True);
            int lastCapacity = list.Capacity;
            int growths = 0;
            for (int i = 0; i < 10000; i++)
            {
                list.Add(i * 3);
                if (list.Capacity != lastCapacity)
                {
                    growths++;
                    lastCapacity = list.Capacity;
                }
            }
            Assert.That(growths, Is.GreaterThan(5));
            Assert.That(list.Length, Is.EqualTo(10000));
            Assert.That(list.Capacity, Is.GreaterThanOrEqualTo(10000));
            bool intact = true;
            for (int i = 0; i < list.Length; i++)
                intact &= list[i] == i * 3;
            Assert.That(intact, Is.True);
            list.Dispose();
        }

        [Test]
        public void CapacityFollowsUnityPolicy()
        {
            // UnsafeList.SetCapacity: at least one 64-byte cache line of elements, rounded up to a power of two.
            var list = new NativeList<int>(1, Allocator.Persistent);
            Assert.That(list.Capacity, Is.EqualTo(16));
            list.Capacity = 100;
            Assert.That(list.Capacity, Is.EqualTo(128));
            list.ResizeUninitialized(20);
            Assert.Throws<ArgumentOutOfRangeException>(() => list.Capacity = 10);
            list.Dispose();
        }

        [Test]
        public void LengthSetterAndResizeClearNewElements()
        {
            var list = new NativeList<int>(4, Allocator.Persistent);
            list.Add(1);
            list.Add(2);
            list.Length = 40;
            Assert.That(list[0], Is.EqualTo(1));
            Assert.That(list[39], Is.EqualTo(0));
            list[39] = 5;
            list.Resize(10, NativeArrayOptions.ClearMemory);
            list.Resize(50, NativeArrayOptions.ClearMemory);
            Assert.That(list[39], Is.EqualTo(0));
            list.Dispose();
        }

        [Test]
        public void RemoveAtSwapBackClearAddRangeAndElementAt()
        {
            var list = new NativeList<int>(Allocator.Persistent);
            var source = new NativeArray<int>(new[] { 10, 20, 30, 40 }, Allocator.Persistent);
            list.AddRange(source);
            list.RemoveAtSwapBack(0);
            Assert.That(list.AsArray().ToArray(), Is.EqualTo(new[] { 40, 20, 30 }));
            list.ElementAt(1) += 5;
            Assert.That(list[1], Is.EqualTo(25));
            list.Clear();
            Assert.That(list.Length, Is.EqualTo(0));
            Assert.That(list.IsEmpty, Is.True);
            list.CopyFrom(source);
            Assert.That(list.Length, Is.EqualTo(4));
            var copy = list.ToArray(Allocator.Persistent);
            Assert.That(copy.ToArray(), Is.EqualTo(new[] { 10, 20, 30, 40 }));
            copy.Dispose();
            source.Dispose();
            list.Dispose();
        }

        [Test]
        public unsafe void AddRangeFromPointerAndUnsafePointers()
        {
            var list = new NativeList<int>(2, Allocator.Persistent);
            int* values = stackalloc int[] { 1, 2, 3 };
            list.AddRange(values, 3);
            int* ptr = list.GetUnsafePtr();
            Assert.That(ptr[2], Is.EqualTo(3));
            Assert.That(list.GetUnsafeReadOnlyPtr() == ptr, Is.True);
            Assert.Throws<ArgumentOutOfRangeException>(() => list.AddRange(values, -1));
            list.Dispose();
        }

        [Test]
        public void BoundsErrorsThrowWithUnityMessage()
        {
            var list = new NativeList<int>(8, Allocator.Persistent);
            list.Add(1);
            list.Add(2);
            list.Add(3);
            try
            {
                var e = Assert.Throws<IndexOutOfRangeException>(() => { int unused = list[3]; });
                Assert.That(e.Message, Is.EqualTo("Index 3 is out of range in container of '3' Length."));
                Assert.Throws<IndexOutOfRangeException>(() => list[-1] = 0);
                Assert.Throws<IndexOutOfRangeException>(() => list.ElementAt(3));
                Assert.Throws<IndexOutOfRangeException>(() => list.RemoveAtSwapBack(3));
                // Index within capacity but beyond length is still out of range.
                Assert.That(list.Capacity, Is.GreaterThan(3));
                Assert.Throws<IndexOutOfRangeException>(() => { int unused = list[4]; });
            }
            finally
            {
                list.Dispose();
            }
        }

        [Test]
        public void AddNoResizeRespectsCapacity()
        {
            var list = new NativeList<long>(1, Allocator.Persistent);
            int capacity = list.Capacity;
            for (int i = 0; i < capacity; i++)
                list.AddNoResize(i);
            Assert.Throws<InvalidOperationException>(() => list.AddNoResize(0));
            Assert.That(list.Length, Is.EqualTo(capacity));
            list.Dispose();
        }

        [Test]
        public void CopiesShareLengthAndBuffer()
        {
            var list = new NativeList<int>(Allocator.Persistent);
            var copy = list;
            for (int i = 0; i < 100; i++)
                copy.Add(i); // grows through the copy
            Assert.That(list.Length, Is.EqualTo(100));
            Assert.That(list[99], Is.EqualTo(99));
            list.Dispose();
        }

        [Test]
        public void UseAfterDisposeThroughACopyThrowsObjectDisposed()
        {
            var list = new NativeList<int>(Allocator.Persistent);
            list.Add(5);
            var copy = list;
            list.Dispose();
            Assert.That(list.IsCreated, Is.False);
            Assert.Throws<ObjectDisposedException>(() => { int unused = copy[0]; });
            Assert.Throws<ObjectDisposedException>(() => { int unused = copy.Length; });
            Assert.Throws<ObjectDisposedException>(() => copy.Add(1));
            Assert.Throws<ObjectDisposedException>(() => copy.ElementAt(0));
            Assert.Throws<ObjectDisposedException>(() => copy.AsArray());
            Assert.Throws<ObjectDisposedException>(() => { bool unused = copy.IsEmpty; });
        }

        [Test]
        public void DoubleDisposeThrowsAndDefaultDisposeIsANoOp()
        {
            var list = new NativeList<int>(Allocator.Persistent);
            var copy = list;
            list.Dispose();
            Assert.Throws<ObjectDisposedException>(() => list.Dispose());
            Assert.Throws<ObjectDisposedException>(() => copy.Dispose());

            var never = default(NativeList<int>);
            never.Dispose();
            Assert.That(never.IsCreated, Is.False);
            Assert.That(never.IsEmpty, Is.True);
        }

        [Test]
        public void AsArrayIsInvalidatedWhenTheListChanges()
        {
            var list = new NativeList<int>(Allocator.Persistent);
            list.Add(1);
            var view = list.AsArray();
            Assert.That(view[0], Is.EqualTo(1));
            view[0] = 2;
            Assert.That(list[0], Is.EqualTo(2));
            list.Add(3); // may reallocate: Unity invalidates every earlier AsArray()
            Assert.Throws<ObjectDisposedException>(() => { int unused = view[0]; });
            var fresh = list.AsArray();
            Assert.That(fresh.Length, Is.EqualTo(2));
            list.Dispose();
            Assert.Throws<ObjectDisposedException>(() => { int unused = fresh[0]; });
        }

        [Test]
        public void EnumeratorVisitsElements()
        {
            var list = new NativeList<int>(Allocator.Persistent);
            list.Add(1);
            list.Add(2);
            list.Add(4);
            int sum = 0;
            foreach (var value in list)
                sum += value;
            Assert.That(sum, Is.EqualTo(7));
            list.Dispose();
        }

        [Test]
        public void InvalidConstructionIsRejected()
        {
            Assert.Throws<ArgumentException>(() => new NativeList<int>(Allocator.None));
            Assert.Throws<ArgumentException>(() => new NativeList<int>(AllocatorManager.Invalid));
            Assert.Throws<ArgumentOutOfRangeException>(() => new NativeList<int>(-1, Allocator.Persistent));
        }

        [Test]
        public void AllocatorHandleConvertsFromAndToAllocator()
        {
            AllocatorManager.AllocatorHandle handle = Allocator.TempJob;
            Assert.That(handle == AllocatorManager.TempJob, Is.True);
            Assert.That(handle.ToAllocator, Is.EqualTo(Allocator.TempJob));
            Assert.That(handle.Index, Is.EqualTo((ushort)3));
            Assert.That(AllocatorManager.Persistent.ToAllocator, Is.EqualTo(Allocator.Persistent));
            Assert.That(handle.IsCustomAllocator, Is.False);
            Assert.That(AllocatorManager.Temp < AllocatorManager.Persistent, Is.True);
        }

        [Test]
        public void CollectionHelperCreatesArrays()
        {
            var cleared = CollectionHelper.CreateNativeArray<int>(8, Allocator.Persistent);
            Assert.That(cleared.Length, Is.EqualTo(8));
            Assert.That(cleared[7], Is.EqualTo(0));
            cleared.Dispose();
            Assert.Throws<ArgumentException>(() => CollectionHelper.CreateNativeArray<int>(8, AllocatorManager.None));
        }

        [Test]
        public void NativeReferenceHoldsAValue()
        {
            var reference = new NativeReference<int>(Allocator.Persistent);
            Assert.That(reference.Value, Is.EqualTo(0));
            reference.Value = 42;
            var copy = reference;
            Assert.That(copy.Value, Is.EqualTo(42));
            var other = new NativeReference<int>(42, Allocator.Persistent);
            Assert.That(other == reference, Is.True); // Unity compares the values
            reference.Dispose();
            Assert.Throws<ObjectDisposedException>(() => { int unused = copy.Value; });
            Assert.Throws<ObjectDisposedException>(() => reference.Dispose());
            other.Dispose();
            default(NativeReference<int>).Dispose();
        }
    }
}
