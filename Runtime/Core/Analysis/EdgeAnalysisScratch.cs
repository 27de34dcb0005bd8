// Working memory of the exact edge analysis, kept by its owner so repeated analyses allocate nothing.
using System;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Buffers for <see cref="MeshStats.AnalyzeEdgesExact"/>: they grow to the largest mesh analysed and keep that
    /// size (about 40 bytes per vertex plus 12 per triangle). A fracture operation owns one for its input's
    /// closedness check. Not thread-safe.
    /// </summary>
    internal struct EdgeAnalysisScratch : IDisposable
    {
        internal NativeList<int> WeldTable;
        internal NativeList<int> Ids;
        internal NativeList<int> Start;
        internal NativeList<int> Entries;
        internal NativeList<int> Stamp;
        internal NativeList<int2> Uses;
        internal NativeList<int> Components;

        public EdgeAnalysisScratch(AllocatorManager.AllocatorHandle allocator)
        {
            WeldTable = new NativeList<int>(64, allocator);
            Ids = new NativeList<int>(64, allocator);
            Start = new NativeList<int>(64, allocator);
            Entries = new NativeList<int>(64, allocator);
            Stamp = new NativeList<int>(64, allocator);
            Uses = new NativeList<int2>(64, allocator);
            Components = new NativeList<int>(64, allocator);
        }

        public bool IsCreated => Ids.IsCreated;

        public void Dispose()
        {
            if (!IsCreated)
                return;
            WeldTable.Dispose();
            Ids.Dispose();
            Start.Dispose();
            Entries.Dispose();
            Stamp.Dispose();
            Uses.Dispose();
            Components.Dispose();
        }
    }
}
