// CapZOrder: the box test and the jump to the next code in a box (BIGMIN) that the ear test's search relies on,
// checked against a walk over every code of the z-range.
using NUnit.Framework;
using RealtimeDestruction.Core;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    public class CapZOrderTests
    {
        static uint Interleave(uint v)
        {
            uint result = 0;
            for (int bit = 0; bit < 16; bit++)
                result |= ((v >> bit) & 1u) << (2 * bit);
            return result;
        }

        static uint Code(uint x, uint y) => Interleave(x) | (Interleave(y) << 1);

        [Test]
        public void InBox_IsTrueExactlyForCodesOfPointsInTheBox()
        {
            uint zMin = Code(3, 5), zMax = Code(9, 12);
            for (uint x = 0; x < 16; x++)
                for (uint y = 0; y < 16; y++)
                {
                    bool inside = x >= 3 && x <= 9 && y >= 5 && y <= 12;
                    Assert.That(CapZOrder.InBox(Code(x, y), zMin, zMax), Is.EqualTo(inside), "point " + x + ", " + y);
                }
        }

        [Test]
        public void NextInBox_IsTheSmallestLargerCodeInTheBox_ForEveryCodeOutsideIt()
        {
            var random = new System.Random(7);
            int checkedCodes = 0;
            for (int box = 0; box < 300; box++)
            {
                uint x0 = (uint)random.Next(40), y0 = (uint)random.Next(40);
                uint x1 = x0 + (uint)random.Next(24), y1 = y0 + (uint)random.Next(24);
                uint zMin = Code(x0, y0), zMax = Code(x1, y1);
                for (uint code = zMin; code <= zMax; code++)
                {
                    if (CapZOrder.InBox(code, zMin, zMax))
                        continue;
                    uint expected = code + 1;
                    while (!CapZOrder.InBox(expected, zMin, zMax))
                        expected++;
                    Assert.That(CapZOrder.NextInBox(code, zMin, zMax), Is.EqualTo(expected),
                        "code " + code + " in the range of box (" + x0 + ", " + y0 + ") to (" + x1 + ", " + y1 + ")");
                    checkedCodes++;
                }
            }
            Assert.That(checkedCodes, Is.GreaterThan(1000));
        }
    }
}
