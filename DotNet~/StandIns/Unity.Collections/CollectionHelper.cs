// Mirrors: needle-mirror/com.unity.collections 2.6.6 Unity.Collections/CollectionHelper.cs
// (INativeDisposable; CollectionHelper.CreateNativeArray<T>(int, AllocatorHandle, NativeArrayOptions) and the
// internal checks the containers share).
using System;
using System.Diagnostics;
using System.Runtime.CompilerServices;
using Unity.Jobs;

namespace Unity.Collections
{
    /// <summary>For scheduling the release of unmanaged resources.</summary>
    public interface INativeDisposable : IDisposable
    {
        JobHandle Dispose(JobHandle inputDeps);
    }

    /// <summary>Helper methods for collections.</summary>
    public static class CollectionHelper
    {
        internal const int CacheLineSize = 64; // JobsUtility.CacheLineSize

        /// <summary>Creates a NativeArray with the given allocator handle (built-in allocators only in the stand-in).</summary>
        public static NativeArray<T> CreateNativeArray<T>(int length, AllocatorManager.AllocatorHandle allocator, NativeArrayOptions options = NativeArrayOptions.ClearMemory)
            where T : unmanaged
        {
            CheckNotCustom(allocator);
            return new NativeArray<T>(length, allocator.ToAllocator, options);
        }

        internal static bool ShouldDeallocate(AllocatorManager.AllocatorHandle allocator)
        {
            // Allocator.Invalid and Allocator.None own no memory.
            return allocator.ToAllocator > Allocator.None;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        internal static void CheckAllocator(AllocatorManager.AllocatorHandle allocator)
        {
            if (!ShouldDeallocate(allocator))
                throw new ArgumentException($"Allocator {allocator.ToAllocator} must not be None or Invalid");
        }

        internal static void CheckNotCustom(AllocatorManager.AllocatorHandle allocator)
        {
            if (allocator.IsCustomAllocator)
                throw new ArgumentException($"Custom allocator (index {allocator.Index}) is not supported by the com.unity.collections stand-in", nameof(allocator));
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        internal static void CheckIndexInRange(int index, int length)
        {
            if ((uint)index >= (uint)length)
                throw new IndexOutOfRangeException($"Index {index} is out of range in container of '{length}' Length.");
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        internal static void CheckCapacityInRange(int capacity, int length)
        {
            if (capacity < 0)
                throw new ArgumentOutOfRangeException($"Capacity {capacity} must be positive.");

            if (capacity < length)
                throw new ArgumentOutOfRangeException($"Capacity {capacity} is out of range in container of '{length}' Length.");
        }

        internal static long CeilPow2(long x)
        {
            x -= 1;
            x |= x >> 1;
            x |= x >> 2;
            x |= x >> 4;
            x |= x >> 8;
            x |= x >> 16;
            x |= x >> 32;
            return x + 1;
        }
    }
}
