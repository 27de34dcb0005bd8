// Mirrors: UnityCsReference 2022.3 Runtime/Export/Unsafe/UnsafeUtility.bindings.cs (Malloc, Free, MemCpy, MemSet,
// MemClear, MemCmp), Runtime/Export/Unsafe/UnsafeUtility.cs (AlignOf<T>, IsUnmanaged<T>) and
// Runtime/Export/Unsafe/UnsafeUtilityPatched.cs (SizeOf<T>, ReadArrayElement, WriteArrayElement, AddressOf, AsRef).
// Unity patches the "Patched" methods with IL at build time; here they are written with Span/MemoryMarshal, which
// keeps the real generic constraints (netstandard2.1 has no System.Runtime.CompilerServices.Unsafe).
using System;
using System.Reflection.Emit;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using UnityStandIns;

namespace Unity.Collections.LowLevel.Unsafe
{
    /// <summary>Raw memory helpers of the Unity engine.</summary>
    public static unsafe partial class UnsafeUtility
    {
        /// <summary>Allocates <paramref name="size"/> bytes of unmanaged memory (not cleared).</summary>
        public static void* Malloc(long size, int alignment, Allocator allocator)
        {
            return StandInMemory.Allocate(size, alignment, allocator, 1);
        }

        /// <summary>Frees memory obtained from <see cref="Malloc"/> with the same allocator.</summary>
        public static void Free(void* memory, Allocator allocator)
        {
            StandInMemory.Free(memory, allocator);
        }

        /// <summary>Copies <paramref name="size"/> bytes (overlapping ranges are handled like memmove).</summary>
        public static void MemCpy(void* destination, void* source, long size)
        {
            if (size < 0)
                throw new ArgumentOutOfRangeException(nameof(size), "size must be >= 0");
            Buffer.MemoryCopy(source, destination, size, size);
        }

        /// <summary>Sets <paramref name="size"/> bytes to <paramref name="value"/>.</summary>
        public static void MemSet(void* destination, byte value, long size)
        {
            if (size < 0)
                throw new ArgumentOutOfRangeException(nameof(size), "size must be >= 0");
            var bytes = (byte*)destination;
            while (size > 0)
            {
                int chunk = (int)Math.Min(size, int.MaxValue);
                new Span<byte>(bytes, chunk).Fill(value);
                bytes += chunk;
                size -= chunk;
            }
        }

        /// <summary>Zeroes <paramref name="size"/> bytes.</summary>
        public static void MemClear(void* destination, long size)
        {
            MemSet(destination, 0, size);
        }

        /// <summary>Compares two memory blocks like C memcmp: 0 when equal, negative/positive otherwise.</summary>
        public static int MemCmp(void* ptr1, void* ptr2, long size)
        {
            var a = (byte*)ptr1;
            var b = (byte*)ptr2;
            while (size > 0)
            {
                int chunk = (int)Math.Min(size, int.MaxValue);
                int c = new ReadOnlySpan<byte>(a, chunk).SequenceCompareTo(new ReadOnlySpan<byte>(b, chunk));
                if (c != 0)
                    return c;
                a += chunk;
                b += chunk;
                size -= chunk;
            }
            return 0;
        }

        /// <summary>The size of a struct in bytes (managed layout, like the IL <c>sizeof</c> opcode).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int SizeOf<T>() where T : struct
        {
            return TypeInfo<T>.Size;
        }

        [StructLayout(LayoutKind.Sequential)]
        struct AlignOfHelper<T> where T : struct
        {
            public byte dummy;
            public T data;
        }

        /// <summary>Minimum alignment of a struct.</summary>
        public static int AlignOf<T>() where T : struct
        {
            return SizeOf<AlignOfHelper<T>>() - SizeOf<T>();
        }

        /// <summary>Reads element <paramref name="index"/> of a T array at <paramref name="source"/>.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static T ReadArrayElement<T>(void* source, int index)
        {
            return new ReadOnlySpan<T>((byte*)source + (long)index * TypeInfo<T>.Size, 1)[0];
        }

        /// <summary>Writes element <paramref name="index"/> of a T array at <paramref name="destination"/>.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void WriteArrayElement<T>(void* destination, int index, T value)
        {
            new Span<T>((byte*)destination + (long)index * TypeInfo<T>.Size, 1)[0] = value;
        }

        /// <summary>The address of <paramref name="output"/> (caller guarantees it does not move).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void* AddressOf<T>(ref T output) where T : struct
        {
            fixed (byte* p = &MemoryMarshal.GetReference(MemoryMarshal.AsBytes(MemoryMarshal.CreateSpan(ref output, 1))))
                return p;
        }

        /// <summary>Reinterprets a pointer as a reference to a T.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static ref T AsRef<T>(void* ptr) where T : struct
        {
            return ref MemoryMarshal.GetReference(new Span<T>(ptr, 1));
        }

        // Real: public static bool IsUnmanaged<T>() (UnsafeUtility.cs). Kept internal: the package does not use it.
        internal static bool IsUnmanaged<T>()
        {
            return !RuntimeHelpers.IsReferenceOrContainsReferences<T>();
        }

        static class TypeInfo<T>
        {
            internal static readonly int Size = ComputeSize();

            static int ComputeSize()
            {
                var method = new DynamicMethod("SizeOf", typeof(int), Type.EmptyTypes, typeof(UnsafeUtility).Module, true);
                var il = method.GetILGenerator();
                il.Emit(OpCodes.Sizeof, typeof(T));
                il.Emit(OpCodes.Ret);
                return ((Func<int>)method.CreateDelegate(typeof(Func<int>)))();
            }
        }
    }
}
