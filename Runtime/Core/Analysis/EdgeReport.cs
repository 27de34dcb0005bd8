// The topology of a triangle mesh after welding positions: boundary, non-manifold and misoriented edges.
using System;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// What <see cref="MeshStats.AnalyzeEdges(in MeshBuffers, float, Unity.Collections.AllocatorManager.AllocatorHandle)"/>
    /// found. Edges are read between welded positions (see <see cref="PositionWelder"/>), not vertex indices, so UV and
    /// normal seams do not open a mesh. Only the counted triangles (<see cref="FaceCount"/>: neither degenerate nor
    /// invalid) contribute edges, vertices and components.
    /// </summary>
    [Serializable]
    public struct EdgeReport
    {
        /// <summary>Triangles in the index list (index count / 3, rounded down).</summary>
        public int TriangleCount;
        /// <summary>Triangles skipped because two of their corners weld to the same position (zero-length edge).</summary>
        public int DegenerateTriangles;
        /// <summary>Triangles skipped because an index lies outside [0, vertex count).</summary>
        public int InvalidTriangles;
        /// <summary>Distinct welded positions among all vertices, used or not.</summary>
        public int WeldedVertexCount;
        /// <summary>Distinct welded positions used by the counted triangles (the V of the Euler characteristic).</summary>
        public int UsedVertexCount;
        /// <summary>Distinct undirected edges of the counted triangles.</summary>
        public int EdgeCount;
        /// <summary>Edges used by exactly one triangle: the rims of holes.</summary>
        public int BoundaryEdges;
        /// <summary>Edges used by three or more triangles.</summary>
        public int NonManifoldEdges;
        /// <summary>
        /// Edges whose two directions are used unevenly beyond what an odd use count forces:
        /// |forward - backward| &gt; (uses mod 2). An edge shared by two triangles that traverse it the same way
        /// (one of them flipped) counts; a boundary edge never does.
        /// </summary>
        public int MisorientedEdges;
        /// <summary>Connected components of the counted triangles, joined through shared welded positions.</summary>
        public int Components;
        /// <summary>The weld tolerance the report was made with (mesh units).</summary>
        public float WeldTolerance;

        /// <summary>Triangles that contributed edges: <see cref="TriangleCount"/> minus the skipped ones.</summary>
        public int FaceCount => TriangleCount - DegenerateTriangles - InvalidTriangles;

        /// <summary>
        /// Every edge is used by exactly two triangles (edge-manifold and watertight), and there is at least one
        /// triangle. Says nothing about orientation; see <see cref="IsConsistentlyOriented"/>.
        /// </summary>
        public bool IsClosed => FaceCount > 0 && BoundaryEdges == 0 && NonManifoldEdges == 0;

        /// <summary>No misoriented edge: on a closed mesh, every edge is used once in each direction.</summary>
        public bool IsConsistentlyOriented => MisorientedEdges == 0;

        /// <summary>Closed and consistently oriented: a valid solid boundary (when also outward, volume &gt; 0).</summary>
        public bool IsClosedAndOriented => IsClosed && IsConsistentlyOriented;

        /// <summary>V - E + F over the counted triangles.</summary>
        public int EulerCharacteristic => UsedVertexCount - EdgeCount + FaceCount;

        /// <summary>
        /// The total genus (handles summed over components), (2 * Components - EulerCharacteristic) / 2, for a
        /// closed, consistently oriented mesh; -1 otherwise. It assumes no vertex is non-manifold (two cones of
        /// triangles touching at one vertex), which this report does not check.
        /// </summary>
        public int Genus => IsClosedAndOriented ? (2 * Components - EulerCharacteristic) / 2 : -1;
    }
}
