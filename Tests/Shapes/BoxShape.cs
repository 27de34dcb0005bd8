// A procedural box (Unity's cube layout: 24 vertices, 12 triangles), optionally split into two submeshes.
using System;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// An axis-aligned box centred on the origin, as Unity's built-in cube is laid out: each face has its own four
    /// vertices (flat normals, tangents, UVs 0 to 1 across the face), so the mesh has 24 vertices and 12 triangles and
    /// is closed once positions are welded (corners are bit-identical across faces). Outward winding
    /// (outward normal = cross(b - a, c - a)). Layout: normals, tangents, UV0 (2D). The caller disposes the result.
    /// Volume w h d, area 2 (w h + h d + d w).
    /// </summary>
    public static class BoxShape
    {
        /// <summary>The outward normal and the tangent (+u) of face <paramref name="face"/>, in the order +X, -X, +Y,
        /// -Y, +Z, -Z; the face's +v is cross(normal, tangent).</summary>
        public static void FaceFrame(int face, out float3 normal, out float3 tangent)
        {
            switch (face)
            {
                case 0: normal = new float3(1, 0, 0); tangent = new float3(0, 0, -1); break;
                case 1: normal = new float3(-1, 0, 0); tangent = new float3(0, 0, 1); break;
                case 2: normal = new float3(0, 1, 0); tangent = new float3(1, 0, 0); break;
                case 3: normal = new float3(0, -1, 0); tangent = new float3(1, 0, 0); break;
                case 4: normal = new float3(0, 0, 1); tangent = new float3(1, 0, 0); break;
                default: normal = new float3(0, 0, -1); tangent = new float3(-1, 0, 0); break;
            }
        }

        /// <summary>A box of <paramref name="size"/> (each component &gt; 0) with one submesh.</summary>
        public static MeshBuffers Create(float3 size, AllocatorManager.AllocatorHandle allocator)
        {
            CheckSize(size);
            var builder = new ShapeBuilder(24, 36, 1, allocator);
            for (int face = 0; face < 6; face++)
                AddFace(ref builder, size * 0.5f, face);
            builder.CloseSubMesh();
            return builder.Mesh;
        }

        /// <summary>
        /// A box of <paramref name="size"/> whose faces alternate between two submeshes: submesh 0 holds the +X, +Y
        /// and +Z faces, submesh 1 the -X, -Y and -Z faces (6 triangles each).
        /// </summary>
        public static MeshBuffers CreateWithAlternatingSubMeshes(float3 size, AllocatorManager.AllocatorHandle allocator)
        {
            CheckSize(size);
            var builder = new ShapeBuilder(24, 36, 2, allocator);
            for (int parity = 0; parity < 2; parity++)
            {
                for (int face = parity; face < 6; face += 2)
                    AddFace(ref builder, size * 0.5f, face);
                builder.CloseSubMesh();
            }
            return builder.Mesh;
        }

        /// <summary>Closed-form volume, w h d.</summary>
        public static double Volume(float3 size) => (double)size.x * size.y * size.z;

        /// <summary>Closed-form area, 2 (w h + h d + d w).</summary>
        public static double SurfaceArea(float3 size) =>
            2.0 * ((double)size.x * size.y + (double)size.y * size.z + (double)size.z * size.x);

        static void CheckSize(float3 size)
        {
            if (!(size.x > 0f && size.y > 0f && size.z > 0f) || !(size.x < float.PositiveInfinity &&
                size.y < float.PositiveInfinity && size.z < float.PositiveInfinity))
                throw new ArgumentException("BoxShape: every component of size must be positive and finite");
        }

        // Faces in the order +X, -X, +Y, -Y, +Z, -Z. For each, normal n, tangent t (+u) and bitangent
        // b = cross(n, t) (+v); corners c + h (n - t - b), ... counter-clockwise seen from outside because
        // cross(t, b) = n.
        static void AddFace(ref ShapeBuilder builder, float3 half, int face)
        {
            FaceFrame(face, out float3 n, out float3 t);
            float3 b = math.cross(n, t);
            // Components of n, t, b are -1, 0 or 1, so every corner is exactly +-half on each axis.
            float3 p0 = half * (n - t - b);
            float3 p1 = half * (n + t - b);
            float3 p2 = half * (n + t + b);
            float3 p3 = half * (n - t + b);
            builder.AddFlatQuad(p0, p1, p2, p3, n, t,
                new float2(0, 0), new float2(1, 0), new float2(1, 1), new float2(0, 1));
        }
    }
}
