// Hash set of exact float3 positions, each given a dense id in order of insertion.
using System;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Gives every distinct position a dense id (0, 1, 2, ... in order of first insertion). Positions are
    /// equal when their components compare equal (so -0 equals +0); NaN is not supported. Used to weld cut
    /// points across UV seams, where two vertices share a position but not an index.
    /// <see cref="Reset"/> keeps the memory, so a reused instance allocates nothing after warm-up.
    /// </summary>
    internal unsafe struct PositionMap : IDisposable
    {
        NativeList<int> m_Buckets;
        NativeList<float3> m_Points;
        int m_Mask;

        public PositionMap(int expectedCount, AllocatorManager.AllocatorHandle allocator)
        {
            m_Buckets = new NativeList<int>(16, allocator);
            m_Points = new NativeList<float3>(math.max(1, expectedCount), allocator);
            m_Mask = 0;
            Reset(expectedCount);
        }

        public bool IsCreated => m_Buckets.IsCreated;
        public int Count => m_Points.Length;

        /// <summary>The position with id <paramref name="id"/>.</summary>
        public float3 this[int id] => m_Points[id];

        /// <summary>Empties the set, sized for <paramref name="expectedCount"/> positions without growing.</summary>
        public void Reset(int expectedCount)
        {
            int capacity = ExactPositionTable.Capacity(expectedCount);
            if (m_Buckets.Length != capacity)
                m_Buckets.ResizeUninitialized(capacity);
            UnsafeUtility.MemSet(m_Buckets.GetUnsafePtr(), 0xFF, (long)capacity * sizeof(int));
            m_Points.Clear();
            m_Mask = capacity - 1;
        }

        /// <summary>The id of <paramref name="p"/>, or -1 when it was never added.</summary>
        public int Find(float3 p)
        {
            return ExactPositionTable.Find(m_Buckets.GetUnsafePtr(), m_Mask, m_Points.GetUnsafePtr(), p, out _);
        }

        /// <summary>The id of <paramref name="p"/>, adding it when new.</summary>
        public int GetOrAdd(float3 p)
        {
            if ((m_Points.Length + 1) * 2 > m_Mask + 1)
                Grow();
            int* buckets = m_Buckets.GetUnsafePtr();
            int id = ExactPositionTable.Find(buckets, m_Mask, m_Points.GetUnsafePtr(), p, out int slot);
            if (id >= 0)
                return id;
            id = m_Points.Length;
            m_Points.Add(p);
            buckets[slot] = id;
            return id;
        }

        void Grow()
        {
            int capacity = (m_Mask + 1) * 2;
            m_Buckets.ResizeUninitialized(capacity);
            int* buckets = m_Buckets.GetUnsafePtr();
            UnsafeUtility.MemSet(buckets, 0xFF, (long)capacity * sizeof(int));
            m_Mask = capacity - 1;
            float3* points = m_Points.GetUnsafePtr();
            for (int id = 0; id < m_Points.Length; id++)
            {
                int slot = (int)(ExactPositionTable.Hash(points[id]) & (uint)m_Mask);
                // More points than slots (a broken caller) fails the checks instead of probing forever.
                int probesLeft = capacity;
                while (buckets[slot] >= 0)
                {
                    KernelChecks.Step(ref probesLeft);
                    slot = (slot + 1) & m_Mask;
                }
                buckets[slot] = id;
            }
        }

        public void Dispose()
        {
            if (m_Buckets.IsCreated) m_Buckets.Dispose();
            if (m_Points.IsCreated) m_Points.Dispose();
        }
    }
}
