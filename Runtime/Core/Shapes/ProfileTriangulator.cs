// Ear-clipping triangulation of a small simple polygon (the caps of the procedural prisms).
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Triangulates a simple polygon (no self-intersections, no holes, no repeated points) by ear clipping,
    /// O(n^2) to O(n^3): meant for prism profiles of a few dozen points, not for cut caps.
    /// </summary>
    internal static unsafe class ProfileTriangulator
    {
        /// <summary>Twice the signed area (shoelace): positive for a counter-clockwise polygon.</summary>
        public static double SignedDoubleArea(float2* points, int count)
        {
            double sum = 0.0;
            for (int i = 0; i < count; i++)
            {
                float2 a = points[i], b = points[(i + 1) % count];
                sum += (double)a.x * b.y - (double)b.x * a.y;
            }
            return sum;
        }

        /// <summary>
        /// Writes count - 2 counter-clockwise triangles (3 indices each into <paramref name="points"/>) to
        /// <paramref name="triangles"/>, for a counter-clockwise polygon. <paramref name="prev"/> and
        /// <paramref name="next"/> are scratch of <paramref name="count"/> ints. Returns false when no ear can be
        /// found (the polygon is not simple).
        /// </summary>
        public static bool Triangulate(float2* points, int count, int* triangles, int* prev, int* next)
        {
            for (int i = 0; i < count; i++)
            {
                prev[i] = (i + count - 1) % count;
                next[i] = (i + 1) % count;
            }
            int remaining = count, written = 0, current = 0, misses = 0;
            while (remaining > 3)
            {
                int a = prev[current], c = next[current];
                if (IsEar(points, a, current, c, next))
                {
                    triangles[written++] = a;
                    triangles[written++] = current;
                    triangles[written++] = c;
                    next[a] = c;
                    prev[c] = a;
                    remaining--;
                    current = c;
                    misses = 0;
                }
                else
                {
                    current = next[current];
                    if (++misses > remaining)
                        return false;
                }
            }
            triangles[written++] = prev[current];
            triangles[written++] = current;
            triangles[written] = next[current];
            return true;
        }

        static double Cross(float2 o, float2 a, float2 b)
        {
            return ((double)a.x - o.x) * ((double)b.y - o.y) - ((double)a.y - o.y) * ((double)b.x - o.x);
        }

        // (a, b, c) is an ear when b is strictly convex and no other remaining vertex lies inside the triangle
        // or on its boundary (a vertex on the diagonal a-c would leave a T-junction in the cap).
        static bool IsEar(float2* p, int a, int b, int c, int* next)
        {
            if (Cross(p[a], p[b], p[c]) <= 0.0)
                return false;
            for (int r = next[c]; r != a; r = next[r])
            {
                if (Cross(p[a], p[b], p[r]) >= 0.0 && Cross(p[b], p[c], p[r]) >= 0.0 &&
                    Cross(p[c], p[a], p[r]) >= 0.0)
                    return false;
            }
            return true;
        }
    }
}
