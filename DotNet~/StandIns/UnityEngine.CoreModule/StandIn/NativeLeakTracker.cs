// Stand-in only: no Unity counterpart file. Plays the role of Unity's native leak detection
// (NativeLeakDetection / "A Native Collection has not been disposed, resulting in a memory leak"),
// but is queried explicitly by tests instead of reporting at domain reload.
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Threading;
using Unity.Collections;

namespace UnityStandIns
{
    /// <summary>
    /// Records every unmanaged allocation made through <c>UnsafeUtility.Malloc</c> (and therefore by every native
    /// container of the stand-ins) with <see cref="Allocator.Temp"/>, <see cref="Allocator.TempJob"/>,
    /// <see cref="Allocator.Persistent"/> or <see cref="Allocator.AudioKernel"/>, until it is freed.
    /// Thread-safe. Independent of any test framework: take a <see cref="Mark"/>, run code, then ask
    /// <see cref="LiveSince"/> which of the allocations made after the mark are still alive.
    /// </summary>
    public static class NativeLeakTracker
    {
        static int s_Sequence;
        static volatile bool s_CaptureStackTraces;
        static readonly Dictionary<IntPtr, Record> s_Live = new Dictionary<IntPtr, Record>();

        sealed class Record
        {
            public int Sequence;
            public long Size;
            public int Alignment;
            public Allocator Allocator;
            public int ThreadId;
            public StackTrace Stack;
        }

        /// <summary>
        /// When true, each allocation records the managed stack trace that made it (costly; off by default,
        /// like Unity's NativeLeakDetectionMode.Enabled vs EnabledWithStackTrace).
        /// </summary>
        public static bool CaptureStackTraces
        {
            get => s_CaptureStackTraces;
            set => s_CaptureStackTraces = value;
        }

        /// <summary>Returns a mark: allocations made after this call have a greater sequence number.</summary>
        public static int Mark() => Volatile.Read(ref s_Sequence);

        /// <summary>Number of tracked allocations alive right now (any mark).</summary>
        public static int LiveCount
        {
            get { lock (s_Live) return s_Live.Count; }
        }

        /// <summary>Number of allocations made after <paramref name="mark"/> that are still alive.</summary>
        public static int LiveCountSince(int mark)
        {
            int count = 0;
            lock (s_Live)
            {
                foreach (var record in s_Live.Values)
                    if (record.Sequence > mark)
                        count++;
            }
            return count;
        }

        /// <summary>
        /// Describes every allocation made after <paramref name="mark"/> that has not been freed, oldest first:
        /// allocator, size, allocating thread and (when <see cref="CaptureStackTraces"/> was on) the stack trace.
        /// </summary>
        public static IReadOnlyList<string> LiveSince(int mark)
        {
            var records = new List<Record>();
            lock (s_Live)
            {
                foreach (var record in s_Live.Values)
                    if (record.Sequence > mark)
                        records.Add(record);
            }
            records.Sort((a, b) => a.Sequence.CompareTo(b.Sequence));
            var result = new List<string>(records.Count);
            foreach (var r in records)
            {
                var text = $"#{r.Sequence}: {r.Size} bytes (alignment {r.Alignment}) from Allocator.{r.Allocator} on thread {r.ThreadId}";
                text += r.Stack != null
                    ? Environment.NewLine + r.Stack.ToString().TrimEnd()
                    : " (no stack trace: set NativeLeakTracker.CaptureStackTraces = true)";
                result.Add(text);
            }
            return result;
        }

        internal static void OnAllocate(IntPtr pointer, long size, int alignment, Allocator allocator, int framesToSkip)
        {
            var record = new Record
            {
                Size = size,
                Alignment = alignment,
                Allocator = allocator,
                ThreadId = Thread.CurrentThread.ManagedThreadId,
                // Only this frame is skipped: in an optimised build the JIT inlines the allocating frames, so
                // skipping a fixed count of them would cut into the caller's frames too.
                Stack = s_CaptureStackTraces ? new StackTrace(1, true) : null,
            };
            lock (s_Live)
            {
                record.Sequence = ++s_Sequence;
                s_Live[pointer] = record;
            }
        }

        /// <summary>Forgets an allocation; returns false when the pointer is unknown (never allocated or freed twice).</summary>
        internal static bool OnFree(IntPtr pointer, Allocator allocator, out Allocator allocatedWith)
        {
            lock (s_Live)
            {
                if (!s_Live.TryGetValue(pointer, out var record))
                {
                    allocatedWith = Allocator.Invalid;
                    return false;
                }
                allocatedWith = record.Allocator;
                if (record.Allocator != allocator)
                    return true;
                s_Live.Remove(pointer);
                return true;
            }
        }
    }
}
