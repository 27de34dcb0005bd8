// The ring of nodes CapEarClipper clips: its links, its reflex corners in z-order, and the ear test.
using System.Runtime.CompilerServices;
using Unity.Collections;
using Unity.Mathematics;
using static RealtimeDestruction.Core.PolygonMath;

namespace RealtimeDestruction.Core
{
    /// <summary>A cap ring (the node lists of <see cref="CapScratch"/>) in the working frame, with one flag per node
    /// where its corner is reflex or flat (the only corners that can lie inside an ear of a simple ring) and those
    /// corners in z-order (<see cref="CapZOrder"/>), sorted again whenever a corner turns reflex.</summary>
    internal unsafe struct CapRing
    {
        public int* Point;
        public int* Prev;
        public int* Next;
        public float2* P;
        public double Sign;
        public byte* Reflex;
        public int ReflexCount;
        public CapZOrder Z;
        public bool ZBuilt;
        // Some corner turned reflex since the z-order was sorted.
        public bool Dirty;

        /// <summary>The ear test's outcomes: a strict ear, an ear only the relaxed test takes (a sliver, or a
        /// reflex corner on its edge), no ear.</summary>
        public const int Strict = 0, Relaxed = 1, None = 2;

        // EarLevel steps over up to k_StepsBeforeJump - 1 entries in a row outside the ear's box one by one, and jumps
        // at the next: a step costs far less than a jump's search, and most runs outside the box are short.
        const int k_StepsBeforeJump = 16;

        public float2 At(int node) => Working(P, Point, node, Sign);

        /// <summary>Flags every corner of the ring from <paramref name="start"/> (reflex or flat: 1).</summary>
        public void FlagReflex(int start, int remaining)
        {
            ReflexCount = 0;
            int node = start;
            for (int i = 0; i < remaining; i++, node = Next[node])
            {
                Reflex[node] = IsReflex(node) ? (byte)1 : (byte)0;
                ReflexCount += Reflex[node];
            }
            Dirty = true;
        }

        /// <summary>Sorts the reflex corners in z-order when some are not in it; <paramref name="from"/>: a node of
        /// the ring.</summary>
        public void EnsureZOrder(ref CapScratch cap, int from, int remaining)
        {
            if (ReflexCount == 0 || !Dirty)
                return;
            if (!ZBuilt)
                Z = CapZOrder.Frame(from, remaining, Point, Next, P, Sign);
            Z.SortReflex(ref cap, from, remaining, Point, Next, P, Sign, Reflex);
            ZBuilt = true;
            Dirty = false;
        }

        /// <summary>Whether node n's corner is reflex or flat.</summary>
        public bool IsReflex(int n) => !(Orient(At(Prev[n]), At(n), At(Next[n])) > 0);

        /// <summary>Takes the triangle (previous, ear, next) and the ear out of the ring. Returns which neighbours'
        /// corners changed: bit 0 the previous one turned reflex, bit 1 the next one; bit 2 the previous one turned
        /// convex, bit 3 the next one.</summary>
        public int ClipEar(int ear, NativeList<int3> triangles)
        {
            int a = Prev[ear], c = Next[ear];
            triangles.Add(new int3(Point[a], Point[ear], Point[c]));
            Next[a] = c;
            Prev[c] = a;
            ReflexCount -= Reflex[ear];
            Reflex[ear] = 0;
            int changeA = UpdateReflex(a), changeC = UpdateReflex(c);
            ReflexCount += changeA + changeC;
            int turned = (changeA > 0 ? 1 : 0) | (changeC > 0 ? 2 : 0) | (changeA < 0 ? 4 : 0) | (changeC < 0 ? 8 : 0);
            Dirty |= (turned & 3) != 0;
            // Once most sorted entries are stale the searches would mostly skip them: they are dropped (each
            // compaction at least halves the entries, so this costs O(n) over the ring).
            if (ZBuilt && !Dirty && 2 * ReflexCount < Z.Count)
                Z.Compact(Reflex);
            return turned;
        }

        // Recomputes node n's reflex flag after a neighbour was clipped; returns the change of the reflex count.
        int UpdateReflex(int n)
        {
            byte now = IsReflex(n) ? (byte)1 : (byte)0;
            int change = now - Reflex[n];
            Reflex[n] = now;
            return change;
        }

        /// <summary>The ear test of node <paramref name="ear"/> (the z-order must be current, EnsureZOrder):
        /// <see cref="Strict"/> when its corner is convex, not a sliver (height at least 1e-6 of the longest side)
        /// and no reflex corner lies in or on the triangle; <see cref="Relaxed"/> when the corner is convex and no
        /// reflex corner lies strictly inside; else <see cref="None"/>. <paramref name="blocker"/>: for None the reflex
        /// corner found inside (-1 when the corner itself is not convex), for Relaxed the first reflex corner found on
        /// the ear's boundary (-1 when only the sliver test relaxed it), for Strict -1.</summary>
        // Kept out of line: inlined into the clipping loops, it makes the .NET JIT's code for those loops about twice as
        // slow on large caps; one call per ear test costs little.
        [MethodImpl(MethodImplOptions.NoInlining)]
        public int EarLevel(int ear, double areaEpsilon, out int blocker)
        {
            blocker = -1;
            int ia = Prev[ear], ic = Next[ear];
            float2 a = At(ia), b = At(ear), c = At(ic);
            double o = Orient(a, b, c);
            if (o <= areaEpsilon)
                return None;
            // A nearly flat corner is left for a later, better-shaped triangle instead of a near-zero-area one.
            double longest = math.max(math.lengthsq(b - a), math.max(math.lengthsq(c - b), math.lengthsq(a - c)));
            bool sliver = o * o < 1e-12 * longest * longest;
            int level = sliver ? Relaxed : Strict;
            if (ReflexCount == 0)
                return level;
            int onEdge = -1;
            int pa = Point[ia], pb = Point[ear], pc = Point[ic];
            // Only reflex corners inside the ear's bounding box can block it; in z-order their codes lie between
            // those of the box's corners, found by binary search in the sorted reflex corners.
            uint minZ = Z.Code(math.min(a, math.min(b, c)));
            uint maxZ = Z.Code(math.max(a, math.max(b, c)));
            // Entries of the z-range outside the box are passed over: a corner there lies outside the ear's box, so
            // it cannot lie in the ear. A few in a row are stepped over; a longer stretch is jumped over
            // (CapZOrder.NextInBox, then a search from the entry on), which costs more than a step.
            int outside = 0;
            for (int i = Z.LowerBound(minZ); i < Z.Count;)
            {
                ulong entry = Z.Sorted[i];
                uint code = (uint)(entry >> 32);
                if (code > maxZ)
                    break;
                if (!CapZOrder.InBox(code, minZ, maxZ))
                {
                    if (++outside < k_StepsBeforeJump)
                        i++;
                    else
                    {
                        outside = 0;
                        i = Z.SearchFrom(CapZOrder.NextInBox(code, minZ, maxZ), i + 1);
                    }
                    continue;
                }
                outside = 0;
                int n = (int)(entry & 0xFFFFFFFFu);
                i++;
                if (Reflex[n] == 0)
                    continue;
                int inside = Inside(n, a, b, c, pa, pb, pc);
                if (inside == 2)
                {
                    blocker = n;
                    return None;
                }
                if (inside == 1 && onEdge < 0)
                {
                    onEdge = n;
                    level = Relaxed;
                }
            }
            if (!sliver)
                blocker = onEdge;
            return level;
        }

        // Whether node n lies strictly inside the ear (a, b, c) (2), on its boundary (1) or outside (0); nodes at
        // the ear's own points (bridge duplicates) do not count.
        int Inside(int n, float2 a, float2 b, float2 c, int pa, int pb, int pc)
        {
            int pn = Point[n];
            if (pn == pa || pn == pb || pn == pc)
                return 0;
            float2 q = At(n);
            double o1 = Orient(a, b, q), o2 = Orient(b, c, q), o3 = Orient(c, a, q);
            if (o1 > 0 && o2 > 0 && o3 > 0)
                return 2;
            return o1 >= 0 && o2 >= 0 && o3 >= 0 ? 1 : 0;
        }

        /// <summary>The ring's most convex corner (largest orientation), for the forced clip.</summary>
        public int MostConvex(int start, int remaining)
        {
            int best = start;
            double bestArea = double.NegativeInfinity;
            int n = start;
            for (int i = 0; i < remaining; i++)
            {
                double o = Orient(At(Prev[n]), At(n), At(Next[n]));
                if (o > bestArea)
                {
                    bestArea = o;
                    best = n;
                }
                n = Next[n];
            }
            return best;
        }
    }
}
