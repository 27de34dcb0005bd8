// Checks one region of a fracture piece for PlanarRegionMerger: planar, edge-manifold, one boundary edge out of
// every boundary point, attributes affine in its plane; records its boundary and plane frame.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>The checks of one region (see <see cref="PlanarRegionMerger"/>): a quick planarity test on its first
    /// triangles, the slab of Newell's normal, the boundary from its sorted edges, the exact plane test and the
    /// attributes' affinity.</summary>
    internal static unsafe class PlanarRegionAnalyser
    {
        // Checks one region (triangles order[g0..g1)) and, when it passes, records its boundary: s.Next/Prev/RegionOf
        // for its boundary points, which are appended to s.Boundary.
        public static PlanarRegion Analyse(float3* p, float* attributes, int stride, int* tri, int* order, int g0, int g1, int index,
            ref PlanarMergeScratch s)
        {
            var region = new PlanarRegion { OrderStart = g0, OrderEnd = g1, BoundaryStart = s.Boundary.Length, InteriorVertex = -1 };
            int* stamp = s.Stamp.GetUnsafePtr();
            int* next = s.Next.GetUnsafePtr();
            int* prev = s.Prev.GetUnsafePtr();
            int* regionOf = s.RegionOf.GetUnsafePtr();
            byte* flags = s.Flags.GetUnsafePtr();
            int seen = 2 * index, boundaryMark = 2 * index + 1;

            // The quick planarity test first: a curved region (the input's own surface) fails it at one of its first
            // vertices, before its edges are keyed.
            if (!RoughPlane(p, tri, order, g0, g1, out float3 roughNormal, out float3 roughOrigin, out float roughTolerance))
                return region;

            // One pass over the triangles: their distinct vertices (each once, s.RegionVertices, numbered in that
            // order in s.Local, each within the quick test's distance of its plane), how many half-edges each has
            // (s.HalfEdgeStart) and Newell's normal of the plane. The point tests run over the distinct vertices:
            // every one is a maximum or an all-points predicate, the same whatever the order or repetition of the
            // points, so a region fails them wherever its first failing point comes.
            s.RegionVertices.Clear();
            int* local = s.Local.GetUnsafePtr();
            double nx = 0, ny = 0, nz = 0;
            for (int i = g0; i < g1; i++)
            {
                int t = order[i];
                int a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
                if (a == b || b == c || c == a)
                    return region;
                for (int j = 0; j < 3; j++)
                {
                    int v = tri[3 * t + j];
                    if ((flags[v] & 1) != 0)
                        return region;
                    if (stamp[v] != seen)
                    {
                        if (math.abs(math.dot(p[v] - roughOrigin, roughNormal)) > roughTolerance)
                            return region;
                        stamp[v] = seen;
                        local[v] = s.RegionVertices.Length;
                        s.RegionVertices.Add(v);
                    }
                }
                float3 pa = p[a], pb = p[b], pc = p[c];
                double ux = (double)pb.x - pa.x, uy = (double)pb.y - pa.y, uz = (double)pb.z - pa.z;
                double vx = (double)pc.x - pa.x, vy = (double)pc.y - pa.y, vz = (double)pc.z - pa.z;
                nx += uy * vz - uz * vy;
                ny += uz * vx - ux * vz;
                nz += ux * vy - uy * vx;
            }
            int* vertices = s.RegionVertices.GetUnsafePtr();
            int distinct = s.RegionVertices.Length;
            double length = System.Math.Sqrt(nx * nx + ny * ny + nz * nz);
            if (!(length > 0))
                return region;
            nx /= length;
            ny /= length;
            nz /= length;
            if (!WithinSlab(p, vertices, distinct, nx, ny, nz))
                return region;
            if (!BoundaryKeys(tri, order, g0, g1, distinct, ref s))
                return Reject(region, ref s);

            // The boundary edges (those used once, in the region's winding: interior edges come in opposite pairs),
            // sorted by their keys; every boundary point has exactly one of them out.
            int keyCount = s.EdgeKeys.Length;
            ulong* keys = s.EdgeKeys.GetUnsafePtr();
            int edgeCount = 0;
            for (int i = 0; i < keyCount;)
            {
                int j = i + 1;
                while (j < keyCount && keys[j] >> 1 == keys[i] >> 1)
                    j++;
                if (j - i != 1)
                    return Reject(region, ref s);
                PolygonMath.EdgeOfKey(keys[i], out int from, out int to);
                if (stamp[from] == boundaryMark)
                    return Reject(region, ref s);
                stamp[from] = boundaryMark;
                next[from] = to;
                s.Boundary.Add(from);
                edgeCount++;
                i = j;
            }
            region.BoundaryCount = edgeCount;
            if (edgeCount < 3)
                return Reject(region, ref s);
            for (int i = 0; i < edgeCount; i++)
            {
                int v = s.Boundary[region.BoundaryStart + i];
                int to = next[v];
                if (stamp[to] != boundaryMark)
                    return Reject(region, ref s);
                prev[to] = v;
            }
            // Each boundary point is some edge's end exactly once: prev was set once per point.
            for (int i = 0; i < edgeCount; i++)
            {
                int v = s.Boundary[region.BoundaryStart + i];
                if (next[prev[v]] != v)
                    return Reject(region, ref s);
            }
            region.InteriorCount = distinct - edgeCount;
            if (region.InteriorCount > 0)
                for (int i = g0; i < g1 && region.InteriorVertex < 0; i++)
                {
                    int t = order[i];
                    for (int j = 0; j < 3; j++)
                        if (stamp[tri[3 * t + j]] != boundaryMark)
                            region.InteriorVertex = tri[3 * t + j];
                }

            // The plane checked against every point, from the first boundary point.
            float3 origin = p[s.Boundary[region.BoundaryStart]];
            double extent = 0, magnitude = math.cmax(math.abs(origin));
            for (int i = 0; i < distinct; i++)
            {
                float3 q = p[vertices[i]];
                extent = System.Math.Max(extent, System.Math.Abs((double)q.x - origin.x) +
                    System.Math.Abs((double)q.y - origin.y) + System.Math.Abs((double)q.z - origin.z));
            }
            double planeTolerance = 1e-5 * (extent + magnitude);
            for (int i = 0; i < distinct; i++)
            {
                float3 q = p[vertices[i]];
                double d = ((double)q.x - origin.x) * nx + ((double)q.y - origin.y) * ny + ((double)q.z - origin.z) * nz;
                if (System.Math.Abs(d) > planeTolerance)
                    return Reject(region, ref s);
            }

            // A basis of the plane with cross(u, v) = normal, so the region's own winding is counter-clockwise.
            double hx = System.Math.Abs(nx) < 0.9 ? 1 : 0, hy = 1 - hx;
            double ax = hy * nz, ay = -hx * nz, az = hx * ny - hy * nx; // cross((hx, hy, 0), n)
            double al = System.Math.Sqrt(ax * ax + ay * ay + az * az);
            region.Ux = ax / al;
            region.Uy = ay / al;
            region.Uz = az / al;
            region.Vx = ny * region.Uz - nz * region.Uy; // cross(n, u)
            region.Vy = nz * region.Ux - nx * region.Uz;
            region.Vz = nx * region.Uy - ny * region.Ux;
            region.OriginX = origin.x;
            region.OriginY = origin.y;
            region.OriginZ = origin.z;
            region.Extent = extent;
            if (stride > 0 && !AttributesAffine(p, attributes, stride, vertices, distinct, region, ref s))
                return Reject(region, ref s);
            region.Valid = true;
            int* regionOfPtr = regionOf;
            for (int i = 0; i < edgeCount; i++)
                regionOfPtr[s.Boundary[region.BoundaryStart + i]] = index;
            return region;
        }

        // The keys of the region's boundary edges into s.EdgeKeys, sorted: its directed edges whose reverse no triangle
        // of it has. False when a directed edge is used twice (an edge used other than once, or once each way), as a
        // sort of all its edge keys would find. Each vertex's half-edges (s.HalfEdges, by local id: an edge out to w as
        // w + 1, one in from u as -(u + 1)) are read once, its neighbours marked in s.MarkIn and s.MarkOut, so the
        // pass is linear in the triangles whatever the vertices' degrees.
        static bool BoundaryKeys(int* tri, int* order, int g0, int g1, int distinct, ref PlanarMergeScratch s)
        {
            int* local = s.Local.GetUnsafePtr();
            int* vertices = s.RegionVertices.GetUnsafePtr();
            s.HalfEdgeStart.ResizeUninitialized(distinct + 1);
            s.HalfEdges.ResizeUninitialized(6 * (g1 - g0));
            s.MarkIn.ResizeUninitialized(distinct);
            s.MarkOut.ResizeUninitialized(distinct);
            int* start = s.HalfEdgeStart.GetUnsafePtr();
            int* half = s.HalfEdges.GetUnsafePtr();
            int* markIn = s.MarkIn.GetUnsafePtr();
            int* markOut = s.MarkOut.GetUnsafePtr();
            UnsafeUtility.MemClear(start, (long)(distinct + 1) * sizeof(int));
            UnsafeUtility.MemSet(markIn, 0xFF, (long)distinct * sizeof(int));
            UnsafeUtility.MemSet(markOut, 0xFF, (long)distinct * sizeof(int));
            // Every corner has one edge out and one in: two half-edges.
            for (int i = g0; i < g1; i++)
            {
                int t = order[i];
                start[local[tri[3 * t]] + 1] += 2;
                start[local[tri[3 * t + 1]] + 1] += 2;
                start[local[tri[3 * t + 2]] + 1] += 2;
            }
            for (int l = 0; l < distinct; l++)
                start[l + 1] += start[l];
            // Filled with start[l] as the cursor, which ends at l's end (l + 1's start before).
            for (int i = g0; i < g1; i++)
            {
                int t = order[i];
                int la = local[tri[3 * t]], lb = local[tri[3 * t + 1]], lc = local[tri[3 * t + 2]];
                half[start[la]++] = lb + 1;
                half[start[lb]++] = -(la + 1);
                half[start[lb]++] = lc + 1;
                half[start[lc]++] = -(lb + 1);
                half[start[lc]++] = la + 1;
                half[start[la]++] = -(lc + 1);
            }
            s.EdgeKeys.Clear();
            for (int l = 0; l < distinct; l++)
            {
                int begin = l == 0 ? 0 : start[l - 1], end = start[l];
                for (int k = begin; k < end; k++)
                {
                    int h = half[k];
                    if (h >= 0)
                        continue;
                    int u = -h - 1;
                    if (markIn[u] == l)
                        return false;
                    markIn[u] = l;
                }
                for (int k = begin; k < end; k++)
                {
                    int h = half[k];
                    if (h < 0)
                        continue;
                    int w = h - 1;
                    if (markOut[w] == l)
                        return false;
                    markOut[w] = l;
                    if (markIn[w] != l)
                        s.EdgeKeys.Add(PolygonMath.EdgeKey(vertices[l], vertices[w]));
                }
            }
            KeySorter.Sort(s.EdgeKeys, s.Cap.SortTemp, s.Cap.SortCounts);
            return true;
        }

        static PlanarRegion Reject(PlanarRegion region, ref PlanarMergeScratch s)
        {
            s.Boundary.ResizeUninitialized(region.BoundaryStart);
            region.BoundaryCount = 0;
            region.Valid = false;
            return region;
        }

        // The quick test's plane, before any sorting: every point must lie within a loose distance of the plane of
        // the best-shaped of the region's first eight triangles (the one of largest area over its longest side
        // squared, so a sliver's rounded normal is not taken), so a curved surface is ruled out within its first few
        // points. False when none of them has an area.
        static bool RoughPlane(float3* p, int* tri, int* order, int g0, int g1, out float3 normal, out float3 origin,
            out float tolerance)
        {
            normal = default;
            origin = default;
            float scale = 0f, bestShape = 0f;
            for (int i = g0; i < g1 && i < g0 + 8; i++)
            {
                int t = order[i];
                float3 a = p[tri[3 * t]], b = p[tri[3 * t + 1]], c = p[tri[3 * t + 2]];
                float3 n = math.cross(b - a, c - a);
                float len = math.length(n);
                float longest = math.max(math.lengthsq(b - a), math.max(math.lengthsq(c - b), math.lengthsq(a - c)));
                float shape = longest > 0f ? len / longest : 0f;
                if (len > 0f && shape > bestShape)
                {
                    bestShape = shape;
                    normal = n / len;
                    origin = a;
                    scale = math.sqrt(longest) + math.cmax(math.abs(a));
                }
            }
            // Loose on purpose (a tenth of that triangle's longest side plus its coordinates' size): the exact
            // test follows.
            tolerance = 0.1f * scale;
            return bestShape > 0f;
        }

        // False only when the exact plane test of Analyse must fail, whatever boundary point it starts from: the
        // points' spread along the normal is more than twice the largest tolerance that test can have (1e-5 times
        // the region's box size in L1 plus its largest coordinate), with a margin far above double rounding.
        // Curved regions leave here before their edges are sorted.
        static bool WithinSlab(float3* p, int* vertices, int vertexCount, double nx, double ny, double nz)
        {
            double lo = double.MaxValue, hi = double.MinValue, coordinate = 0;
            float3 min = p[vertices[0]], max = min;
            for (int i = 0; i < vertexCount; i++)
            {
                float3 q = p[vertices[i]];
                double d = q.x * nx + q.y * ny + q.z * nz;
                lo = System.Math.Min(lo, d);
                hi = System.Math.Max(hi, d);
                min = math.min(min, q);
                max = math.max(max, q);
            }
            coordinate = math.cmax(math.max(math.abs(min), math.abs(max)));
            double box = ((double)max.x - min.x) + ((double)max.y - min.y) + ((double)max.z - min.z);
            double largestTolerance = 1e-5 * (box + coordinate);
            return !(hi - lo > 2 * largestTolerance + 1e-9 * (box + coordinate));
        }

        // Whether every attribute of the region is the same affine function of the position in its plane (to
        // float rounding), so that any triangulation of its points interpolates the same values.
        static bool AttributesAffine(float3* p, float* attributes, int stride, int* vertices, int vertexCount,
            in PlanarRegion region, ref PlanarMergeScratch s)
        {
            // Three boundary points spanning the region: the origin, the farthest point from it, and the point
            // farthest from the line through both.
            int o = s.Boundary[region.BoundaryStart];
            Point2d po = Project(p[o], region);
            int far = o;
            double best = 0;
            for (int i = 0; i < region.BoundaryCount; i++)
            {
                int v = s.Boundary[region.BoundaryStart + i];
                Point2d q = Project(p[v], region);
                double d = (q.x - po.x) * (q.x - po.x) + (q.y - po.y) * (q.y - po.y);
                if (d > best)
                {
                    best = d;
                    far = v;
                }
            }
            Point2d pa = Project(p[far], region);
            int third = o;
            double area = 0;
            for (int i = 0; i < region.BoundaryCount; i++)
            {
                int v = s.Boundary[region.BoundaryStart + i];
                Point2d q = Project(p[v], region);
                double a2 = System.Math.Abs((pa.x - po.x) * (q.y - po.y) - (pa.y - po.y) * (q.x - po.x));
                if (a2 > area)
                {
                    area = a2;
                    third = v;
                }
            }
            if (!(area > 1e-10 * best))
                return false;
            Point2d pb = Project(p[third], region);
            double det = (pa.x - po.x) * (pb.y - po.y) - (pa.y - po.y) * (pb.x - po.x);
            float* ao = attributes + (long)o * stride, aa = attributes + (long)far * stride, ab = attributes + (long)third * stride;
            for (int i = 0; i < vertexCount; i++)
            {
                int v = vertices[i];
                Point2d q = Project(p[v], region);
                double wa = ((q.x - po.x) * (pb.y - po.y) - (q.y - po.y) * (pb.x - po.x)) / det;
                double wb = ((pa.x - po.x) * (q.y - po.y) - (pa.y - po.y) * (q.x - po.x)) / det;
                double wo = 1 - wa - wb;
                float* av = attributes + (long)v * stride;
                for (int k = 0; k < stride; k++)
                {
                    double expected = wo * ao[k] + wa * aa[k] + wb * ab[k];
                    double size = 1 + System.Math.Max(System.Math.Abs(ao[k]), System.Math.Max(System.Math.Abs(aa[k]), System.Math.Abs(ab[k])));
                    if (!(System.Math.Abs(expected - av[k]) <= 1e-5 * size))
                        return false;
                }
            }
            return true;
        }

        /// <summary>A point in a region's plane frame, in double precision.</summary>
        struct Point2d
        {
            public double x, y;

            public Point2d(double x, double y)
            {
                this.x = x;
                this.y = y;
            }
        }

        static Point2d Project(float3 q, in PlanarRegion region)
        {
            double dx = (double)q.x - region.OriginX, dy = (double)q.y - region.OriginY, dz = (double)q.z - region.OriginZ;
            return new Point2d(dx * region.Ux + dy * region.Uy + dz * region.Uz, dx * region.Vx + dy * region.Vy + dz * region.Vz);
        }
    }
}
