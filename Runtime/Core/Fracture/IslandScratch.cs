// Working memory of IslandSplitter, kept between calls so splitting allocates nothing after warm-up.
using System;
using Unity.Collections;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Reusable working buffers for <see cref="IslandSplitter"/>. Create one per thread (a job owns its own), pass it
    /// to every call, dispose it when done. Buffers grow to the largest mesh split and keep that size, so repeated
    /// calls allocate nothing once warmed up. About 36 bytes per vertex plus 4 per triangle and 4 (submeshes + 1) per
    /// part. Not thread-safe.
    /// </summary>
    public struct IslandScratch : IDisposable
    {
        // Exact-position weld: an open-addressing table of vertex indices (-1 = empty), and vertex -> position id.
        internal NativeList<int> Table;
        internal NativeList<int> VertexPosition;
        // Union-find over position ids: parent id, or -(set size) at a root.
        internal NativeList<int> Parent;
        // Per position id: its part, or -1 when no triangle uses it.
        internal NativeList<int> PositionPart;
        // Per triangle: its part.
        internal NativeList<int> TrianglePart;
        // Per vertex: its index inside its part, or -1 when no triangle uses it.
        internal NativeList<int> VertexRemap;
        // Per part (+1): vertex count, then first vertex relative to the first part.
        internal NativeList<int> PartVertexStart;
        // Per part and submesh (part-major): index count, then write cursor.
        internal NativeList<int> PartIndexCursor;

        public IslandScratch(AllocatorManager.AllocatorHandle allocator)
        {
            Table = new NativeList<int>(64, allocator);
            VertexPosition = new NativeList<int>(64, allocator);
            Parent = new NativeList<int>(64, allocator);
            PositionPart = new NativeList<int>(64, allocator);
            TrianglePart = new NativeList<int>(64, allocator);
            VertexRemap = new NativeList<int>(64, allocator);
            PartVertexStart = new NativeList<int>(16, allocator);
            PartIndexCursor = new NativeList<int>(16, allocator);
        }

        public bool IsCreated => VertexPosition.IsCreated;

        public void Dispose()
        {
            if (!IsCreated)
                return;
            Table.Dispose();
            VertexPosition.Dispose();
            Parent.Dispose();
            PositionPart.Dispose();
            TrianglePart.Dispose();
            VertexRemap.Dispose();
            PartVertexStart.Dispose();
            PartIndexCursor.Dispose();
        }
    }
}
