// Mirrors: needle-mirror/com.unity.collections 2.6.6 Unity.Collections/AllocatorManager.cs
// (AllocatorManager.AllocatorHandle: Index, Version, Value, ToAllocator, IsCustomAllocator, implicit conversion from
// Allocator, equality/ordering; statics Invalid/None/Temp/TempJob/Persistent/AudioKernel).
// Deviation: the IAllocator interface, Block/Range and custom allocator registration are not provided: the
// stand-ins only support the built-in allocators (a custom handle is rejected when memory is requested).
using System;
using System.Runtime.InteropServices;

namespace Unity.Collections
{
    /// <summary>Allocator handles used by the com.unity.collections containers.</summary>
    public static class AllocatorManager
    {
        public static readonly AllocatorHandle Invalid = new AllocatorHandle { Index = 0 };

        public static readonly AllocatorHandle None = new AllocatorHandle { Index = 1 };

        public static readonly AllocatorHandle Temp = new AllocatorHandle { Index = 2 };

        public static readonly AllocatorHandle TempJob = new AllocatorHandle { Index = 3 };

        public static readonly AllocatorHandle Persistent = new AllocatorHandle { Index = 4 };

        public static readonly AllocatorHandle AudioKernel = new AllocatorHandle { Index = 5 };

        internal const ushort FirstUserIndex = 64;

        internal static bool IsCustomAllocator(AllocatorHandle allocator) => allocator.Index >= FirstUserIndex;

        /// <summary>Identifies an allocator: the index of a built-in <see cref="Allocator"/> or of a custom one.</summary>
        [StructLayout(LayoutKind.Sequential)]
        public struct AllocatorHandle : IEquatable<AllocatorHandle>, IComparable<AllocatorHandle>
        {
            public static implicit operator AllocatorHandle(Allocator a) => new AllocatorHandle
            {
                Index = (ushort)((uint)a & 0xFFFF),
                Version = 0
            };

            public ushort Index;

            public ushort Version;

            public int Value => Index;

            public AllocatorHandle Handle { get { return this; } set { this = value; } }

            public Allocator ToAllocator
            {
                get
                {
                    uint lo = Index;
                    uint hi = Version;
                    uint value = (hi << 16) | lo;
                    return (Allocator)value;
                }
            }

            public bool IsCustomAllocator { get { return Index >= FirstUserIndex; } }

            public override bool Equals(object obj)
            {
                if (obj is AllocatorHandle handle)
                    return Value == handle.Value;

                if (obj is Allocator allocator)
                    return ToAllocator == allocator;

                return false;
            }

            public bool Equals(AllocatorHandle other) => Value == other.Value;

            public bool Equals(Allocator other) => ToAllocator == other;

            public override int GetHashCode() => Value;

            public static bool operator ==(AllocatorHandle lhs, AllocatorHandle rhs) => lhs.Value == rhs.Value;

            public static bool operator !=(AllocatorHandle lhs, AllocatorHandle rhs) => lhs.Value != rhs.Value;

            public static bool operator <(AllocatorHandle lhs, AllocatorHandle rhs) => lhs.Value < rhs.Value;

            public static bool operator >(AllocatorHandle lhs, AllocatorHandle rhs) => lhs.Value > rhs.Value;

            public static bool operator <=(AllocatorHandle lhs, AllocatorHandle rhs) => lhs.Value <= rhs.Value;

            public static bool operator >=(AllocatorHandle lhs, AllocatorHandle rhs) => lhs.Value >= rhs.Value;

            public int CompareTo(AllocatorHandle other) => Value - other.Value;
        }
    }
}
