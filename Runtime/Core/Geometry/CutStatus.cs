// What a plane cut did, or why it refused the input.
namespace RealtimeDestruction.Core
{
    /// <summary>Outcome of <see cref="PlaneCut.Cut"/> (<see cref="Cut"/> or <see cref="NotCut"/>), of
    /// <see cref="MeshValidation.Validate(in MeshBuffers, int)"/> and of a fracture (<see cref="Valid"/>), or why the
    /// input was refused. The values from <see cref="EmptyMesh"/> to <see cref="InvalidArguments"/> are errors: the
    /// input was rejected before any work and the outputs are left empty.</summary>
    public enum CutStatus
    {
        /// <summary>The plane crossed the mesh; both outputs hold triangles.</summary>
        Cut = 0,
        /// <summary>The plane missed (or only touched) the mesh: the whole mesh is on one side,
        /// <see cref="CutResult.WholeSide"/> says which, and the other output is empty.</summary>
        NotCut = 1,
        /// <summary>No vertices or no triangles.</summary>
        EmptyMesh = 2,
        /// <summary>A position is NaN or infinite.</summary>
        NonFinitePosition = 3,
        /// <summary>The index count is not a multiple of three.</summary>
        IndexCountNotMultipleOfThree = 4,
        /// <summary>An index is negative or not less than the vertex count.</summary>
        IndexOutOfRange = 5,
        /// <summary>Submeshes do not tile the index list in order, or one is not whole triangles.</summary>
        InvalidSubMeshes = 6,
        /// <summary>The attribute stream's length is not vertex count times the layout's stride.</summary>
        AttributeCountMismatch = 7,
        /// <summary>The plane's normal is zero or not finite, or its distance is not finite.</summary>
        InvalidPlane = 8,
        /// <summary>An output buffer was not created, or an option is out of range.</summary>
        InvalidArguments = 9,
        /// <summary>The input passed validation: what <see cref="MeshValidation.Validate(in MeshBuffers, int)"/> reports
        /// for a usable mesh and <see cref="FractureResult.Status"/> for a fracture that ran (whether or not any plane
        /// cut). A plane cut never ends with it.</summary>
        Valid = 10,
    }
}
