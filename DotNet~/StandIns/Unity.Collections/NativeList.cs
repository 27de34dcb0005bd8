// Mirrors: needle-mirror/com.unity.collections 2.6.6 Unity.Collections/NativeList.cs (NativeList<T>,
// NativeList<T>.ParallelWriter, NativeListUnsafeUtility) and, for the storage and growth policy, UnsafeList.cs
// (the list header lives in unmanaged memory, so every copy of a NativeList sees the same Length and buffer;
// capacity grows to the next power of two, at least one cache line).
// Safety: copies share one AtomicSafetyHandle; Dispose invalidates all of them (ObjectDisposedException), and any
// length/capacity change invalidates arrays previously returned by AsArray() (secondary version), as in Unity.
// Deviations: the INativeList<T>/IIndexable<T> interfaces and the UnsafeList<T> type are not exposed
// (ParallelWriter.ListData is therefore internal); IsEmpty checks the safety handle (Unity reads the header
// unchecked); a negative Length/Resize throws ArgumentOutOfRangeException.
using System;
using System.Collections;
using System.Collections.Generic;
using System.Diagnostics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Threading;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;

namespace Unity.Collections
{
    /// <summary>Header of a NativeList, shared by all copies (stand-in for UnsafeList&lt;T&gt;).</summary>
    [StructLayout(LayoutKind.Sequential)]
    internal unsafe struct NativeListData<T> where T : unmanaged
    {
        internal T* Ptr;
        internal int m_length;
        internal int m_capacity;
        internal AllocatorManager.AllocatorHandle Allocator;

        internal static NativeListData<T>* Create(int initialCapacity, AllocatorManager.AllocatorHandle allocator)
        {
            var data = (NativeListData<T>*)UnsafeUtility.Malloc(sizeof(NativeListData<T>), UnsafeUtility.AlignOf<NativeListData<T>>(), allocator.ToAllocator);
            *data = default;
            data->Allocator = allocator;
            data->SetCapacity(Math.Max(initialCapacity, 1));
            return data;
        }

        internal static void Destroy(NativeListData<T>* data)
        {
            var allocator = data->Allocator.ToAllocator;
            if (data->Ptr != null)
                UnsafeUtility.Free(data->Ptr, allocator);
            UnsafeUtility.Free(data, allocator);
        }

        internal void Resize(int length, NativeArrayOptions options)
        {
            if (length < 0)
                throw new ArgumentOutOfRangeException(nameof(length), $"Length {length} must be positive.");
            long oldLength = m_length;
            if (length > m_capacity)
                SetCapacity(length);
            m_length = length;
            if (options == NativeArrayOptions.ClearMemory && oldLength < length)
                UnsafeUtility.MemClear((byte*)Ptr + oldLength * sizeof(T), (length - oldLength) * sizeof(T));
        }

        internal void SetCapacity(int capacity)
        {
            CollectionHelper.CheckCapacityInRange(capacity, m_length);
            int newCapacity = Math.Max(capacity, CollectionHelper.CacheLineSize / sizeof(T));
            newCapacity = (int)Math.Min(int.MaxValue, CollectionHelper.CeilPow2(newCapacity));
            if (newCapacity == m_capacity)
                return;
            ResizeExact(newCapacity);
        }

        void ResizeExact(int newCapacity)
        {
            newCapacity = Math.Max(0, newCapacity);
            T* newPointer = null;
            if (newCapacity > 0)
            {
                newPointer = (T*)UnsafeUtility.Malloc((long)newCapacity * sizeof(T), UnsafeUtility.AlignOf<T>(), Allocator.ToAllocator);
                if (Ptr != null && m_capacity > 0)
                    UnsafeUtility.MemCpy(newPointer, Ptr, (long)Math.Min(newCapacity, m_capacity) * sizeof(T));
            }
            if (Ptr != null)
                UnsafeUtility.Free(Ptr, Allocator.ToAllocator);
            Ptr = newPointer;
            m_capacity = newCapacity;
            m_length = Math.Min(m_length, newCapacity);
        }

        internal void Add(in T value)
        {
            int idx = m_length;
            if (m_length < m_capacity)
            {
                Ptr[idx] = value;
                m_length++;
                return;
            }
            Resize(idx + 1, NativeArrayOptions.UninitializedMemory);
            Ptr[idx] = value;
        }

        internal void AddRange(void* ptr, int count)
        {
            int idx = m_length;
            if (m_length > m_capacity - count)
                Resize(m_length + count, NativeArrayOptions.UninitializedMemory);
            else
                m_length += count;
            UnsafeUtility.MemCpy((byte*)Ptr + (long)idx * sizeof(T), ptr, (long)count * sizeof(T));
        }
    }

    /// <summary>An unmanaged, resizable list.</summary>
    [StructLayout(LayoutKind.Sequential)]
    [DebuggerDisplay("Length = {m_ListData == null ? default : m_ListData->m_length}, Capacity = {m_ListData == null ? default : m_ListData->m_capacity}")]
    public unsafe struct NativeList<T>
        : INativeDisposable
        , IEnumerable<T> // Used by collection initializers.
        where T : unmanaged
    {
        internal AtomicSafetyHandle m_Safety;
        static int s_staticSafetyId;

        [NativeDisableUnsafePtrRestriction]
        internal NativeListData<T>* m_ListData;

        public NativeList(AllocatorManager.AllocatorHandle allocator)
            : this(1, allocator)
        {
        }

        public NativeList(int initialCapacity, AllocatorManager.AllocatorHandle allocator)
        {
            this = default;
            CollectionHelper.CheckAllocator(allocator);
            CollectionHelper.CheckNotCustom(allocator);
            CheckInitialCapacity(initialCapacity);

            m_Safety = AtomicSafetyHandle.Create();
            if (s_staticSafetyId == 0)
                s_staticSafetyId = AtomicSafetyHandle.NewStaticSafetyId<NativeList<T>>();
            AtomicSafetyHandle.SetStaticSafetyId(ref m_Safety, s_staticSafetyId);

            m_ListData = NativeListData<T>.Create(initialCapacity, allocator);
        }

        public T this[int index]
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get
            {
                AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
                CollectionHelper.CheckIndexInRange(index, m_ListData->m_length);
                return m_ListData->Ptr[index];
            }

            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            set
            {
                AtomicSafetyHandle.CheckWriteAndThrow(m_Safety);
                CollectionHelper.CheckIndexInRange(index, m_ListData->m_length);
                m_ListData->Ptr[index] = value;
            }
        }

        public ref T ElementAt(int index)
        {
            AtomicSafetyHandle.CheckWriteAndThrow(m_Safety);
            CollectionHelper.CheckIndexInRange(index, m_ListData->m_length);
            return ref m_ListData->Ptr[index];
        }

        public int Length
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            readonly get
            {
                AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
                return m_ListData->m_length;
            }

            set
            {
                AtomicSafetyHandle.CheckWriteAndBumpSecondaryVersion(m_Safety);
                m_ListData->Resize(value, NativeArrayOptions.ClearMemory);
            }
        }

        public int Capacity
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            readonly get
            {
                AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
                return m_ListData->m_capacity;
            }

            set
            {
                AtomicSafetyHandle.CheckWriteAndBumpSecondaryVersion(m_Safety);
                m_ListData->SetCapacity(value);
            }
        }

        public void AddNoResize(T value)
        {
            AtomicSafetyHandle.CheckWriteAndThrow(m_Safety);
            CheckNoResizeHasEnoughCapacity(1);
            m_ListData->Ptr[m_ListData->m_length] = value;
            m_ListData->m_length += 1;
        }

        public void Add(in T value)
        {
            AtomicSafetyHandle.CheckWriteAndBumpSecondaryVersion(m_Safety);
            m_ListData->Add(in value);
        }

        public void AddRange(NativeArray<T> array)
        {
            AddRange(array.GetUnsafeReadOnlyPtr(), array.Length);
        }

        public void AddRange(void* ptr, int count)
        {
            AtomicSafetyHandle.CheckWriteAndBumpSecondaryVersion(m_Safety);
            CheckArgPositive(count);
            m_ListData->AddRange(ptr, count);
        }

        public void RemoveAtSwapBack(int index)
        {
            AtomicSafetyHandle.CheckWriteAndBumpSecondaryVersion(m_Safety);
            CollectionHelper.CheckIndexInRange(index, m_ListData->m_length);
            int copyFrom = m_ListData->m_length - 1;
            m_ListData->Ptr[index] = m_ListData->Ptr[copyFrom];
            m_ListData->m_length -= 1;
        }

        public readonly bool IsEmpty
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get
            {
                if (m_ListData == null)
                    return true;
                AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
                return m_ListData->m_length == 0;
            }
        }

        public readonly bool IsCreated
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get => m_ListData != null;
        }

        public void Dispose()
        {
            if (!AtomicSafetyHandle.IsDefaultValue(m_Safety))
                AtomicSafetyHandle.CheckExistsAndThrow(m_Safety);

            if (!IsCreated)
                return;

            AtomicSafetyHandle.CheckDeallocateAndThrow(m_Safety);
            AtomicSafetyHandle.Release(m_Safety);
            NativeListData<T>.Destroy(m_ListData);
            m_ListData = null;
        }

        public JobHandle Dispose(JobHandle inputDeps)
        {
            if (!AtomicSafetyHandle.IsDefaultValue(m_Safety))
                AtomicSafetyHandle.CheckExistsAndThrow(m_Safety);

            if (!IsCreated)
                return inputDeps;

            // Released now for the main thread; jobs scheduled before keep access until the dispose job ran.
            AtomicSafetyHandle.CheckDisposeAfter(m_Safety, inputDeps, typeof(NativeListDisposeJob), "Safety");
            AtomicSafetyHandle.BeginDeferredRelease(m_Safety);
            var jobHandle = new NativeListDisposeJob { ListData = m_ListData, Safety = m_Safety }.Schedule(inputDeps);
            m_ListData = null;
            return jobHandle;
        }

        public void Clear()
        {
            AtomicSafetyHandle.CheckWriteAndBumpSecondaryVersion(m_Safety);
            m_ListData->m_length = 0;
        }

        /// <summary>A NativeArray aliasing the list's elements; invalidated by any later change of length or capacity.</summary>
        public NativeArray<T> AsArray()
        {
            AtomicSafetyHandle.CheckGetSecondaryDataPointerAndThrow(m_Safety);
            var arraySafety = m_Safety;
            AtomicSafetyHandle.UseSecondaryVersion(ref arraySafety);

            var array = NativeArrayUnsafeUtility.ConvertExistingDataToNativeArray<T>(m_ListData->Ptr, m_ListData->m_length, Allocator.None);
            NativeArrayUnsafeUtility.SetAtomicSafetyHandle(ref array, arraySafety);
            return array;
        }

        public NativeArray<T> ToArray(AllocatorManager.AllocatorHandle allocator)
        {
            NativeArray<T> result = CollectionHelper.CreateNativeArray<T>(Length, allocator, NativeArrayOptions.UninitializedMemory);
            AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
            AtomicSafetyHandle.CheckWriteAndThrow(result.m_Safety);
            UnsafeUtility.MemCpy((byte*)result.m_Buffer, (byte*)m_ListData->Ptr, (long)Length * sizeof(T));
            return result;
        }

        public void CopyFrom(in NativeArray<T> other)
        {
            AtomicSafetyHandle.CheckWriteAndBumpSecondaryVersion(m_Safety);
            AtomicSafetyHandle.CheckReadAndThrow(other.m_Safety);
            m_ListData->Resize(other.Length, NativeArrayOptions.UninitializedMemory);
            UnsafeUtility.MemCpy(m_ListData->Ptr, other.m_Buffer, (long)other.Length * sizeof(T));
        }

        public NativeArray<T>.Enumerator GetEnumerator()
        {
            var array = AsArray();
            return new NativeArray<T>.Enumerator(ref array);
        }

        // As in Unity: only the struct enumerator above is implemented.
        IEnumerator IEnumerable.GetEnumerator()
        {
            throw new NotImplementedException();
        }

        IEnumerator<T> IEnumerable<T>.GetEnumerator()
        {
            throw new NotImplementedException();
        }

        public void Resize(int length, NativeArrayOptions options)
        {
            AtomicSafetyHandle.CheckWriteAndBumpSecondaryVersion(m_Safety);
            m_ListData->Resize(length, options);
        }

        public void ResizeUninitialized(int length)
        {
            Resize(length, NativeArrayOptions.UninitializedMemory);
        }

        public ParallelWriter AsParallelWriter()
        {
            return new ParallelWriter(m_ListData, ref m_Safety);
        }

        /// <summary>Appends to a NativeList from parallel jobs without resizing it.</summary>
        public unsafe struct ParallelWriter
        {
            [NativeDisableUnsafePtrRestriction]
            internal NativeListData<T>* ListData;

            internal AtomicSafetyHandle m_Safety;

            internal ParallelWriter(NativeListData<T>* listData, ref AtomicSafetyHandle safety)
            {
                ListData = listData;
                m_Safety = safety;
            }

            public readonly void* Ptr
            {
                [MethodImpl(MethodImplOptions.AggressiveInlining)]
                get => ListData->Ptr;
            }

            public void AddNoResize(T value)
            {
                AtomicSafetyHandle.CheckWriteAndThrow(m_Safety);
                var idx = Interlocked.Increment(ref ListData->m_length) - 1;
                CheckSufficientCapacity(ListData->m_capacity, idx + 1);
                UnsafeUtility.WriteArrayElement(ListData->Ptr, idx, value);
            }
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckInitialCapacity(int initialCapacity)
        {
            if (initialCapacity < 0)
                throw new ArgumentOutOfRangeException(nameof(initialCapacity), "Capacity must be >= 0");
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckSufficientCapacity(int capacity, int length)
        {
            if (capacity < length)
                throw new InvalidOperationException($"Length {length} exceeds Capacity {capacity}");
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckArgPositive(int value)
        {
            if (value < 0)
                throw new ArgumentOutOfRangeException($"Value {value} must be positive.");
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        void CheckNoResizeHasEnoughCapacity(int length)
        {
            if (m_ListData->m_capacity < m_ListData->m_length + length)
                throw new InvalidOperationException($"AddNoResize assumes that list capacity is sufficient (Capacity {m_ListData->m_capacity}, Length {m_ListData->m_length}), requested length {length}!");
        }
    }

    /// <summary>Frees a list once the dependencies of NativeList.Dispose(JobHandle) completed.</summary>
    internal unsafe struct NativeListDisposeJob : IJob
    {
        [NativeDisableUnsafePtrRestriction]
        internal void* ListData;
        internal AtomicSafetyHandle Safety;

        public void Execute()
        {
            AtomicSafetyHandle.EndDeferredRelease(Safety);
            NativeListData<int>.Destroy((NativeListData<int>*)ListData);
        }
    }
}

namespace Unity.Collections.LowLevel.Unsafe
{
    /// <summary>Pointer-level access to NativeList.</summary>
    public static unsafe class NativeListUnsafeUtility
    {
        public static T* GetUnsafePtr<T>(this NativeList<T> list) where T : unmanaged
        {
            AtomicSafetyHandle.CheckWriteAndThrow(list.m_Safety);
            return list.m_ListData->Ptr;
        }

        public static unsafe T* GetUnsafeReadOnlyPtr<T>(this NativeList<T> list) where T : unmanaged
        {
            AtomicSafetyHandle.CheckReadAndThrow(list.m_Safety);
            return list.m_ListData->Ptr;
        }
    }
}
