using System;
using NUnit.Framework;
using RealtimeDestruction.Tests.Support;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;

namespace RealtimeDestruction.Tests.StandIns.Collections
{
    public class NativeArrayTests : LeakCheckedFixture
    {
        [Test]
        public void NewArrayIsClearedAndHasItsLength()
        {
            var array = new NativeArray<long>(1000, Allocator.Persistent);
            Assert.That(array.IsCreated, Is.True);
            Assert.That(array.Length, Is.EqualTo(1000));
            bool allZero = true;
            for (int i = 0; i < array.Length; i++)
                allZero &= array[i] == 0;
            Assert.That(allZero, Is.True);
            array.Dispose();
            Assert.That(array.IsCreated, Is.False);
        }

        [Test]
        public void UninitializedArrayCanBeWrittenAndRead()
        {
            var array = new NativeArray<int>(10, Allocator.Temp, NativeArrayOptions.UninitializedMemory);
            for (int i = 0; i < 10; i++)
                array[i] = i * i;
            Assert.That(array.ToArray(), Is.EqualTo(new[] { 0, 1, 4, 9, 16, 25, 36, 49, 64, 81 }));
            array.Dispose();
        }

        [Test]
        public void IndexOutOfRangeThrowsWithUnityMessage()
        {
            var array = new NativeArray<int>(5, Allocator.Persistent);
            try
            {
                var high = Assert.Throws<IndexOutOfRangeException>(() => { int unused = array[5]; });
                Assert.That(high.Message, Is.EqualTo("Index 5 is out of range of '5' Length."));
                Assert.Throws<IndexOutOfRangeException>(() => { int unused = array[-1]; });
                Assert.Throws<IndexOutOfRangeException>(() => array[5] = 1);
            }
            finally
            {
                array.Dispose();
            }
        }

        [Test]
        public void UseAfterDisposeThroughACopyThrowsObjectDisposed()
        {
            var array = new NativeArray<int>(4, Allocator.Persistent);
            var copy = array;
            copy[1] = 7;
            Assert.That(array[1], Is.EqualTo(7)); // copies share one buffer
            array.Dispose();
            Assert.That(copy.IsCreated, Is.True); // the copy still holds the stale pointer, as in Unity...
            Assert.Throws<ObjectDisposedException>(() => { int unused = copy[1]; }); // ...but every access fails
            Assert.Throws<ObjectDisposedException>(() => copy[0] = 1);
            Assert.Throws<ObjectDisposedException>(() => copy.ToArray());
        }

        [Test]
        public void DoubleDisposeThrows()
        {
            var array = new NativeArray<int>(4, Allocator.Persistent);
            var copy = array;
            array.Dispose();
            Assert.Throws<ObjectDisposedException>(() => array.Dispose());
            Assert.Throws<ObjectDisposedException>(() => copy.Dispose());
        }

        [Test]
        public void DisposingADefaultArrayIsANoOp()
        {
            var array = default(NativeArray<int>);
            Assert.That(array.IsCreated, Is.False);
            array.Dispose();
            Assert.That(array.Dispose(default).IsCompleted, Is.True);
        }

        [Test]
        public void InvalidAllocatorsAreRejected()
        {
            Assert.Throws<ArgumentException>(() => new NativeArray<int>(1, Allocator.None));
            Assert.Throws<ArgumentException>(() => new NativeArray<int>(1, Allocator.Invalid));
            Assert.Throws<ArgumentOutOfRangeException>(() => new NativeArray<int>(-1, Allocator.Temp));
        }

#pragma warning disable CS0649 // only the layout matters
        struct WithManagedField
        {
            public string Name;
        }
#pragma warning restore CS0649

        [Test]
        public void ManagedElementTypesAreRejected()
        {
            Assert.Throws<InvalidOperationException>(() => new NativeArray<WithManagedField>(1, Allocator.Temp));
        }

        [Test]
        public void CopyFromToAndConstructors()
        {
            var source = new[] { 3, 1, 4, 1, 5 };
            var a = new NativeArray<int>(source, Allocator.Persistent);
            var b = new NativeArray<int>(a, Allocator.Persistent);
            var c = new NativeArray<int>(5, Allocator.Persistent);
            c.CopyFrom(b);
            var managed = new int[5];
            c.CopyTo(managed);
            Assert.That(managed, Is.EqualTo(source));
            Assert.Throws<ArgumentException>(() => c.CopyFrom(new int[4]));
            NativeArray<int>.Copy(a, 1, c, 0, 3);
            Assert.That(c.ToArray(), Is.EqualTo(new[] { 1, 4, 1, 1, 5 }));
            Assert.Throws<ArgumentException>(() => NativeArray<int>.Copy(a, 3, c, 0, 3));
            a.Dispose();
            b.Dispose();
            c.Dispose();
        }

        [Test]
        public void SubArrayAndReinterpretShareTheBufferAndItsSafety()
        {
            var array = new NativeArray<int>(new[] { 10, 11, 12, 13 }, Allocator.Persistent);
            var sub = array.GetSubArray(1, 2);
            Assert.That(sub.Length, Is.EqualTo(2));
            Assert.That(sub[0], Is.EqualTo(11));
            sub[1] = 99;
            Assert.That(array[2], Is.EqualTo(99));
            Assert.Throws<IndexOutOfRangeException>(() => { int unused = sub[2]; });

            var asFloat = array.Reinterpret<float>();
            Assert.That(asFloat.Length, Is.EqualTo(4));
            var asLong = array.Reinterpret<long>(4);
            Assert.That(asLong.Length, Is.EqualTo(2));
            Assert.Throws<InvalidOperationException>(() => array.Reinterpret<long>());

            var readOnly = array.AsReadOnly();
            Assert.That(readOnly[3], Is.EqualTo(13));

            array.Dispose();
            Assert.Throws<ObjectDisposedException>(() => { int unused = sub[0]; });
            Assert.Throws<ObjectDisposedException>(() => { float unused = asFloat[0]; });
            Assert.Throws<ObjectDisposedException>(() => { int unused = readOnly[0]; });
        }

        [Test]
        public void EnumerationAndEquality()
        {
            var array = new NativeArray<int>(new[] { 1, 2, 3 }, Allocator.Persistent);
            int sum = 0;
            foreach (var value in array)
                sum += value;
            Assert.That(sum, Is.EqualTo(6));
            var copy = array;
            Assert.That(copy == array, Is.True);
            Assert.That(copy.Equals(array), Is.True);
            var other = new NativeArray<int>(3, Allocator.Persistent);
            Assert.That(other != array, Is.True);
            array.Dispose();
            other.Dispose();
        }

        [Test]
        public unsafe void WrappedExistingMemoryUsesTheGivenSafetyHandle()
        {
            int* data = stackalloc int[3];
            data[0] = 5;
            var view = NativeArrayUnsafeUtility.ConvertExistingDataToNativeArray<int>(data, 3, Allocator.None);
            var safety = AtomicSafetyHandle.Create();
            NativeArrayUnsafeUtility.SetAtomicSafetyHandle(ref view, safety);
            Assert.That(view[0], Is.EqualTo(5));
            Assert.That(view.GetUnsafeReadOnlyPtr() == data, Is.True);
            AtomicSafetyHandle.Release(safety);
            Assert.Throws<ObjectDisposedException>(() => { int unused = view[0]; });
            view.Dispose(); // Allocator.None: nothing to free, no throw (as in Unity)
        }
    }
}
