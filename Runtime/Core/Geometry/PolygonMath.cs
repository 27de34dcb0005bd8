// The 2D predicates and edge keys the cap and planar-region code share: orientation, in-circle, the mirrored
// working frame and directed or undirected edge keys.
using System.Runtime.CompilerServices;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>Exact-enough 2D predicates (double precision on float inputs) and edge keys, in one place for
    /// <see cref="CapTriangulator"/>, <see cref="CapEarClipper"/>, <see cref="CapEdgeFlipper"/> and
    /// <see cref="PlanarRegionMerger"/>.</summary>
    internal static unsafe class PolygonMath
    {
        /// <summary>Twice the signed area of (a, b, c): positive when c is left of a to b.</summary>
        public static double Orient(float2 a, float2 b, float2 c)
        {
            return ((double)b.x - a.x) * ((double)c.y - a.y) - ((double)b.y - a.y) * ((double)c.x - a.x);
        }

        // Positive when d lies inside the circle through the counter-clockwise triangle (a, b, c). Inlined: called once
        // per tested edge in the Lawson flips' loop, whose four points the .NET JIT otherwise passes through memory.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double InCircle(float2 a, float2 b, float2 c, float2 d)
        {
            double adx = (double)a.x - d.x, ady = (double)a.y - d.y;
            double bdx = (double)b.x - d.x, bdy = (double)b.y - d.y;
            double cdx = (double)c.x - d.x, cdy = (double)c.y - d.y;
            double ad = adx * adx + ady * ady, bd = bdx * bdx + bdy * bdy, cd = cdx * cdx + cdy * cdy;
            return adx * (bdy * cd - bd * cdy) - ady * (bdx * cd - bd * cdx) + ad * (bdx * cdy - bdy * cdx);
        }

        /// <summary>Point <paramref name="i"/> in the working frame: y mirrored when <paramref name="sign"/> is
        /// negative (inverted loops), so outer rings run counter-clockwise.</summary>
        public static float2 Mirrored(float2* p, int i, double sign)
        {
            float2 q = p[i];
            return sign < 0 ? new float2(q.x, -q.y) : q;
        }

        /// <summary>The point of ring node <paramref name="node"/> in the working frame.</summary>
        public static float2 Working(float2* p, int* point, int node, double sign) => Mirrored(p, point[node], sign);

        /// <summary>A directed edge a -> b as a hash key.</summary>
        public static ulong Directed(int a, int b) => ((ulong)(uint)a << 32) | (uint)b;

        /// <summary>An undirected edge with the direction it was used in: (min << 32) | (max << 1) | (from > to), so
        /// sorting puts both uses of an edge side by side.</summary>
        public static ulong EdgeKey(int from, int to)
        {
            int lo = math.min(from, to), hi = math.max(from, to);
            return ((ulong)(uint)lo << 32) | ((ulong)(uint)hi << 1) | (from > to ? 1ul : 0ul);
        }

        /// <summary>The directed edge an <see cref="EdgeKey"/> was made from.</summary>
        public static void EdgeOfKey(ulong key, out int from, out int to)
        {
            int lo = (int)(key >> 32), hi = (int)((key >> 1) & 0x7FFFFFFFu);
            bool down = (key & 1ul) != 0;
            from = down ? hi : lo;
            to = down ? lo : hi;
        }
    }
}
