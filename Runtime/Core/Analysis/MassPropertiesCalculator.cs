// Mass properties of a closed triangle mesh by the divergence theorem, with a flagged bounding-box fallback.
// Source: D. Eberly, "Polyhedral Mass Properties (Revisited)", Geometric Tools, 2002 (after B. Mirtich,
// "Fast and Accurate Computation of Polyhedral Mass Properties", JGT 1(2), 1996).
using System;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Computes <see cref="MassProperties"/> of the solid a triangle mesh bounds, for a uniform density (mass per
    /// unit cubed). The surface integrals of 1, x, y, z, x^2, y^2, z^2, xy, yz, zx over the triangles give the volume
    /// integrals exactly for a closed, outward-wound mesh (outward normal = cross(b - a, c - a)); they are accumulated
    /// in double precision, relative to a vertex of the mesh so that a mesh far from the origin loses no precision.
    /// <para>Fallback: for a mesh that is not closed and consistently oriented after welding, or whose volume is not
    /// positive, the divergence theorem has no meaning, and <see cref="Compute"/> returns instead the solid box of the
    /// mesh's bounds (<see cref="FromBox"/>) with <see cref="MassProperties.IsFallback"/> set: a mass of the right
    /// order, never NaN. An empty mesh gives zeros, flagged.</para>
    /// Static and allocation-free apart from the edge analysis' scratch memory; safe to call from parallel jobs.
    /// </summary>
    public static unsafe class MassPropertiesCalculator
    {
        /// <summary>
        /// Mass properties of the mesh as a solid of <paramref name="density"/>: checks the mesh with
        /// <see cref="MeshStats.AnalyzeEdges(in MeshBuffers, float, AllocatorManager.AllocatorHandle)"/> at
        /// <paramref name="weldTolerance"/> (scratch from <paramref name="scratchAllocator"/>), then integrates, or
        /// falls back to the bounds box (see the type's summary).
        /// </summary>
        public static MassProperties Compute(in MeshBuffers mesh, float density, float weldTolerance,
            AllocatorManager.AllocatorHandle scratchAllocator)
        {
            EdgeReport report = MeshStats.AnalyzeEdges(mesh, weldTolerance, scratchAllocator);
            return Compute(mesh, density, report);
        }

        /// <summary>
        /// As <see cref="Compute(in MeshBuffers, float, float, AllocatorManager.AllocatorHandle)"/>, for a caller that
        /// already has the mesh's <paramref name="report"/>.
        /// </summary>
        public static MassProperties Compute(in MeshBuffers mesh, float density, in EdgeReport report)
        {
            if (!mesh.IsCreated || mesh.VertexCount == 0)
                return FromBox(Aabb.Empty, density);
            if (report.IsClosedAndOriented)
            {
                MassProperties exact = FromSurface((float3*)mesh.Positions.GetUnsafeReadOnlyPtr(), mesh.VertexCount,
                    (int*)mesh.Indices.GetUnsafeReadOnlyPtr(), mesh.IndexCount, density);
                if (exact.Volume > 0f && IsFinite(exact))
                    return exact;
            }
            return FromBox(MeshStats.Bounds(mesh), density);
        }

        /// <summary>
        /// The divergence-theorem integrals over the triangles as given, without checking that they close: exact
        /// for a closed, outward-wound mesh; an inside-out mesh gives negative volume, mass and inertia; for an open
        /// mesh the values are meaningless. Triangles with an index outside [0, <paramref name="vertexCount"/>) are
        /// skipped. A zero volume gives the reference vertex as centre and zero inertia. Never sets IsFallback.
        /// </summary>
        public static MassProperties FromSurface(float3* positions, int vertexCount, int* indices, int indexCount,
            float density)
        {
            int triangles = indexCount / 3;
            // Reference point: the first corner of the first valid triangle. The integrals of a closed surface do
            // not depend on it, and relative coordinates are small, which keeps the centroid shift accurate.
            double rx = 0.0, ry = 0.0, rz = 0.0;
            for (int t = 0; t < triangles; t++)
            {
                if (IsValid(indices, indexCount, t, vertexCount))
                {
                    KernelChecks.Index(indices[3 * t], vertexCount);
                    float3 r = positions[indices[3 * t]];
                    rx = r.x; ry = r.y; rz = r.z;
                    break;
                }
            }

            double i0 = 0, i1 = 0, i2 = 0, i3 = 0, i4 = 0, i5 = 0, i6 = 0, i7 = 0, i8 = 0, i9 = 0;
            for (int t = 0; t < triangles; t++)
            {
                if (!IsValid(indices, indexCount, t, vertexCount))
                    continue;
                int ia = indices[3 * t], ib = indices[3 * t + 1], ic = indices[3 * t + 2];
                KernelChecks.Index(ia, vertexCount);
                KernelChecks.Index(ib, vertexCount);
                KernelChecks.Index(ic, vertexCount);
                float3 p0 = positions[ia];
                float3 p1 = positions[ib];
                float3 p2 = positions[ic];
                double x0 = p0.x - rx, y0 = p0.y - ry, z0 = p0.z - rz;
                double x1 = p1.x - rx, y1 = p1.y - ry, z1 = p1.z - rz;
                double x2 = p2.x - rx, y2 = p2.y - ry, z2 = p2.z - rz;

                // d = cross(p1 - p0, p2 - p0): the outward normal scaled by twice the area.
                double a1 = x1 - x0, b1 = y1 - y0, c1 = z1 - z0;
                double a2 = x2 - x0, b2 = y2 - y0, c2 = z2 - z0;
                double d0 = b1 * c2 - b2 * c1;
                double d1 = a2 * c1 - a1 * c2;
                double d2 = a1 * b2 - a2 * b1;

                Subexpressions(x0, x1, x2, out double f1x, out double f2x, out double f3x,
                    out double g0x, out double g1x, out double g2x);
                Subexpressions(y0, y1, y2, out double f1y, out double f2y, out double f3y,
                    out double g0y, out double g1y, out double g2y);
                Subexpressions(z0, z1, z2, out double f1z, out double f2z, out double f3z,
                    out double g0z, out double g1z, out double g2z);

                i0 += d0 * f1x;
                i1 += d0 * f2x;
                i2 += d1 * f2y;
                i3 += d2 * f2z;
                i4 += d0 * f3x;
                i5 += d1 * f3y;
                i6 += d2 * f3z;
                i7 += d0 * (y0 * g0x + y1 * g1x + y2 * g2x);
                i8 += d1 * (z0 * g0y + z1 * g1y + z2 * g2y);
                i9 += d2 * (x0 * g0z + x1 * g1z + x2 * g2z);
            }

            // Integrals of 1; x, y, z; x^2, y^2, z^2; xy, yz, zx over the solid (relative to the reference point).
            double volume = i0 / 6.0;
            double sx = i1 / 24.0, sy = i2 / 24.0, sz = i3 / 24.0;
            double sxx = i4 / 60.0, syy = i5 / 60.0, szz = i6 / 60.0;
            double sxy = i7 / 120.0, syz = i8 / 120.0, szx = i9 / 120.0;

            double cx = 0.0, cy = 0.0, cz = 0.0;
            double ixx = 0.0, iyy = 0.0, izz = 0.0, ixy = 0.0, iyz = 0.0, izx = 0.0;
            if (volume != 0.0)
            {
                cx = sx / volume;
                cy = sy / volume;
                cz = sz / volume;
                // Inertia about the reference point, then moved to the centre of mass (parallel axis theorem).
                ixx = syy + szz - volume * (cy * cy + cz * cz);
                iyy = szz + sxx - volume * (cz * cz + cx * cx);
                izz = sxx + syy - volume * (cx * cx + cy * cy);
                ixy = -(sxy - volume * cx * cy);
                iyz = -(syz - volume * cy * cz);
                izx = -(szx - volume * cz * cx);
            }

            double rho = density;
            var result = new MassProperties
            {
                Volume = (float)volume,
                Mass = (float)(rho * volume),
                CenterOfMass = new float3((float)(cx + rx), (float)(cy + ry), (float)(cz + rz)),
                Inertia = Symmetric(rho * ixx, rho * iyy, rho * izz, rho * ixy, rho * iyz, rho * izx),
                IsFallback = false,
            };
            return result;
        }

        /// <summary>
        /// The fallback: a solid box filling <paramref name="bounds"/> with <paramref name="density"/>, centred on the
        /// bounds, diagonal inertia m (b^2 + c^2) / 12 per axis. <see cref="MassProperties.IsFallback"/> is set. An
        /// empty box gives zeros; a flat box gives zero volume and mass.
        /// </summary>
        public static MassProperties FromBox(Aabb bounds, float density)
        {
            if (bounds.IsEmpty)
                return new MassProperties { Inertia = Symmetric(0, 0, 0, 0, 0, 0), IsFallback = true };
            float3 size = bounds.Size;
            double w = size.x, h = size.y, d = size.z;
            double volume = w * h * d;
            double mass = density * volume;
            return new MassProperties
            {
                Volume = (float)volume,
                Mass = (float)mass,
                CenterOfMass = bounds.Center,
                Inertia = Symmetric(mass * (h * h + d * d) / 12.0, mass * (d * d + w * w) / 12.0,
                    mass * (w * w + h * h) / 12.0, 0, 0, 0),
                IsFallback = true,
            };
        }

        // Whether triangle t of the indexCount indices has all three corners in [0, vertexCount).
        static bool IsValid(int* indices, int indexCount, int t, int vertexCount)
        {
            KernelChecks.Range(3 * t, 3, indexCount);
            return (uint)indices[3 * t] < (uint)vertexCount && (uint)indices[3 * t + 1] < (uint)vertexCount &&
                   (uint)indices[3 * t + 2] < (uint)vertexCount;
        }

        // Summed in double, where eleven finite floats can not overflow: the sum is finite exactly when every term is
        // (a NaN or an infinity stays one).
        static bool IsFinite(in MassProperties m)
        {
            double s = (double)m.Volume + m.Mass + m.CenterOfMass.x + m.CenterOfMass.y + m.CenterOfMass.z +
                       m.Inertia.c0.x + m.Inertia.c0.y + m.Inertia.c0.z + m.Inertia.c1.y + m.Inertia.c1.z +
                       m.Inertia.c2.z;
            return math.abs(s) < double.PositiveInfinity;
        }

        // Eberly's subexpressions for one coordinate w of the triangle's corners.
        static void Subexpressions(double w0, double w1, double w2, out double f1, out double f2, out double f3,
            out double g0, out double g1, out double g2)
        {
            double temp0 = w0 + w1;
            f1 = temp0 + w2;
            double temp1 = w0 * w0;
            double temp2 = temp1 + w1 * temp0;
            f2 = temp2 + w2 * f1;
            f3 = w0 * temp1 + w1 * temp2 + w2 * f2;
            g0 = f2 + w0 * (f1 + w0);
            g1 = f2 + w1 * (f1 + w1);
            g2 = f2 + w2 * (f1 + w2);
        }

        static float3x3 Symmetric(double xx, double yy, double zz, double xy, double yz, double zx)
        {
            return new float3x3(
                new float3((float)xx, (float)xy, (float)zx),
                new float3((float)xy, (float)yy, (float)yz),
                new float3((float)zx, (float)yz, (float)zz));
        }
    }
}
