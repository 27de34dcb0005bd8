// KeySorter: the radix sort of the cap and planar-region keys gives the same ascending order as a comparison sort.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    public class KeySorterTests
    {
        [TestCase(0, 1)]
        [TestCase(5, 2)]
        [TestCase(48, 3)]
        [TestCase(49, 4)]
        [TestCase(1000, 5)]
        [TestCase(20000, 6)]
        public void Sort_GivesTheComparisonSortsOrder(int count, int seed)
        {
            var random = new Random(seed);
            var keys = new NativeList<ulong>(count, Allocator.Temp);
            var temp = new NativeList<ulong>(16, Allocator.Temp);
            var counts = new NativeList<int>(16, Allocator.Temp);
            try
            {
                var expected = new ulong[count];
                for (int i = 0; i < count; i++)
                {
                    // Edge-key shaped (two vertex numbers and a direction bit) with repeats, and now and then a key
                    // spanning all eight bytes.
                    ulong key = random.Next(8) == 0
                        ? ((ulong)(uint)random.Next() << 33) ^ (ulong)(uint)random.Next() ^ ((ulong)(uint)random.Next() << 13)
                        : ((ulong)(uint)random.Next(300) << 32) | ((ulong)(uint)random.Next(300) << 1) | (ulong)(uint)random.Next(2);
                    keys.Add(key);
                    expected[i] = key;
                }
                Array.Sort(expected);
                KeySorter.Sort(keys, temp, counts);
                Assert.That(keys.Length, Is.EqualTo(count));
                for (int i = 0; i < count; i++)
                    Assert.That(keys[i], Is.EqualTo(expected[i]), "key " + i);
            }
            finally
            {
                keys.Dispose();
                temp.Dispose();
                counts.Dispose();
            }
        }

        [Test]
        public void Sort_OfKeysThatShareEveryByteButOne_KeepsThemAll()
        {
            var keys = new NativeList<ulong>(100, Allocator.Temp);
            var temp = new NativeList<ulong>(16, Allocator.Temp);
            var counts = new NativeList<int>(16, Allocator.Temp);
            try
            {
                for (int i = 99; i >= 0; i--)
                    keys.Add(0x1234_5678_0000_0000ul | (ulong)(i % 50) << 8);
                KeySorter.Sort(keys, temp, counts);
                for (int i = 0; i < 100; i++)
                    Assert.That(keys[i], Is.EqualTo(0x1234_5678_0000_0000ul | (ulong)(i / 2) << 8), "key " + i);
            }
            finally
            {
                keys.Dispose();
                temp.Dispose();
                counts.Dispose();
            }
        }
    }
}
