// Bounds and mass properties of the pieces of a batch.
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>Per-piece measures used by the fracture jobs.</summary>
    internal static class FractureMass
    {
        public static Aabb Bounds(in MeshBatch batch, int index)
        {
            MeshBatchEntry e = batch.Entries[index];
            var bounds = Aabb.Empty;
            for (int v = e.VertexStart; v < e.VertexStart + e.VertexCount; v++)
                bounds.Encapsulate(batch.Positions[v]);
            return bounds;
        }

        /// <summary>Mass properties of every piece at <paramref name="density"/>, by the divergence theorem
        /// (the calculator's box fallback, flagged, for a piece that is not closed).</summary>
        public static void ComputeAll(ref MeshBatch batch, ref NativeList<FracturePiece> pieces, float density, ref MeshBuffers work)
        {
            for (int i = 0; i < batch.Count; i++)
            {
                batch.CopyTo(i, ref work);
                FracturePiece piece = pieces[i];
                // The pieces of a closed input are exactly closed (bit-identical shared positions), so no weld.
                piece.Mass = MassPropertiesCalculator.Compute(work, density, 0f, Allocator.Temp);
                pieces[i] = piece;
            }
        }
    }
}
