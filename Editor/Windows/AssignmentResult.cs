// What assigning a material to a set of GameObjects did: how many got it, how many needed a Destructible, how many not.
namespace RealtimeDestruction.Editor
{
    /// <summary>The outcome of <see cref="DestructionMaterialOperations.Assign"/>.</summary>
    public struct AssignmentResult
    {
        /// <summary>Destructibles that now use the material (added ones included).</summary>
        public int Assigned;
        /// <summary>Destructible components added to objects that had none.</summary>
        public int Added;
        /// <summary>Objects left alone: null, or without a MeshFilter (a Destructible needs a mesh to break).</summary>
        public int Skipped;
        /// <summary>The Undo group of the assignment (one step in Edit > Undo).</summary>
        public int UndoGroup;
    }
}
