// Bounds and mass properties of the pieces of a batch.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>Per-piece measures used by the fracture jobs.</summary>
    internal static class FractureMass
    {
        public static unsafe Aabb Bounds(in MeshBatch batch, int index)
        {
            MeshBatchEntry e = batch.Entries[index];
            var bounds = Aabb.Empty;
            float3* p = batch.Positions.GetUnsafeReadOnlyPtr() + e.VertexStart;
            for (int v = 0; v < e.VertexCount; v++)
                bounds.Encapsulate(p[v]);
            return bounds;
        }

        /// <summary>
        /// Mass properties of every piece at <paramref name="density"/>. The pieces of a closed input are
        /// exactly closed (the cut keeps shared positions bit-identical), so they are integrated directly by
        /// the divergence theorem; the pieces of an open input cannot be, and get the calculator's flagged
        /// box fallback. Either way no per-piece edge analysis is needed. A closed piece whose integral is
        /// not positive and finite also falls back.
        /// </summary>
        public static unsafe void ComputeAll(in MeshBatch batch, ref NativeList<FracturePiece> pieces, float density, bool inputClosed)
        {
            float3* positions = batch.Positions.GetUnsafeReadOnlyPtr();
            int* indices = batch.Indices.GetUnsafeReadOnlyPtr();
            for (int i = 0; i < batch.Count; i++)
            {
                MeshBatchEntry e = batch.Entries[i];
                FracturePiece piece = pieces[i];
                MassProperties mass = default;
                bool exact = false;
                if (inputClosed)
                {
                    mass = MassPropertiesCalculator.FromSurface(positions + e.VertexStart, e.VertexCount, indices + e.IndexStart,
                        e.IndexCount, density);
                    exact = mass.Volume > 0f && math.all(math.isfinite(mass.CenterOfMass)) && math.isfinite(mass.Mass);
                }
                piece.Mass = exact ? mass : MassPropertiesCalculator.FromBox(piece.Bounds, density);
                pieces[i] = piece;
            }
        }
    }
}
