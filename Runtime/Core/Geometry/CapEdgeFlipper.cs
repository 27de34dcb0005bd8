// Improves an ear-clipped cap by Lawson edge flips, so nearly flat boundary runs do not leave slivers.
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Makes a triangulation of a polygon locally Delaunay by flipping interior edges (Lawson 1977): an edge
    /// shared by triangles (u, v, w) and (v, u, x) is replaced by (w, x) when x lies inside the circumcircle of
    /// (u, v, w) and the quad u-x-v-w is convex. Boundary edges (used once) are never flipped, so the polygon
    /// and its holes stay exactly as they were: the result is the constrained Delaunay triangulation of the
    /// same points, whose smallest angles are as large as the boundary allows. The topology stays a valid
    /// triangulation after every flip, so watertightness never depends on it. Bounded work.
    /// </summary>
    internal static unsafe class CapEdgeFlipper
    {
        static ulong Directed(int a, int b) => ((ulong)(uint)a << 32) | (uint)b;

        /// <summary>Flips among triangles [<paramref name="first"/>, end) of <paramref name="triangles"/>
        /// (counter-clockwise in the frame where <paramref name="sign"/> folds the winding).</summary>
        public static void Improve(NativeList<int3> triangles, int first, float2* p, double sign, ref EdgeMap edges,
            ref NativeList<int> stack)
        {
            int count = triangles.Length - first;
            if (count < 2)
                return;
            int3* t = triangles.GetUnsafePtr() + first;
            edges.Reset(count * 3);
            for (int i = 0; i < count; i++)
            {
                edges.GetOrAdd(Directed(t[i].x, t[i].y), i, out _);
                edges.GetOrAdd(Directed(t[i].y, t[i].z), i, out _);
                edges.GetOrAdd(Directed(t[i].z, t[i].x), i, out _);
            }
            stack.Clear();
            for (int i = 0; i < count; i++)
            {
                stack.Add(t[i].x); stack.Add(t[i].y);
                stack.Add(t[i].y); stack.Add(t[i].z);
                stack.Add(t[i].z); stack.Add(t[i].x);
            }
            int budget = 16 * count + 64;
            while (stack.Length >= 2 && budget-- > 0)
            {
                int v = stack[stack.Length - 1];
                int u = stack[stack.Length - 2];
                stack.ResizeUninitialized(stack.Length - 2);
                if (!edges.TryGetValue(Directed(u, v), out int t1) || t1 < 0)
                    continue;
                if (!edges.TryGetValue(Directed(v, u), out int t2) || t2 < 0)
                    continue;
                int w = Opposite(t[t1], u, v);
                int x = Opposite(t[t2], v, u);
                if (w < 0 || x < 0 || w == x)
                    continue;
                float2 pu = F(p, u, sign), pv = F(p, v, sign), pw = F(p, w, sign), px = F(p, x, sign);
                // Convex quad u, x, v, w (counter-clockwise): the new diagonal w-x must split it into two
                // counter-clockwise triangles.
                if (CapTriangulator.Orient(pu, px, pw) <= 0 || CapTriangulator.Orient(px, pv, pw) <= 0)
                    continue;
                if (InCircle(pu, pv, pw, px) <= 0)
                    continue;
                t[t1] = new int3(u, x, w);
                t[t2] = new int3(x, v, w);
                edges.Set(Directed(u, v), -1);
                edges.Set(Directed(v, u), -1);
                edges.Set(Directed(u, x), t1);
                edges.Set(Directed(x, w), t1);
                edges.Set(Directed(w, u), t1);
                edges.Set(Directed(x, v), t2);
                edges.Set(Directed(v, w), t2);
                edges.Set(Directed(w, x), t2);
                stack.Add(u); stack.Add(x);
                stack.Add(x); stack.Add(v);
                stack.Add(v); stack.Add(w);
                stack.Add(w); stack.Add(u);
            }
        }

        static int Opposite(int3 tri, int a, int b)
        {
            if (tri.x == a && tri.y == b) return tri.z;
            if (tri.y == a && tri.z == b) return tri.x;
            if (tri.z == a && tri.x == b) return tri.y;
            return -1;
        }

        static float2 F(float2* p, int i, double sign)
        {
            float2 q = p[i];
            return sign < 0 ? new float2(q.x, -q.y) : q;
        }

        // Positive when d lies inside the circle through the counter-clockwise triangle (a, b, c).
        static double InCircle(float2 a, float2 b, float2 c, float2 d)
        {
            double adx = (double)a.x - d.x, ady = (double)a.y - d.y;
            double bdx = (double)b.x - d.x, bdy = (double)b.y - d.y;
            double cdx = (double)c.x - d.x, cdy = (double)c.y - d.y;
            double ad = adx * adx + ady * ady, bd = bdx * bdx + bdy * bdy, cd = cdx * cdx + cdy * cdy;
            return adx * (bdy * cd - bd * cdy) - ady * (bdx * cd - bd * cdx) + ad * (bdx * cdy - bdy * cdx);
        }
    }
}
