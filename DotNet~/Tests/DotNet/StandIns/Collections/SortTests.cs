using System;
using System.Collections.Generic;
using NUnit.Framework;
using RealtimeDestruction.Tests.Support;
using Unity.Collections;

namespace RealtimeDestruction.Tests.StandIns.Collections
{
    public class SortTests : LeakCheckedFixture
    {
        struct Descending : IComparer<int>
        {
            public int Compare(int x, int y) => y.CompareTo(x);
        }

        struct AlwaysLess : IComparer<int>
        {
            public int Compare(int x, int y) => -1;
        }

        static int[] Input(string shape, int n)
        {
            var random = new System.Random(12345);
            var values = new int[n];
            for (int i = 0; i < n; i++)
            {
                switch (shape)
                {
                    case "random": values[i] = random.Next(); break;
                    case "duplicates": values[i] = random.Next(5); break;
                    case "sorted": values[i] = i; break;
                    case "reversed": values[i] = n - i; break;
                    default: values[i] = (i % 2 == 0) ? i : n - i; break; // organ pipe-ish
                }
            }
            return values;
        }

        [TestCase("random", 0)]
        [TestCase("random", 1)]
        [TestCase("random", 15)]
        [TestCase("random", 17)]
        [TestCase("random", 10000)]
        [TestCase("duplicates", 5000)]
        [TestCase("sorted", 5000)]
        [TestCase("reversed", 5000)]
        [TestCase("zigzag", 5000)]
        public void ArraySortMatchesArraySort(string shape, int n)
        {
            var values = Input(shape, n);
            var array = new NativeArray<int>(values, Allocator.Persistent);
            array.Sort();
            Array.Sort(values);
            Assert.That(array.ToArray(), Is.EqualTo(values));
            array.Dispose();
        }

        [Test]
        public void ArraySortWithComparer()
        {
            var values = Input("random", 1000);
            var array = new NativeArray<int>(values, Allocator.Persistent);
            array.Sort(new Descending());
            Array.Sort(values);
            Array.Reverse(values);
            Assert.That(array.ToArray(), Is.EqualTo(values));
            array.Dispose();
        }

        [Test]
        public void InconsistentComparerIsRejected()
        {
            var array = new NativeArray<int>(new[] { 3, 1, 2 }, Allocator.Persistent);
            try
            {
                Assert.Throws<InvalidOperationException>(() => array.Sort(new AlwaysLess()));
            }
            finally
            {
                array.Dispose();
            }
        }

        [Test]
        public void ListSortDefaultAndComparer()
        {
            var values = Input("duplicates", 777);
            var list = new NativeList<int>(Allocator.Persistent);
            foreach (var v in values)
                list.Add(v);
            list.Sort();
            Array.Sort(values);
            Assert.That(list.AsArray().ToArray(), Is.EqualTo(values));
            list.Sort(new Descending());
            Array.Reverse(values);
            Assert.That(list.AsArray().ToArray(), Is.EqualTo(values));
            list.Dispose();
        }

        [Test]
        public void SortOfDisposedArrayThrows()
        {
            var array = new NativeArray<int>(4, Allocator.Persistent);
            var copy = array;
            array.Dispose();
            Assert.Throws<ObjectDisposedException>(() => copy.Sort());
        }
    }
}
