using System;
using NUnit.Framework;
using Unity.Mathematics;
using Random = Unity.Mathematics.Random;

namespace RealtimeDestruction.Tests.StandIns.Mathematics
{
    // The real Random throws ArgumentException from its [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
    // checks; the .NET build defines that symbol, as the Unity editor does.
    public class RandomChecksTests
    {
        [Test]
        public void Constructor_SeedZero_Throws()
        {
            Assert.Throws<ArgumentException>(() => new Random(0u));
        }

        [Test]
        public void InitState_SeedZero_Throws()
        {
            var r = new Random(1u);
            Assert.Throws<ArgumentException>(() => r.InitState(0u));
        }

        [Test]
        public void DefaultStruct_Draw_Throws()
        {
            var r = default(Random);
            Assert.Throws<ArgumentException>(() => r.NextUInt());
        }

        [Test]
        public void CreateFromIndex_MaxValue_Throws()
        {
            Assert.Throws<ArgumentException>(() => Random.CreateFromIndex(uint.MaxValue));
        }

        [Test]
        public void NextInt_MinGreaterThanMax_Throws()
        {
            var r = new Random(1u);
            Assert.Throws<ArgumentException>(() => r.NextInt(5, 4));
        }
    }
}
