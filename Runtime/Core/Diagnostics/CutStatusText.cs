// Human-readable text for a CutStatus, for logs and error messages (managed code, not for Burst).
namespace RealtimeDestruction.Core
{
    /// <summary>Messages for <see cref="CutStatus"/> values. Call from managed code after a job completes.</summary>
    public static class CutStatusText
    {
        public static string Describe(CutStatus status)
        {
            switch (status)
            {
                case CutStatus.Cut: return "The plane cut the mesh into two pieces.";
                case CutStatus.NotCut: return "The plane missed the mesh; it was returned whole on one side.";
                case CutStatus.EmptyMesh: return "The mesh has no vertices or no triangles.";
                case CutStatus.NonFinitePosition: return "A vertex position is NaN or infinite.";
                case CutStatus.IndexCountNotMultipleOfThree: return "The index count is not a multiple of three (not whole triangles).";
                case CutStatus.IndexOutOfRange: return "A triangle index is negative or not less than the vertex count.";
                case CutStatus.InvalidSubMeshes: return "The submeshes do not tile the index list in order, or the interior submesh index does not exist.";
                case CutStatus.AttributeCountMismatch: return "The attribute stream's length is not the vertex count times the layout's stride.";
                case CutStatus.InvalidPlane: return "The cutting plane's normal is zero or not finite, or its distance is not finite.";
                case CutStatus.InvalidArguments: return "An output or scratch buffer was not created, or an option is out of range.";
                case CutStatus.Valid: return "The mesh is valid input.";
                default: return "Unknown cut status " + (int)status + ".";
            }
        }
    }
}
