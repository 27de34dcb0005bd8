// Stand-in only: the unmanaged heap behind UnsafeUtility.Malloc/Free (Unity's native allocators have no C# source).
using System;
using System.Runtime.InteropServices;
using Unity.Collections;

namespace UnityStandIns
{
    /// <summary>Aligned unmanaged allocations on the process heap, registered with <see cref="NativeLeakTracker"/>.</summary>
    internal static unsafe class StandInMemory
    {
        internal static void* Allocate(long size, int alignment, Allocator allocator, int framesToSkip)
        {
            if (allocator <= Allocator.None)
                throw new ArgumentException($"Allocator {allocator} can not allocate memory: use Temp, TempJob or Persistent", nameof(allocator));
            if (allocator >= Allocator.FirstUserIndex)
                throw new ArgumentException($"Custom allocator {(int)allocator} is not supported by the UnsafeUtility stand-in", nameof(allocator));
            if (size < 0)
                throw new ArgumentOutOfRangeException(nameof(size), "size must be >= 0");
            if (alignment <= 0 || (alignment & (alignment - 1)) != 0)
                throw new ArgumentException($"Alignment requested: {alignment} is not a non-zero, positive power of two.", nameof(alignment));

            // Over-allocate, align, and keep the raw pointer just below the aligned block.
            int align = Math.Max(alignment, IntPtr.Size);
            long total = size + align + IntPtr.Size;
            var raw = Marshal.AllocHGlobal(new IntPtr(total));
            long aligned = ((long)raw + IntPtr.Size + align - 1) & ~(long)(align - 1);
            ((IntPtr*)aligned)[-1] = raw;
            var result = new IntPtr(aligned);
            NativeLeakTracker.OnAllocate(result, size, alignment, allocator, framesToSkip + 1);
            return (void*)result;
        }

        internal static void Free(void* memory, Allocator allocator)
        {
            if (memory == null)
                return;
            if (allocator == Allocator.None)
                return; // Unity: memory "allocated" with Allocator.None is not owned, nothing to free.
            if (allocator == Allocator.Invalid)
                throw new ArgumentException("Can not free memory with Allocator.Invalid", nameof(allocator));

            var pointer = new IntPtr(memory);
            if (!NativeLeakTracker.OnFree(pointer, allocator, out var allocatedWith))
                throw new InvalidOperationException($"Pointer 0x{(long)pointer:X} was not allocated by UnsafeUtility.Malloc or has already been freed.");
            if (allocatedWith != allocator)
                throw new ArgumentException($"Memory allocated with Allocator.{allocatedWith} can not be freed with Allocator.{allocator}", nameof(allocator));
            Marshal.FreeHGlobal(((IntPtr*)memory)[-1]);
        }
    }
}
