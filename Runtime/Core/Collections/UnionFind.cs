// Union-find (disjoint sets) over int arrays the caller owns, in the two forms the kernels use.
namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Disjoint sets over a caller-owned array <c>parent</c> of one int per element, with path halving (every visited
    /// element skips to its grandparent). Two forms, by what a root holds:
    /// <list type="bullet">
    /// <item>Lowest-index form (<see cref="Find(int*, int, int)"/>, <see cref="UnionByLowestIndex"/>): a root is its own
    /// parent, start with parent[i] = i; a set's root is its lowest element, so parent[i] &lt;= i throughout and a
    /// set's root is the same whatever the order of the unions (the welders number clusters by it).</item>
    /// <item>Sized form (<see cref="FindSized"/>, <see cref="LinkBySize"/>, <see cref="UnionBySize"/>): a root holds
    /// -(its set's size), start with every element -1; the smaller set goes under the larger, which bounds the
    /// paths for the island labelling's long chains of unions.</item>
    /// </list>
    /// Burst-compatible; indices are checked under ENABLE_UNITY_COLLECTIONS_CHECKS only (<see cref="KernelChecks"/>).
    /// </summary>
    internal static unsafe class UnionFind
    {
        /// <summary>The root of <paramref name="i"/>'s set in the lowest-index form, over <paramref name="count"/>
        /// elements (the count only bounds the checks).</summary>
        public static int Find(int* parent, int count, int i)
        {
            KernelChecks.Index(i, count);
            int steps = count;
            while (parent[i] != i)
            {
                KernelChecks.Step(ref steps);
                int p = parent[i];
                KernelChecks.Index(p, count);
                int grand = parent[p];
                KernelChecks.Index(grand, count);
                parent[i] = grand;
                i = grand;
            }
            return i;
        }

        /// <summary>Joins the sets of <paramref name="a"/> and <paramref name="b"/> in the lowest-index form, over
        /// <paramref name="count"/> elements: the lower of the two roots becomes the root of both.</summary>
        public static void UnionByLowestIndex(int* parent, int count, int a, int b)
        {
            int ra = Find(parent, count, a);
            int rb = Find(parent, count, b);
            if (ra == rb)
                return;
            if (ra < rb)
                parent[rb] = ra;
            else
                parent[ra] = rb;
        }

        /// <summary>The root of <paramref name="i"/>'s set in the sized form, over <paramref name="count"/>
        /// elements.</summary>
        public static int FindSized(int* parent, int count, int i)
        {
            KernelChecks.Index(i, count);
            int steps = count;
            while (parent[i] >= 0)
            {
                KernelChecks.Step(ref steps);
                int p = parent[i];
                KernelChecks.Index(p, count);
                int grand = parent[p];
                if (grand < 0)
                    return p;
                parent[i] = grand;
                i = grand;
            }
            return i;
        }

        /// <summary>Joins the sets of the roots <paramref name="a"/> and <paramref name="b"/> (a != b) in the sized
        /// form and returns the new root: the root of the larger set (of equal sizes, <paramref name="a"/>).</summary>
        public static int LinkBySize(int* parent, int count, int a, int b)
        {
            KernelChecks.Index(a, count);
            KernelChecks.Index(b, count);
            if (parent[a] > parent[b])
            {
                int t = a;
                a = b;
                b = t;
            }
            parent[a] += parent[b];
            parent[b] = a;
            return a;
        }

        /// <summary>Joins the sets of <paramref name="a"/> and <paramref name="b"/> in the sized form; false when they
        /// were one set already.</summary>
        public static bool UnionBySize(int* parent, int count, int a, int b)
        {
            a = FindSized(parent, count, a);
            b = FindSized(parent, count, b);
            if (a == b)
                return false;
            LinkBySize(parent, count, a, b);
            return true;
        }
    }
}
