// The pieces of a fracture: meshes in one batch, with their lineage and mass properties.
using System;
using Unity.Collections;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Output of <see cref="Fracture"/>: piece i is mesh i of <see cref="Meshes"/> and entry i of
    /// <see cref="Pieces"/>. Every piece has the input's submeshes plus one interior submesh, the last, holding
    /// the caps. Owned by the caller, who disposes it, unless it is borrowed
    /// (<see cref="FractureOperation.CompleteInPlace"/>): then the operation owns it and disposing it does nothing.
    /// </summary>
    public struct FractureResult : IDisposable
    {
        /// <summary><see cref="CutStatus.Valid"/> on success, else the validation error of the input (no pieces).</summary>
        public CutStatus Status;
        /// <summary>Fallbacks the fracture took with this input (<see cref="FractureNotes"/>); None for a closed,
        /// outward-wound input within the piece budget.</summary>
        public FractureNotes Notes;
        public MeshBatch Meshes;
        public NativeList<FracturePiece> Pieces;

        bool m_Borrowed;

        public int Count => Pieces.IsCreated ? Pieces.Length : 0;
        public bool IsCreated => Pieces.IsCreated;

        /// <summary>True for a view of an operation's own buffers, which only the operation frees.</summary>
        public bool IsBorrowed => m_Borrowed;

        internal void MarkBorrowed() => m_Borrowed = true;

        public FractureResult(VertexLayout layout, AllocatorManager.AllocatorHandle allocator)
        {
            Status = CutStatus.Valid;
            Notes = FractureNotes.None;
            m_Borrowed = false;
            Meshes = new MeshBatch(layout, 64, 64, allocator);
            Pieces = new NativeList<FracturePiece>(8, allocator);
        }

        public void Dispose()
        {
            if (m_Borrowed)
                return;
            Meshes.Dispose();
            if (Pieces.IsCreated) Pieces.Dispose();
        }
    }
}
