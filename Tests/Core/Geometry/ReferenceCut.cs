// A naive plane cut in plain C# doubles: what each side's surface area and volume must come out as.
using RealtimeDestruction.Core;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    /// <summary>
    /// Clips every triangle against the plane in double precision with no tolerance (Sutherland-Hodgman)
    /// and sums, per side, the surface area and the surface's signed-volume terms. The cross-section's area
    /// comes from Green's theorem over the clipped edges that lie in the plane, independent of any loop
    /// building. For a closed mesh each piece's volume is its surface term plus the cap's,
    /// +-distance * capArea / 3.
    /// </summary>
    internal struct ReferenceCut
    {
        public double PositiveArea, NegativeArea;
        public double PositiveSurfaceVolume, NegativeSurfaceVolume;
        public double CapArea;
        public double PlaneDistance;

        public double NegativeVolume => NegativeSurfaceVolume + PlaneDistance * CapArea / 3.0;
        public double PositiveVolume => PositiveSurfaceVolume - PlaneDistance * CapArea / 3.0;

        public static ReferenceCut Compute(in MeshBuffers mesh, CutPlane plane)
        {
            var unit = plane.Normalized();
            double nx = unit.Normal.x, ny = unit.Normal.y, nz = unit.Normal.z, d = unit.Distance;
            float3 helper = math.abs(unit.Normal.x) < 0.9f ? new float3(1f, 0f, 0f) : new float3(0f, 1f, 0f);
            float3 u = math.normalize(math.cross(helper, unit.Normal));
            float3 v = math.cross(unit.Normal, u);
            var r = new ReferenceCut { PlaneDistance = d };
            var poly = new double[5 * 3];
            var onPlane = new bool[5];
            for (int t = 0; t + 2 < mesh.Indices.Length; t += 3)
            {
                var p0 = D(mesh.Positions[mesh.Indices[t]]);
                var p1 = D(mesh.Positions[mesh.Indices[t + 1]]);
                var p2 = D(mesh.Positions[mesh.Indices[t + 2]]);
                var corners = new[] { p0, p1, p2 };
                for (int side = -1; side <= 1; side += 2)
                {
                    int count = 0;
                    for (int i = 0; i < 3; i++)
                    {
                        var a = corners[i];
                        var b = corners[(i + 1) % 3];
                        double da = (a[0] * nx + a[1] * ny + a[2] * nz - d) * side;
                        double db = (b[0] * nx + b[1] * ny + b[2] * nz - d) * side;
                        if (da >= 0)
                        {
                            Put(poly, count, a);
                            onPlane[count++] = da == 0;
                        }
                        if ((da > 0 && db < 0) || (da < 0 && db > 0))
                        {
                            double s = da / (da - db);
                            Put(poly, count, new[] { a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]) });
                            onPlane[count++] = true;
                        }
                    }
                    if (count < 3)
                        continue;
                    double area = 0, volume = 0;
                    for (int i = 1; i + 1 < count; i++)
                    {
                        area += TriangleArea(poly, 0, i, i + 1);
                        volume += TriangleVolume(poly, 0, i, i + 1);
                    }
                    if (side > 0) { r.PositiveArea += area; r.PositiveSurfaceVolume += volume; }
                    else
                    {
                        r.NegativeArea += area;
                        r.NegativeSurfaceVolume += volume;
                        // The negative piece's in-plane edges, reversed, bound the cap (counter-clockwise
                        // seen along the normal).
                        for (int i = 0; i < count; i++)
                        {
                            int j = (i + 1) % count;
                            if (!onPlane[i] || !onPlane[j])
                                continue;
                            double ax = Dot(poly, i, u), ay = Dot(poly, i, v);
                            double bx = Dot(poly, j, u), by = Dot(poly, j, v);
                            r.CapArea += 0.5 * (bx * ay - by * ax);
                        }
                    }
                }
            }
            return r;
        }

        static double[] D(float3 p) => new double[] { p.x, p.y, p.z };

        static void Put(double[] poly, int i, double[] p)
        {
            poly[3 * i] = p[0];
            poly[3 * i + 1] = p[1];
            poly[3 * i + 2] = p[2];
        }

        static double Dot(double[] poly, int i, float3 axis) =>
            poly[3 * i] * axis.x + poly[3 * i + 1] * axis.y + poly[3 * i + 2] * axis.z;

        static double TriangleArea(double[] p, int a, int b, int c)
        {
            double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
            double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
            double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
            return 0.5 * System.Math.Sqrt(cx * cx + cy * cy + cz * cz);
        }

        static double TriangleVolume(double[] p, int a, int b, int c)
        {
            double ax = p[3 * a], ay = p[3 * a + 1], az = p[3 * a + 2];
            double bx = p[3 * b], by = p[3 * b + 1], bz = p[3 * b + 2];
            double cx = p[3 * c], cy = p[3 * c + 1], cz = p[3 * c + 2];
            return (ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx)) / 6.0;
        }
    }
}
