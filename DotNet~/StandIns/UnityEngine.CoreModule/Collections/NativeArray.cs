// Mirrors: UnityCsReference 2022.3 Runtime/Export/NativeArray/NativeArray.cs
// (NativeArrayOptions, NativeArray<T> with its ReadOnly view and Enumerator, NativeArrayUnsafeUtility).
// Written for the .NET stand-in; the behaviour follows the real file: unmanaged buffer, ClearMemory honoured,
// bounds checks and safety-handle checks under ENABLE_UNITY_COLLECTIONS_CHECKS, ObjectDisposedException on use
// after Dispose (through any copy), Dispose of a default array is a no-op, double Dispose throws.
using System;
using System.Collections;
using System.Collections.Generic;
using System.Diagnostics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;
using Unity.Jobs.LowLevel.Unsafe;

namespace Unity.Collections
{
    /// <summary>Whether a new native allocation is zeroed.</summary>
    public enum NativeArrayOptions
    {
        UninitializedMemory = 0,
        ClearMemory = 1
    }

    /// <summary>A fixed-length array in unmanaged memory.</summary>
    [StructLayout(LayoutKind.Sequential)]
    [DebuggerDisplay("Length = {m_Length}")]
    public unsafe struct NativeArray<T> : IDisposable, IEnumerable<T>, IEquatable<NativeArray<T>> where T : struct
    {
        [NativeDisableUnsafePtrRestriction]
        internal void* m_Buffer;
        internal int m_Length;

        internal int m_MinIndex;
        internal int m_MaxIndex;
        internal AtomicSafetyHandle m_Safety;

        static int s_staticSafetyId;

        internal Allocator m_AllocatorLabel;

        public NativeArray(int length, Allocator allocator, NativeArrayOptions options = NativeArrayOptions.ClearMemory)
        {
            Allocate(length, allocator, out this);
            if ((options & NativeArrayOptions.ClearMemory) == NativeArrayOptions.ClearMemory)
                UnsafeUtility.MemClear(m_Buffer, (long)Length * UnsafeUtility.SizeOf<T>());
        }

        public NativeArray(T[] array, Allocator allocator)
        {
            if (array == null)
                throw new ArgumentNullException(nameof(array));

            Allocate(array.Length, allocator, out this);
            Copy(array, this);
        }

        public NativeArray(NativeArray<T> array, Allocator allocator)
        {
            AtomicSafetyHandle.CheckReadAndThrow(array.m_Safety);
            Allocate(array.Length, allocator, out this);
            Copy(array, 0, this, 0, array.Length);
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckAllocateArguments(int length, Allocator allocator)
        {
            // Same exceptions and messages as Unity: only the built-in Temp/TempJob/Persistent (and AudioKernel)
            // allocators can back a NativeArray created with this constructor.
            switch (allocator)
            {
                case Allocator.Invalid:
                case Allocator.None:
                    throw new ArgumentException("Allocator must be Temp, TempJob or Persistent", nameof(allocator));
            }
            if ((int)allocator >= (int)Allocator.FirstUserIndex)
                throw new ArgumentException("Use CollectionHelper.CreateNativeArray for custom allocator", nameof(allocator));
            if (length < 0)
                throw new ArgumentOutOfRangeException(nameof(length), "Length must be >= 0");
        }

        static void Allocate(int length, Allocator allocator, out NativeArray<T> array)
        {
            long totalSize = UnsafeUtility.SizeOf<T>() * (long)length;
            CheckAllocateArguments(length, allocator);

            array = default;

            IsUnmanagedAndThrow();

            // Unity (AtomicSafetyHandle.CreateHandle): only Temp memory may be created from inside a job.
            if (JobsUtility.IsExecutingJob && (allocator == Allocator.TempJob || allocator == Allocator.Persistent))
                throw new InvalidOperationException("Jobs can only create Temp memory");

            array.m_Buffer = UnsafeUtility.Malloc(totalSize, UnsafeUtility.AlignOf<T>(), allocator);
            array.m_Length = length;
            array.m_AllocatorLabel = allocator;

            array.m_MinIndex = 0;
            array.m_MaxIndex = length - 1;
            array.m_Safety = AtomicSafetyHandle.Create();
            InitStaticSafetyId(ref array.m_Safety);
        }

        static void InitStaticSafetyId(ref AtomicSafetyHandle handle)
        {
            if (s_staticSafetyId == 0)
                s_staticSafetyId = AtomicSafetyHandle.NewStaticSafetyId<NativeArray<T>>();
            AtomicSafetyHandle.SetStaticSafetyId(ref handle, s_staticSafetyId);
        }

        public int Length
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get => m_Length;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        internal static void IsUnmanagedAndThrow()
        {
            if (!UnsafeUtility.IsUnmanaged<T>())
                throw new InvalidOperationException($"{typeof(T)} used in NativeArray<{typeof(T)}> must be unmanaged (contain no managed types).");
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        void CheckElementReadAccess(int index)
        {
            if (index < m_MinIndex || index > m_MaxIndex)
                FailOutOfRangeError(index);

            AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        void CheckElementWriteAccess(int index)
        {
            if (index < m_MinIndex || index > m_MaxIndex)
                FailOutOfRangeError(index);

            AtomicSafetyHandle.CheckWriteAndThrow(m_Safety);
        }

        public T this[int index]
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get
            {
                CheckElementReadAccess(index);
                return UnsafeUtility.ReadArrayElement<T>(m_Buffer, index);
            }

            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            set
            {
                CheckElementWriteAccess(index);
                UnsafeUtility.WriteArrayElement(m_Buffer, index, value);
            }
        }

        public bool IsCreated
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get => m_Buffer != null;
        }

        public void Dispose()
        {
            if (m_AllocatorLabel != Allocator.None && !AtomicSafetyHandle.IsDefaultValue(m_Safety))
                AtomicSafetyHandle.CheckExistsAndThrow(m_Safety);

            if (!IsCreated)
                return;

            if (m_AllocatorLabel == Allocator.Invalid)
                throw new InvalidOperationException("The NativeArray can not be Disposed because it was not allocated with a valid allocator.");

            if (m_AllocatorLabel > Allocator.None)
            {
                if (!AtomicSafetyHandle.IsDefaultValue(m_Safety))
                    AtomicSafetyHandle.Release(m_Safety);
                UnsafeUtility.Free(m_Buffer, m_AllocatorLabel);
                m_AllocatorLabel = Allocator.Invalid;
            }

            m_Buffer = null;
        }

        public JobHandle Dispose(JobHandle inputDeps)
        {
            if (m_AllocatorLabel != Allocator.None && !AtomicSafetyHandle.IsDefaultValue(m_Safety))
                AtomicSafetyHandle.CheckExistsAndThrow(m_Safety);

            if (!IsCreated)
                return inputDeps;

            if (m_AllocatorLabel >= Allocator.FirstUserIndex)
                throw new InvalidOperationException("The NativeArray can not be Disposed because it was allocated with a custom allocator, use CollectionHelper.Dispose in com.unity.collections package.");

            if (m_AllocatorLabel > Allocator.None)
            {
                // As in Unity: the safety handle is released now (any further access from outside a job throws;
                // jobs scheduled before keep access), the memory is freed by a job that runs after inputDeps.
                bool hasSafety = !AtomicSafetyHandle.IsDefaultValue(m_Safety);
                if (hasSafety)
                {
                    AtomicSafetyHandle.CheckDisposeAfter(m_Safety, inputDeps, typeof(NativeArrayDisposeJob), "Safety");
                    AtomicSafetyHandle.BeginDeferredRelease(m_Safety);
                }
                var jobHandle = new NativeArrayDisposeJob { Buffer = m_Buffer, AllocatorLabel = m_AllocatorLabel, Safety = m_Safety, HasSafety = hasSafety }.Schedule(inputDeps);

                m_Buffer = null;
                m_AllocatorLabel = Allocator.Invalid;
                return jobHandle;
            }

            m_Buffer = null;
            return inputDeps;
        }

        public void CopyFrom(T[] array) => Copy(array, this);

        public void CopyFrom(NativeArray<T> array) => Copy(array, this);

        public void CopyTo(T[] array) => Copy(this, array);

        public void CopyTo(NativeArray<T> array) => Copy(this, array);

        public T[] ToArray()
        {
            var array = new T[Length];
            Copy(this, array, Length);
            return array;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        void FailOutOfRangeError(int index)
        {
            bool restricted = m_MinIndex != 0 || m_MaxIndex != Length - 1;
            if (restricted && index < Length)
            {
                // Unity's wording for an access outside the batch range of a parallel-for job.
                throw new IndexOutOfRangeException(
                    $"Index {index} is out of restricted IJobParallelFor range [{m_MinIndex}...{m_MaxIndex}] in ReadWriteBuffer.\n" +
                    "ReadWriteBuffers are restricted to only read & write the element at the job index. " +
                    "You can use double buffering strategies to avoid race conditions due to " +
                    "reading & writing in parallel to the same elements from a job.");
            }
            throw new IndexOutOfRangeException($"Index {index} is out of range of '{Length}' Length.");
        }

        public Enumerator GetEnumerator() => new Enumerator(ref this);

        IEnumerator<T> IEnumerable<T>.GetEnumerator() => new Enumerator(ref this);

        IEnumerator IEnumerable.GetEnumerator() => GetEnumerator();

        /// <summary>Enumerates the elements by value.</summary>
        public struct Enumerator : IEnumerator<T>
        {
            NativeArray<T> m_Array;
            int m_Index;
            T value;

            public Enumerator(ref NativeArray<T> array)
            {
                m_Array = array;
                m_Index = -1;
                value = default;
            }

            public void Dispose()
            {
            }

            public bool MoveNext()
            {
                m_Index++;
                if (m_Index < m_Array.m_Length)
                {
                    AtomicSafetyHandle.CheckReadAndThrow(m_Array.m_Safety);
                    value = UnsafeUtility.ReadArrayElement<T>(m_Array.m_Buffer, m_Index);
                    return true;
                }
                value = default;
                return false;
            }

            public void Reset()
            {
                m_Index = -1;
            }

            public T Current => value;

            object IEnumerator.Current => Current;
        }

        public bool Equals(NativeArray<T> other) => m_Buffer == other.m_Buffer && m_Length == other.m_Length;

        public override bool Equals(object obj) => obj is NativeArray<T> other && Equals(other);

        public override int GetHashCode()
        {
            unchecked
            {
                return ((int)m_Buffer * 397) ^ m_Length;
            }
        }

        public static bool operator ==(NativeArray<T> left, NativeArray<T> right) => left.Equals(right);

        public static bool operator !=(NativeArray<T> left, NativeArray<T> right) => !left.Equals(right);

        public static void Copy(NativeArray<T> src, NativeArray<T> dst)
        {
            CheckCopyLengths(src.Length, dst.Length);
            CopySafe(src, 0, dst, 0, src.Length);
        }

        public static void Copy(T[] src, NativeArray<T> dst)
        {
            CheckCopyPtr(src);
            CheckCopyLengths(src.Length, dst.Length);
            CopySafe(src, 0, dst, 0, src.Length);
        }

        public static void Copy(NativeArray<T> src, T[] dst)
        {
            CheckCopyPtr(dst);
            CheckCopyLengths(src.Length, dst.Length);
            CopySafe(src, 0, dst, 0, src.Length);
        }

        public static void Copy(NativeArray<T> src, NativeArray<T> dst, int length) => CopySafe(src, 0, dst, 0, length);

        public static void Copy(T[] src, NativeArray<T> dst, int length) => CopySafe(src, 0, dst, 0, length);

        public static void Copy(NativeArray<T> src, T[] dst, int length) => CopySafe(src, 0, dst, 0, length);

        public static void Copy(NativeArray<T> src, int srcIndex, NativeArray<T> dst, int dstIndex, int length) => CopySafe(src, srcIndex, dst, dstIndex, length);

        public static void Copy(T[] src, int srcIndex, NativeArray<T> dst, int dstIndex, int length) => CopySafe(src, srcIndex, dst, dstIndex, length);

        public static void Copy(NativeArray<T> src, int srcIndex, T[] dst, int dstIndex, int length) => CopySafe(src, srcIndex, dst, dstIndex, length);

        static void CopySafe(NativeArray<T> src, int srcIndex, NativeArray<T> dst, int dstIndex, int length)
        {
            AtomicSafetyHandle.CheckReadAndThrow(src.m_Safety);
            AtomicSafetyHandle.CheckWriteAndThrow(dst.m_Safety);
            CheckCopyArguments(src.Length, srcIndex, dst.Length, dstIndex, length);
            int size = UnsafeUtility.SizeOf<T>();
            UnsafeUtility.MemCpy((byte*)dst.m_Buffer + (long)dstIndex * size, (byte*)src.m_Buffer + (long)srcIndex * size, (long)length * size);
        }

        static void CopySafe(T[] src, int srcIndex, NativeArray<T> dst, int dstIndex, int length)
        {
            AtomicSafetyHandle.CheckWriteAndThrow(dst.m_Safety);
            CheckCopyPtr(src);
            CheckCopyArguments(src.Length, srcIndex, dst.Length, dstIndex, length);
            new ReadOnlySpan<T>(src, srcIndex, length).CopyTo(new Span<T>((byte*)dst.m_Buffer + (long)dstIndex * UnsafeUtility.SizeOf<T>(), length));
        }

        static void CopySafe(NativeArray<T> src, int srcIndex, T[] dst, int dstIndex, int length)
        {
            AtomicSafetyHandle.CheckReadAndThrow(src.m_Safety);
            CheckCopyPtr(dst);
            CheckCopyArguments(src.Length, srcIndex, dst.Length, dstIndex, length);
            new ReadOnlySpan<T>((byte*)src.m_Buffer + (long)srcIndex * UnsafeUtility.SizeOf<T>(), length).CopyTo(new Span<T>(dst, dstIndex, length));
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckCopyPtr(T[] ptr)
        {
            if (ptr == null)
                throw new ArgumentNullException(nameof(ptr));
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckCopyLengths(int srcLength, int dstLength)
        {
            if (srcLength != dstLength)
                throw new ArgumentException("source and destination length must be the same");
        }

        // Not conditional (unlike Unity's): without it a bad Copy would silently corrupt the unmanaged heap.
        // The exception types and messages are Unity's.
        static void CheckCopyArguments(int srcLength, int srcIndex, int dstLength, int dstIndex, int length)
        {
            if (length < 0)
                throw new ArgumentOutOfRangeException(nameof(length), "length must be equal or greater than zero.");
            if (!IsValidCopyStart(srcIndex, srcLength))
                throw new ArgumentOutOfRangeException(nameof(srcIndex), "srcIndex is outside the range of valid indexes for the source NativeArray.");
            if (!IsValidCopyStart(dstIndex, dstLength))
                throw new ArgumentOutOfRangeException(nameof(dstIndex), "dstIndex is outside the range of valid indexes for the destination NativeArray.");

            long srcEnd = (long)srcIndex + length;
            long dstEnd = (long)dstIndex + length;
            if (srcEnd > int.MaxValue)
                throw new ArgumentException("srcIndex + length causes an integer overflow");
            if (srcEnd > srcLength)
                throw new ArgumentException("length is greater than the number of elements from srcIndex to the end of the source NativeArray.", nameof(length));
            if (dstEnd > int.MaxValue)
                throw new ArgumentException("dstIndex + length causes an integer overflow");
            if (dstEnd > dstLength)
                throw new ArgumentException("length is greater than the number of elements from dstIndex to the end of the destination NativeArray.", nameof(length));
        }

        // A copy may start anywhere inside the array, or at 0 of an empty one.
        static bool IsValidCopyStart(int index, int arrayLength)
        {
            return index >= 0 && (index < arrayLength || (index == 0 && arrayLength == 0));
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        void CheckReinterpretSize<U>() where U : struct
        {
            if (UnsafeUtility.SizeOf<T>() != UnsafeUtility.SizeOf<U>())
                throw new InvalidOperationException($"Types {typeof(T)} and {typeof(U)} are different sizes - direct reinterpretation is not possible. If this is what you intended, use Reinterpret(<type size>)");
        }

        public NativeArray<U> Reinterpret<U>() where U : struct
        {
            CheckReinterpretSize<U>();
            return InternalReinterpret<U>(Length);
        }

        public NativeArray<U> Reinterpret<U>(int expectedTypeSize) where U : struct
        {
            int elementSize = UnsafeUtility.SizeOf<T>();
            int targetSize = UnsafeUtility.SizeOf<U>();
            long bytes = (long)Length * elementSize;
            CheckReinterpretSize<U>(elementSize, expectedTypeSize, bytes % targetSize == 0);
            return InternalReinterpret<U>((int)(bytes / targetSize));
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        void CheckReinterpretSize<U>(int elementSize, int expectedTypeSize, bool bytesDivide)
        {
            if (elementSize != expectedTypeSize)
                throw new InvalidOperationException($"Type {typeof(T)} was expected to be {expectedTypeSize} but is {elementSize} bytes");
            if (!bytesDivide)
                throw new InvalidOperationException($"Types {typeof(T)} (array length {Length}) and {typeof(U)} cannot be aliased due to size constraints. The size of the types and lengths involved must line up.");
        }

        NativeArray<U> InternalReinterpret<U>(int length) where U : struct
        {
            var result = NativeArrayUnsafeUtility.ConvertExistingDataToNativeArray<U>(m_Buffer, length, m_AllocatorLabel);
            NativeArrayUnsafeUtility.SetAtomicSafetyHandle(ref result, m_Safety);
            return result;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        void CheckGetSubArrayArguments(int start, int length)
        {
            if (start < 0)
                throw new ArgumentOutOfRangeException(nameof(start), "start must be >= 0");
            long end = (long)start + length;
            string range = $"sub array range {start}-{start + length - 1}";
            if (end > int.MaxValue || end < 0)
                throw new ArgumentException($"{range} caused an integer overflow and is outside the range of the native array 0-{Length - 1}");
            if (end > Length)
                throw new ArgumentOutOfRangeException(nameof(length), $"{range} is outside the range of the native array 0-{Length - 1}");
        }

        public NativeArray<T> GetSubArray(int start, int length)
        {
            CheckGetSubArrayArguments(start, length);
            var result = NativeArrayUnsafeUtility.ConvertExistingDataToNativeArray<T>(((byte*)m_Buffer) + ((long)UnsafeUtility.SizeOf<T>()) * start, length, Allocator.None);
            NativeArrayUnsafeUtility.SetAtomicSafetyHandle(ref result, m_Safety);
            return result;
        }

        public ReadOnly AsReadOnly() => new ReadOnly(m_Buffer, m_Length, ref m_Safety);

        /// <summary>A read-only view of a NativeArray (shares its buffer and safety handle).</summary>
        [StructLayout(LayoutKind.Sequential)]
        [DebuggerDisplay("Length = {Length}")]
        public struct ReadOnly : IEnumerable<T>
        {
            [NativeDisableUnsafePtrRestriction]
            internal void* m_Buffer;
            internal int m_Length;
            internal AtomicSafetyHandle m_Safety;

            internal ReadOnly(void* buffer, int length, ref AtomicSafetyHandle safety)
            {
                m_Buffer = buffer;
                m_Length = length;
                m_Safety = safety;
            }

            public int Length => m_Length;

            public void CopyTo(T[] array)
            {
                AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
                CheckCopyPtr(array);
                CheckCopyLengths(m_Length, array.Length);
                new ReadOnlySpan<T>(m_Buffer, m_Length).CopyTo(array);
            }

            public T[] ToArray()
            {
                var array = new T[m_Length];
                CopyTo(array);
                return array;
            }

            public T this[int index]
            {
                [MethodImpl(MethodImplOptions.AggressiveInlining)]
                get
                {
                    CheckElementReadAccess(index);
                    return UnsafeUtility.ReadArrayElement<T>(m_Buffer, index);
                }
            }

            [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            void CheckElementReadAccess(int index)
            {
                if ((uint)index >= (uint)m_Length)
                    throw new IndexOutOfRangeException($"Index {index} is out of range (must be between 0 and {m_Length - 1}).");

                AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
            }

            public bool IsCreated => m_Buffer != null;

            /// <summary>Enumerates the elements of a read-only view by value.</summary>
            public struct Enumerator : IEnumerator<T>
            {
                ReadOnly m_Array;
                int m_Index;
                T value;

                public Enumerator(in ReadOnly array)
                {
                    m_Array = array;
                    m_Index = -1;
                    value = default;
                }

                public void Dispose()
                {
                }

                public bool MoveNext()
                {
                    m_Index++;
                    if (m_Index < m_Array.m_Length)
                    {
                        AtomicSafetyHandle.CheckReadAndThrow(m_Array.m_Safety);
                        value = UnsafeUtility.ReadArrayElement<T>(m_Array.m_Buffer, m_Index);
                        return true;
                    }
                    value = default;
                    return false;
                }

                public void Reset()
                {
                    m_Index = -1;
                }

                public T Current => value;

                object IEnumerator.Current => Current;
            }

            public Enumerator GetEnumerator() => new Enumerator(in this);

            IEnumerator<T> IEnumerable<T>.GetEnumerator() => GetEnumerator();

            IEnumerator IEnumerable.GetEnumerator() => GetEnumerator();
        }
    }

    /// <summary>Frees a NativeArray buffer once the dependencies of NativeArray.Dispose(JobHandle) completed.</summary>
    internal unsafe struct NativeArrayDisposeJob : IJob
    {
        [NativeDisableUnsafePtrRestriction]
        internal void* Buffer;
        internal Allocator AllocatorLabel;
        internal AtomicSafetyHandle Safety;
        internal bool HasSafety;

        public void Execute()
        {
            if (HasSafety)
                AtomicSafetyHandle.EndDeferredRelease(Safety);
            UnsafeUtility.Free(Buffer, AllocatorLabel);
        }
    }
}

namespace Unity.Collections.LowLevel.Unsafe
{
    /// <summary>Pointer-level access to NativeArray (views over existing memory, raw buffer pointers).</summary>
    public static class NativeArrayUnsafeUtility
    {
        public static AtomicSafetyHandle GetAtomicSafetyHandle<T>(NativeArray<T> array) where T : struct
        {
            return array.m_Safety;
        }

        public static void SetAtomicSafetyHandle<T>(ref NativeArray<T> array, AtomicSafetyHandle safety) where T : struct
        {
            array.m_Safety = safety;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckConvertArguments<T>(int length) where T : struct
        {
            if (length < 0)
                throw new ArgumentOutOfRangeException(nameof(length), "Length must be >= 0");

            NativeArray<T>.IsUnmanagedAndThrow();
        }

        /// <summary>
        /// Wraps existing memory; the caller still owns it. Under ENABLE_UNITY_COLLECTIONS_CHECKS the result has no
        /// safety handle until <see cref="SetAtomicSafetyHandle{T}"/> is called (element access then throws
        /// InvalidOperationException, where Unity would fail on the missing handle as well).
        /// </summary>
        public static unsafe NativeArray<T> ConvertExistingDataToNativeArray<T>(void* dataPointer, int length, Allocator allocator) where T : struct
        {
            CheckConvertArguments<T>(length);

            return new NativeArray<T>
            {
                m_Buffer = dataPointer,
                m_Length = length,
                m_AllocatorLabel = allocator,
                m_MinIndex = 0,
                m_MaxIndex = length - 1,
            };
        }

        public static unsafe void* GetUnsafePtr<T>(this NativeArray<T> nativeArray) where T : struct
        {
            AtomicSafetyHandle.CheckWriteAndThrow(nativeArray.m_Safety);
            return nativeArray.m_Buffer;
        }

        public static unsafe void* GetUnsafeReadOnlyPtr<T>(this NativeArray<T> nativeArray) where T : struct
        {
            AtomicSafetyHandle.CheckReadAndThrow(nativeArray.m_Safety);
            return nativeArray.m_Buffer;
        }

        public static unsafe void* GetUnsafeReadOnlyPtr<T>(this NativeArray<T>.ReadOnly nativeArray) where T : struct
        {
            AtomicSafetyHandle.CheckReadAndThrow(nativeArray.m_Safety);
            return nativeArray.m_Buffer;
        }
    }
}
