// Splits a mesh into its connected parts (islands), connected through welded positions, in expected linear time.
using System;
using System.Diagnostics;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Finds the connected parts of a triangle mesh and copies each into its own mesh. A plane cut returns closed
    /// pieces, but a piece of a concave mesh may hold several disconnected parts (a U cut across both arms leaves the
    /// two arm tips in one output); each must become its own fragment with its own mass and collider.
    /// <para>Contract.</para>
    /// <list type="bullet">
    /// <item>Connectivity: two triangles are in the same part when they share a corner position, compared exactly
    /// (component by component, so -0 equals +0), not a vertex index. UV, normal and hard-edge seams, whose vertices
    /// share a position but not an index, therefore do not split a part. Parts that merely touch at a bit-identical
    /// position (a vertex, an edge or a face) count as one part.</item>
    /// <item>Order: parts are numbered by their first triangle in the index list, so the output depends only on the
    /// input, not on hashing or memory.</item>
    /// <item>Output: each part is appended to the caller's <see cref="MeshBatch"/> (whose layout must be the mesh's)
    /// after what it already holds. Every part has the input's submesh count, in the same order (a submesh with no
    /// triangle in that part is empty), keeps its triangles' order and winding within each submesh, and holds only
    /// the vertices its triangles use, in their input order, re-indexed from 0, with positions and attributes copied
    /// bit for bit. A mesh of one part is appended as it is (a copy, unused vertices included). Extra submeshes,
    /// when asked for, follow the mesh's own, empty, starting at the part's index count.</item>
    /// <item>Input: a mesh with no triangle gives no part. Any other mesh must pass
    /// <see cref="MeshValidation.Validate"/> (created, finite positions, indices in range, submeshes tiling the index
    /// list); otherwise nothing is appended and 0 is returned, after an <see cref="ArgumentException"/> where collection
    /// checks are on (ENABLE_UNITY_COLLECTIONS_CHECKS: the Editor; jobs validate first and report a status). The same
    /// holds for an output batch or scratch that is not created, a layout other than the mesh's and a negative extra
    /// submesh count: programming errors, checked under that define only.</item>
    /// <item>Cost: expected O(vertices + indices + parts x submeshes) time: a union-find over vertex indices (union
    /// by size, path halving; <see cref="UnionFind"/>), then an exact-position hash table
    /// (<see cref="ExactPositionTable"/>) over the vertices outside its largest set (<see cref="IslandLabeler"/>),
    /// then one copy pass (<see cref="IslandWriter"/>). Memory: only growth of the output batch and of the caller's
    /// <see cref="IslandScratch"/>. Single-threaded; separate calls with separate scratch and output may run
    /// concurrently.</item>
    /// </list>
    /// </summary>
    internal static unsafe class IslandSplitter
    {
        /// <summary>
        /// The number of connected parts of <paramref name="mesh"/> (see the class contract), without copying anything.
        /// </summary>
        public static int Count(in MeshBuffers mesh, ref IslandScratch scratch)
        {
            if (!CheckInput(mesh, ref scratch))
                return 0;
            return IslandLabeler.Label(mesh, ref scratch);
        }

        /// <summary>
        /// <see cref="Split(in MeshBuffers, ref MeshBatch, ref IslandScratch, int)"/> without the O(n)
        /// <see cref="MeshValidation"/> pass, for a mesh the caller has just validated, appending at most
        /// <paramref name="maxParts"/> parts (at least 1): when the mesh has more, the maxParts - 1 largest (by
        /// triangle count; of equal ones, those whose first triangle comes first) are parts of their own and all
        /// the others are appended together as one part, and <paramref name="merged"/> is true. Parts stay numbered
        /// by first triangle. The merge costs O(vertices + triangles) more, whatever the part count.
        /// </summary>
        internal static int SplitValidated(in MeshBuffers mesh, ref MeshBatch output, ref IslandScratch scratch, int extraSubMeshes,
            int maxParts, out bool merged)
        {
            merged = false;
            if (!OutputUsable(mesh, output, extraSubMeshes))
                return 0;
            int parts = CountCutOutput(mesh, ref scratch);
            merged = parts > math.max(1, maxParts);
            if (merged)
                parts = IslandLabeler.MergeSmallest(mesh, parts, math.max(1, maxParts), ref scratch);
            Append(mesh, parts, ref output, ref scratch, extraSubMeshes);
            return parts;
        }

        /// <summary>
        /// <see cref="Count"/> without the O(n) <see cref="MeshValidation"/> pass, for a mesh that
        /// <see cref="PlaneCut"/> has just written (valid by its contract).
        /// </summary>
        internal static int CountCutOutput(in MeshBuffers mesh, ref IslandScratch scratch)
        {
            CheckScratch(scratch);
            if (!scratch.IsCreated || mesh.VertexCount == 0 || mesh.IndexCount == 0)
                return 0;
            return IslandLabeler.Label(mesh, ref scratch);
        }

        /// <summary>
        /// Appends every connected part of <paramref name="mesh"/> to <paramref name="output"/> (see the class
        /// contract) and returns how many were appended: 0 for a mesh without triangles, 1 when it is connected.
        /// </summary>
        public static int Split(in MeshBuffers mesh, ref MeshBatch output, ref IslandScratch scratch)
        {
            return Split(mesh, ref output, ref scratch, 0);
        }

        /// <summary>
        /// <see cref="Split(in MeshBuffers, ref MeshBatch, ref IslandScratch)"/>, with
        /// <paramref name="extraSubMeshes"/> empty submeshes appended to every part after the mesh's own (a
        /// fracture's root gives each piece its empty interior submesh this way, without copying the input first).
        /// </summary>
        public static int Split(in MeshBuffers mesh, ref MeshBatch output, ref IslandScratch scratch, int extraSubMeshes)
        {
            if (!OutputUsable(mesh, output, extraSubMeshes) || !CheckInput(mesh, ref scratch))
                return 0;
            int parts = IslandLabeler.Label(mesh, ref scratch);
            Append(mesh, parts, ref output, ref scratch, extraSubMeshes);
            return parts;
        }

        /// <summary>
        /// Appends the <paramref name="parts"/> parts that the last <see cref="Count"/> call found in the same,
        /// unchanged <paramref name="mesh"/> with the same <paramref name="scratch"/>: a caller that must know the
        /// count before it commits (a piece budget) labels once instead of twice.
        /// </summary>
        internal static void AppendCounted(in MeshBuffers mesh, int parts, ref MeshBatch output, ref IslandScratch scratch)
        {
            if (OutputUsable(mesh, output, 0))
                Append(mesh, parts, ref output, ref scratch, 0);
        }

        // False (after the checks' exception, where they are on) when the output cannot take the mesh's parts.
        static bool OutputUsable(in MeshBuffers mesh, in MeshBatch output, int extraSubMeshes)
        {
            CheckOutput(mesh, output, extraSubMeshes);
            return output.IsCreated && !(mesh.IsCreated && mesh.Layout != output.Layout) && extraSubMeshes >= 0;
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckOutput(in MeshBuffers mesh, in MeshBatch output, int extraSubMeshes)
        {
            if (!output.IsCreated)
                throw new ArgumentException("IslandSplitter.Split: the output batch is not created");
            if (mesh.IsCreated && mesh.Layout != output.Layout)
                throw new ArgumentException("IslandSplitter.Split: the mesh's vertex layout differs from the output batch's");
            if (extraSubMeshes < 0)
                throw new ArgumentException("IslandSplitter.Split: the extra submesh count is negative");
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckScratch(in IslandScratch scratch)
        {
            if (!scratch.IsCreated)
                throw new ArgumentException("IslandSplitter: the scratch is not created");
        }

        static void Append(in MeshBuffers mesh, int parts, ref MeshBatch output, ref IslandScratch scratch, int extraSubMeshes)
        {
            if (parts == 1)
            {
                output.Add(mesh);
                if (extraSubMeshes > 0)
                    output.AppendEmptySubMeshes(output.Count - 1, extraSubMeshes);
            }
            else if (parts > 1)
            {
                IslandWriter.WriteParts(mesh, parts, ref output, ref scratch, extraSubMeshes);
            }
        }

        // True when there are triangles to label; false for an empty or invalid mesh (which the checks report).
        static bool CheckInput(in MeshBuffers mesh, ref IslandScratch scratch)
        {
            CheckScratch(scratch);
            if (!scratch.IsCreated)
                return false;
            CutStatus status = MeshValidation.Validate(mesh, -1);
            if (status != CutStatus.Valid && status != CutStatus.EmptyMesh)
                ThrowInvalid(status);
            return status == CutStatus.Valid;
        }

        // One literal message per failure (Burst keeps literal exception messages).
        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void ThrowInvalid(CutStatus status)
        {
            switch (status)
            {
                case CutStatus.NonFinitePosition:
                    throw new ArgumentException("IslandSplitter: a vertex position is NaN or infinite");
                case CutStatus.IndexCountNotMultipleOfThree:
                    throw new ArgumentException("IslandSplitter: the index count is not a multiple of three");
                case CutStatus.IndexOutOfRange:
                    throw new ArgumentException("IslandSplitter: an index is negative or not less than the vertex count");
                case CutStatus.InvalidSubMeshes:
                    throw new ArgumentException("IslandSplitter: the submeshes do not tile the index list in order");
                case CutStatus.AttributeCountMismatch:
                    throw new ArgumentException("IslandSplitter: the attribute count is not vertex count x stride");
                default:
                    throw new ArgumentException("IslandSplitter: the mesh is not created");
            }
        }
    }
}
