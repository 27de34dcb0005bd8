// Mirrors: needle-mirror/com.unity.collections 2.6.6 Unity.Collections/NativeReference.cs
// (NativeReference<T>: 2 constructors, Value, IsCreated, Dispose(), Dispose(JobHandle), equality).
using System;
using System.Runtime.InteropServices;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;

namespace Unity.Collections
{
    /// <summary>A single unmanaged value in native memory, shareable with jobs.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public unsafe struct NativeReference<T>
        : INativeDisposable
        , IEquatable<NativeReference<T>>
        where T : unmanaged
    {
        [NativeDisableUnsafePtrRestriction]
        internal void* m_Data;

        internal AtomicSafetyHandle m_Safety;
        static int s_SafetyId;

        internal AllocatorManager.AllocatorHandle m_AllocatorLabel;

        public NativeReference(AllocatorManager.AllocatorHandle allocator, NativeArrayOptions options = NativeArrayOptions.ClearMemory)
        {
            Allocate(allocator, out this);
            if (options == NativeArrayOptions.ClearMemory)
                UnsafeUtility.MemClear(m_Data, UnsafeUtility.SizeOf<T>());
        }

        public NativeReference(T value, AllocatorManager.AllocatorHandle allocator)
        {
            Allocate(allocator, out this);
            *(T*)m_Data = value;
        }

        static void Allocate(AllocatorManager.AllocatorHandle allocator, out NativeReference<T> reference)
        {
            CollectionHelper.CheckAllocator(allocator);
            CollectionHelper.CheckNotCustom(allocator);

            reference = default;
            reference.m_Data = UnsafeUtility.Malloc(UnsafeUtility.SizeOf<T>(), UnsafeUtility.AlignOf<T>(), allocator.ToAllocator);
            reference.m_AllocatorLabel = allocator;
            reference.m_Safety = AtomicSafetyHandle.Create();
            if (s_SafetyId == 0)
                s_SafetyId = AtomicSafetyHandle.NewStaticSafetyId<NativeReference<T>>();
            AtomicSafetyHandle.SetStaticSafetyId(ref reference.m_Safety, s_SafetyId);
        }

        public T Value
        {
            get
            {
                AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
                return *(T*)m_Data;
            }

            set
            {
                AtomicSafetyHandle.CheckWriteAndThrow(m_Safety);
                *(T*)m_Data = value;
            }
        }

        public readonly bool IsCreated => m_Data != null;

        public void Dispose()
        {
            if (!AtomicSafetyHandle.IsDefaultValue(m_Safety))
                AtomicSafetyHandle.CheckExistsAndThrow(m_Safety);

            if (!IsCreated)
                return;

            if (CollectionHelper.ShouldDeallocate(m_AllocatorLabel))
            {
                AtomicSafetyHandle.CheckDeallocateAndThrow(m_Safety);
                AtomicSafetyHandle.Release(m_Safety);
                UnsafeUtility.Free(m_Data, m_AllocatorLabel.ToAllocator);
                m_AllocatorLabel = Allocator.Invalid;
            }

            m_Data = null;
        }

        public JobHandle Dispose(JobHandle inputDeps)
        {
            if (!AtomicSafetyHandle.IsDefaultValue(m_Safety))
                AtomicSafetyHandle.CheckExistsAndThrow(m_Safety);

            if (!IsCreated)
                return inputDeps;

            if (CollectionHelper.ShouldDeallocate(m_AllocatorLabel))
            {
                AtomicSafetyHandle.CheckDisposeAfter(m_Safety, inputDeps, typeof(NativeReferenceDisposeJob), "Safety");
                AtomicSafetyHandle.BeginDeferredRelease(m_Safety);
                var jobHandle = new NativeReferenceDisposeJob { Data = m_Data, AllocatorLabel = m_AllocatorLabel.ToAllocator, Safety = m_Safety }.Schedule(inputDeps);
                m_Data = null;
                m_AllocatorLabel = Allocator.Invalid;
                return jobHandle;
            }

            m_Data = null;
            return inputDeps;
        }

        public bool Equals(NativeReference<T> other) => Value.Equals(other.Value);

        public override bool Equals(object obj) => obj is NativeReference<T> other && Equals(other);

        public override int GetHashCode() => Value.GetHashCode();

        public static bool operator ==(NativeReference<T> left, NativeReference<T> right) => left.Equals(right);

        public static bool operator !=(NativeReference<T> left, NativeReference<T> right) => !left.Equals(right);
    }

    internal unsafe struct NativeReferenceDisposeJob : IJob
    {
        [NativeDisableUnsafePtrRestriction]
        internal void* Data;
        internal Allocator AllocatorLabel;
        internal AtomicSafetyHandle Safety;

        public void Execute()
        {
            AtomicSafetyHandle.EndDeferredRelease(Safety);
            UnsafeUtility.Free(Data, AllocatorLabel);
        }
    }
}
