// Sorts 64-bit keys by LSD radix sort, byte by byte, skipping the bytes every key shares.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Ascending sort of a list of <c>ulong</c> keys, the same order as <c>NativeList.Sort</c> (equal keys are
    /// equal values, so stability does not matter), in linear time: one counting pass gives the histograms of all
    /// eight bytes, and only the bytes on which keys differ take a scatter pass. The edge and z-order keys of the
    /// cap and planar-region code differ in few bytes (vertex numbers well under 2^24). Short lists take an
    /// insertion sort.
    /// </summary>
    internal static unsafe class KeySorter
    {
        const int k_InsertionLimit = 48;

        /// <summary>Sorts <paramref name="keys"/>, using <paramref name="temp"/> (resized as needed) as the scatter
        /// buffer and <paramref name="counts"/> (resized to 8 x 256) for the histograms.</summary>
        public static void Sort(NativeList<ulong> keys, NativeList<ulong> temp, NativeList<int> counts)
        {
            int n = keys.Length;
            ulong* a = keys.GetUnsafePtr();
            if (n <= k_InsertionLimit)
            {
                InsertionSort(a, n);
                return;
            }
            counts.ResizeUninitialized(8 * 256);
            int* histogram = counts.GetUnsafePtr();
            UnsafeUtility.MemClear(histogram, 8 * 256 * sizeof(int));
            for (int i = 0; i < n; i++)
            {
                ulong k = a[i];
                for (int b = 0; b < 8; b++)
                    histogram[256 * b + (int)((k >> (8 * b)) & 0xFF)]++;
            }
            temp.ResizeUninitialized(n);
            ulong* from = a, to = temp.GetUnsafePtr();
            for (int b = 0; b < 8; b++)
            {
                int* count = histogram + 256 * b;
                // Every key has the same byte here: nothing to move.
                if (count[(int)((a[0] >> (8 * b)) & 0xFF)] == n)
                    continue;
                int sum = 0;
                for (int d = 0; d < 256; d++)
                {
                    int c = count[d];
                    count[d] = sum;
                    sum += c;
                }
                int shift = 8 * b;
                for (int i = 0; i < n; i++)
                {
                    ulong k = from[i];
                    to[count[(int)((k >> shift) & 0xFF)]++] = k;
                }
                ulong* swap = from;
                from = to;
                to = swap;
            }
            if (from != a)
                UnsafeUtility.MemCpy(a, from, (long)n * sizeof(ulong));
        }

        static void InsertionSort(ulong* a, int n)
        {
            for (int i = 1; i < n; i++)
            {
                ulong v = a[i];
                int j = i - 1;
                while (j >= 0 && a[j] > v)
                {
                    a[j + 1] = a[j];
                    j--;
                }
                a[j + 1] = v;
            }
        }
    }
}
