// Open-addressing hash map from a 64-bit key (usually an ordered pair of ints) to an int.
using System;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// A linear-probing hash map from <c>ulong</c> keys to <c>int</c> values, built for the cut kernel's
    /// per-cut tables: <see cref="Reset"/> empties it in O(capacity) and keeps its memory, so a scratch
    /// instance reused across cuts allocates nothing after warm-up. It grows when half full.
    /// Single-threaded; the key <c>ulong.MaxValue</c> is reserved.
    /// </summary>
    internal unsafe struct EdgeMap : IDisposable
    {
        const ulong k_Empty = ulong.MaxValue;

        NativeList<ulong> m_Keys;
        NativeList<int> m_Values;
        // Where Grow keeps the old table while it rehashes: kept, so growing allocates nothing once warm.
        NativeList<ulong> m_SpareKeys;
        NativeList<int> m_SpareValues;
        int m_Mask;
        int m_Count;

        public EdgeMap(int expectedCount, AllocatorManager.AllocatorHandle allocator)
        {
            m_Keys = new NativeList<ulong>(16, allocator);
            m_Values = new NativeList<int>(16, allocator);
            m_SpareKeys = new NativeList<ulong>(16, allocator);
            m_SpareValues = new NativeList<int>(16, allocator);
            m_Mask = 0;
            m_Count = 0;
            Reset(expectedCount);
        }

        public bool IsCreated => m_Keys.IsCreated;
        public int Count => m_Count;

        /// <summary>The key of the unordered pair {a, b}: the smaller value in the high half.</summary>
        public static ulong PairKey(int a, int b)
        {
            uint lo = (uint)math.min(a, b);
            uint hi = (uint)math.max(a, b);
            return ((ulong)lo << 32) | hi;
        }

        /// <summary>Empties the map, sized for <paramref name="expectedCount"/> entries without growing.</summary>
        public void Reset(int expectedCount)
        {
            int capacity = math.ceilpow2(math.max(16, expectedCount * 2));
            if (m_Keys.Length != capacity)
            {
                m_Keys.ResizeUninitialized(capacity);
                m_Values.ResizeUninitialized(capacity);
            }
            UnsafeUtility.MemSet(m_Keys.GetUnsafePtr(), 0xFF, (long)capacity * sizeof(ulong));
            m_Mask = capacity - 1;
            m_Count = 0;
        }

        static int Slot(ulong key, int mask)
        {
            ulong h = key * 0x9E3779B97F4A7C15UL;
            return (int)(h >> 32) & mask;
        }

        public bool TryGetValue(ulong key, out int value)
        {
            ulong* keys = m_Keys.GetUnsafePtr();
            int slot = Slot(key, m_Mask);
            while (true)
            {
                ulong k = keys[slot];
                if (k == key)
                {
                    value = m_Values.GetUnsafePtr()[slot];
                    return true;
                }
                if (k == k_Empty)
                {
                    value = 0;
                    return false;
                }
                slot = (slot + 1) & m_Mask;
            }
        }

        /// <summary>The value stored for <paramref name="key"/>, in place (valid until the next insertion, Reset or
        /// Dispose), or null when it is absent: one probe to read and update it.</summary>
        public int* ValueOf(ulong key)
        {
            ulong* keys = m_Keys.GetUnsafePtr();
            int slot = Slot(key, m_Mask);
            while (true)
            {
                ulong k = keys[slot];
                if (k == key)
                    return m_Values.GetUnsafePtr() + slot;
                if (k == k_Empty)
                    return null;
                slot = (slot + 1) & m_Mask;
            }
        }

        public bool ContainsKey(ulong key) => TryGetValue(key, out _);

        /// <summary>Returns the value stored under <paramref name="key"/>, first storing
        /// <paramref name="valueIfAbsent"/> when the key is new (<paramref name="added"/> then is true).</summary>
        public int GetOrAdd(ulong key, int valueIfAbsent, out bool added)
        {
            int* slot = FindOrInsert(key, valueIfAbsent, out added);
            return *slot;
        }

        /// <summary>Stores <paramref name="value"/> under <paramref name="key"/>, replacing any value there.</summary>
        public void Set(ulong key, int value)
        {
            int* slot = FindOrInsert(key, value, out _);
            *slot = value;
        }

        /// <summary>Adds <paramref name="delta"/> to the value under <paramref name="key"/> (0 when new) and
        /// returns the sum.</summary>
        public int AddTo(ulong key, int delta)
        {
            int* slot = FindOrInsert(key, 0, out _);
            *slot += delta;
            return *slot;
        }

        int* FindOrInsert(ulong key, int valueIfAbsent, out bool added)
        {
            if ((m_Count + 1) * 2 > m_Mask + 1)
                Grow();
            ulong* keys = m_Keys.GetUnsafePtr();
            int* values = m_Values.GetUnsafePtr();
            int slot = Slot(key, m_Mask);
            while (true)
            {
                ulong k = keys[slot];
                if (k == key)
                {
                    added = false;
                    return values + slot;
                }
                if (k == k_Empty)
                {
                    keys[slot] = key;
                    values[slot] = valueIfAbsent;
                    m_Count++;
                    added = true;
                    return values + slot;
                }
                slot = (slot + 1) & m_Mask;
            }
        }

        void Grow()
        {
            int oldCapacity = m_Mask + 1;
            m_SpareKeys.ResizeUninitialized(oldCapacity);
            m_SpareValues.ResizeUninitialized(oldCapacity);
            ulong* oldKeys = m_SpareKeys.GetUnsafePtr();
            int* oldValues = m_SpareValues.GetUnsafePtr();
            UnsafeUtility.MemCpy(oldKeys, m_Keys.GetUnsafePtr(), (long)oldCapacity * sizeof(ulong));
            UnsafeUtility.MemCpy(oldValues, m_Values.GetUnsafePtr(), (long)oldCapacity * sizeof(int));
            Reset(oldCapacity * 2);
            ulong* keys = m_Keys.GetUnsafePtr();
            int* values = m_Values.GetUnsafePtr();
            for (int i = 0; i < oldCapacity; i++)
            {
                ulong key = oldKeys[i];
                if (key == k_Empty)
                    continue;
                int slot = Slot(key, m_Mask);
                while (keys[slot] != k_Empty)
                    slot = (slot + 1) & m_Mask;
                keys[slot] = key;
                values[slot] = oldValues[i];
                m_Count++;
            }
        }

        public void Dispose()
        {
            if (m_Keys.IsCreated) m_Keys.Dispose();
            if (m_Values.IsCreated) m_Values.Dispose();
            if (m_SpareKeys.IsCreated) m_SpareKeys.Dispose();
            if (m_SpareValues.IsCreated) m_SpareValues.Dispose();
        }
    }
}
