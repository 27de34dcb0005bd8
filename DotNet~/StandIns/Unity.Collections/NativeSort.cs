// Mirrors: needle-mirror/com.unity.collections 2.6.6 Unity.Collections/NativeSort.cs
// (NativeSortExtension.Sort for NativeArray<T> and NativeList<T>, default and custom comparer; the comparer sanity
// check of the NativeArray overload). The sort itself is an introsort written for the stand-in (not stable, as in
// Unity): insertion sort below 16 elements, median-of-three quicksort, heapsort past the depth limit.
using System;
using System.Collections.Generic;
using System.Diagnostics;
using Unity.Collections.LowLevel.Unsafe;

namespace Unity.Collections
{
    /// <summary>Sorting extension methods for native containers.</summary>
    public static class NativeSortExtension
    {
        internal struct DefaultComparer<T> : IComparer<T> where T : IComparable<T>
        {
            public int Compare(T x, T y) => x.CompareTo(y);
        }

        public unsafe static void Sort<T>(this NativeArray<T> array)
            where T : unmanaged, IComparable<T>
        {
            IntroSort((T*)array.GetUnsafePtr(), array.Length, new DefaultComparer<T>());
        }

        public unsafe static void Sort<T, U>(this NativeArray<T> array, U comp)
            where T : unmanaged
            where U : IComparer<T>
        {
            var ptr = (T*)array.GetUnsafePtr();
            var len = array.Length;
            CheckComparer(ptr, len, comp);
            IntroSort(ptr, len, comp);
        }

        public unsafe static void Sort<T>(this NativeList<T> list)
            where T : unmanaged, IComparable<T>
        {
            list.Sort(new DefaultComparer<T>());
        }

        public unsafe static void Sort<T, U>(this NativeList<T> list, U comp)
            where T : unmanaged
            where U : IComparer<T>
        {
            IntroSort(list.GetUnsafePtr(), list.Length, comp);
        }

        const int k_IntrosortSizeThreshold = 16;

        unsafe static void IntroSort<T, U>(T* array, int length, U comp) where T : unmanaged where U : IComparer<T>
        {
            if (length < 2)
                return;
            int depthLimit = 2 * (31 - LeadingZeroCount((uint)length));
            IntroSortRange(array, 0, length - 1, depthLimit, comp);
        }

        static int LeadingZeroCount(uint x)
        {
            int n = 0;
            if (x == 0)
                return 32;
            while ((x & 0x80000000u) == 0)
            {
                n++;
                x <<= 1;
            }
            return n;
        }

        unsafe static void IntroSortRange<T, U>(T* a, int lo, int hi, int depthLimit, U comp) where T : unmanaged where U : IComparer<T>
        {
            while (hi > lo)
            {
                int size = hi - lo + 1;
                if (size <= k_IntrosortSizeThreshold)
                {
                    InsertionSort(a, lo, hi, comp);
                    return;
                }
                if (depthLimit == 0)
                {
                    HeapSort(a, lo, hi, comp);
                    return;
                }
                depthLimit--;
                int p = Partition(a, lo, hi, comp);
                // Recurse into the smaller side, loop on the larger one (bounded stack depth).
                if (p - lo < hi - p)
                {
                    IntroSortRange(a, lo, p - 1, depthLimit, comp);
                    lo = p + 1;
                }
                else
                {
                    IntroSortRange(a, p + 1, hi, depthLimit, comp);
                    hi = p - 1;
                }
            }
        }

        unsafe static int Partition<T, U>(T* a, int lo, int hi, U comp) where T : unmanaged where U : IComparer<T>
        {
            int mid = lo + ((hi - lo) >> 1);
            if (comp.Compare(a[mid], a[lo]) < 0) Swap(a, mid, lo);
            if (comp.Compare(a[hi], a[lo]) < 0) Swap(a, hi, lo);
            if (comp.Compare(a[hi], a[mid]) < 0) Swap(a, hi, mid);
            // Median now at mid: park it at hi - 1 and partition [lo + 1, hi - 2].
            Swap(a, mid, hi - 1);
            T pivot = a[hi - 1];
            int left = lo;
            int right = hi - 1;
            while (true)
            {
                while (comp.Compare(a[++left], pivot) < 0)
                {
                }
                while (comp.Compare(pivot, a[--right]) < 0)
                {
                }
                if (left >= right)
                    break;
                Swap(a, left, right);
            }
            Swap(a, left, hi - 1);
            return left;
        }

        unsafe static void InsertionSort<T, U>(T* a, int lo, int hi, U comp) where T : unmanaged where U : IComparer<T>
        {
            for (int i = lo + 1; i <= hi; i++)
            {
                T value = a[i];
                int j = i - 1;
                while (j >= lo && comp.Compare(value, a[j]) < 0)
                {
                    a[j + 1] = a[j];
                    j--;
                }
                a[j + 1] = value;
            }
        }

        unsafe static void HeapSort<T, U>(T* a, int lo, int hi, U comp) where T : unmanaged where U : IComparer<T>
        {
            int n = hi - lo + 1;
            for (int i = n / 2; i >= 1; i--)
                SiftDown(a, i, n, lo, comp);
            for (int i = n; i > 1; i--)
            {
                Swap(a, lo, lo + i - 1);
                SiftDown(a, 1, i - 1, lo, comp);
            }
        }

        unsafe static void SiftDown<T, U>(T* a, int i, int n, int lo, U comp) where T : unmanaged where U : IComparer<T>
        {
            T d = a[lo + i - 1];
            while (i <= n / 2)
            {
                int child = 2 * i;
                if (child < n && comp.Compare(a[lo + child - 1], a[lo + child]) < 0)
                    child++;
                if (!(comp.Compare(d, a[lo + child - 1]) < 0))
                    break;
                a[lo + i - 1] = a[lo + child - 1];
                i = child;
            }
            a[lo + i - 1] = d;
        }

        unsafe static void Swap<T>(T* a, int i, int j) where T : unmanaged
        {
            T t = a[i];
            a[i] = a[j];
            a[j] = t;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        unsafe static void CheckComparer<T, U>(T* array, int length, U comp)
            where T : unmanaged
            where U : IComparer<T>
        {
            if (length <= 0)
                return;
            T a = array[0];
            if (comp.Compare(a, a) != 0)
                throw new InvalidOperationException("Comparison function is incorrect. Compare(a, a) must return 0/equal.");

            for (int i = 1, len = Math.Min(length, 8); i < len; ++i)
            {
                T b = array[i];
                int ab = comp.Compare(a, b);
                int ba = comp.Compare(b, a);
                if (ab == 0 && ba == 0)
                    continue;
                if (ab == 0)
                    throw new InvalidOperationException("Comparison function is incorrect. Compare(a, b) of two different values should not return 0/equal.");
                if (ba == 0)
                    throw new InvalidOperationException("Comparison function is incorrect. Compare(b, a) of two different values should not return 0/equal.");
                if (ab == ba)
                    throw new InvalidOperationException("Comparison function is incorrect. Compare(a, b) when a and b are different values should not return the same value as Compare(b, a).");
                break;
            }
        }
    }
}
