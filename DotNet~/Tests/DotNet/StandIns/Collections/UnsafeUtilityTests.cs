using System;
using NUnit.Framework;
using RealtimeDestruction.Tests.Support;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;

namespace RealtimeDestruction.Tests.StandIns.Collections
{
    public unsafe class UnsafeUtilityTests : LeakCheckedFixture
    {
#pragma warning disable CS0649 // only the layout matters
        struct Mixed
        {
            public byte A;
            public double B;
        }
#pragma warning restore CS0649

        [Test]
        public void SizeAndAlignment()
        {
            Assert.That(UnsafeUtility.SizeOf<int>(), Is.EqualTo(4));
            Assert.That(UnsafeUtility.SizeOf<Mixed>(), Is.EqualTo(16));
            Assert.That(UnsafeUtility.AlignOf<Mixed>(), Is.EqualTo(8));
            Assert.That(UnsafeUtility.AlignOf<byte>(), Is.EqualTo(1));
        }

        [Test]
        public void MallocHonoursAlignment()
        {
            void* p = UnsafeUtility.Malloc(10, 64, Allocator.Persistent);
            Assert.That(((long)p) % 64, Is.EqualTo(0L));
            UnsafeUtility.Free(p, Allocator.Persistent);
        }

        [Test]
        public void MemoryOperations()
        {
            byte* a = (byte*)UnsafeUtility.Malloc(16, 4, Allocator.Temp);
            byte* b = (byte*)UnsafeUtility.Malloc(16, 4, Allocator.Temp);
            UnsafeUtility.MemSet(a, 7, 16);
            UnsafeUtility.MemClear(b, 16);
            Assert.That(UnsafeUtility.MemCmp(a, b, 16), Is.GreaterThan(0));
            UnsafeUtility.MemCpy(b, a, 16);
            Assert.That(UnsafeUtility.MemCmp(a, b, 16), Is.EqualTo(0));
            Assert.That(b[15], Is.EqualTo((byte)7));

            UnsafeUtility.WriteArrayElement(a, 2, 0x01020304);
            Assert.That(UnsafeUtility.ReadArrayElement<int>(a, 2), Is.EqualTo(0x01020304));
            ref int r = ref UnsafeUtility.AsRef<int>(a + 8);
            Assert.That(r, Is.EqualTo(0x01020304));
            int local = 3;
            Assert.That(*(int*)UnsafeUtility.AddressOf(ref local), Is.EqualTo(3));

            UnsafeUtility.Free(a, Allocator.Temp);
            UnsafeUtility.Free(b, Allocator.Temp);
        }

        [Test]
        public void FreeErrorsAreDetected()
        {
            void* p = UnsafeUtility.Malloc(8, 8, Allocator.Persistent);
            Assert.Throws<ArgumentException>(() => UnsafeUtility.Free(p, Allocator.TempJob));
            UnsafeUtility.Free(p, Allocator.Persistent);
            Assert.Throws<InvalidOperationException>(() => UnsafeUtility.Free(p, Allocator.Persistent));
            Assert.Throws<ArgumentException>(() => UnsafeUtility.Malloc(8, 3, Allocator.Persistent));
            Assert.Throws<ArgumentException>(() => UnsafeUtility.Malloc(8, 8, Allocator.None));
        }
    }
}
