// The exact-position hash (ExactPositionTable, shared by PositionWelder's exact weld, PositionMap and the island
// labelling) spreads the positions meshes are made of over its table: the weld's expected O(1) per position (its
// documented cost) rests on it. Lattices of integer, quarter and tenth coordinates (boxes, voxel and
// CAD meshes) are the hard case: their float bits have long runs of zero low bits.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Analysis
{
    public class ExactPositionTableHashTests
    {
        [Test]
        public void Hash_SpreadsALatticeOverATableOfTwiceItsSize([Values(1f, 0.25f, 0.1f, 0.001f)] float step)
        {
            const int side = 16;
            const int count = side * side * side;
            int buckets = ExactPositionTable.Capacity(count); // load factor at most one half
            var load = new int[buckets];
            int largest = 0;
            for (int i = 0; i < side; i++)
                for (int j = 0; j < side; j++)
                    for (int k = 0; k < side; k++)
                    {
                        uint h = ExactPositionTable.Hash(new float3(i * step, j * step, k * step));
                        int bucket = (int)(h & (buckets - 1));
                        largest = math.max(largest, ++load[bucket]);
                    }
            // A uniform hash puts at most about 7 of 4,096 keys into one of 8,192 buckets; 16 leaves room for any
            // decent hash and fails one that leaves the low bits unmixed (loads of 30 to 160 here).
            Assert.That(largest, Is.LessThanOrEqualTo(16), "most positions in one bucket");
        }

        [Test]
        public void Hash_NegativeAndPositiveZero_HashAlike()
        {
            Assert.That(ExactPositionTable.Hash(new float3(-0f, 1f, 2f)), Is.EqualTo(ExactPositionTable.Hash(new float3(0f, 1f, 2f))));
            Assert.That(ExactPositionTable.Hash(new float3(1f, -0f, 2f)), Is.EqualTo(ExactPositionTable.Hash(new float3(1f, 0f, 2f))));
            Assert.That(ExactPositionTable.Hash(new float3(1f, 2f, -0f)), Is.EqualTo(ExactPositionTable.Hash(new float3(1f, 2f, 0f))));
        }
    }
}
