// The analysis entry points free all their scratch memory: the edge analysis, the weld at tolerance 0 and above it,
// and the mass properties, each checked by the stand-ins' native leak tracker (which Unity's Tests/Core cannot use).
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Support;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.DotNet.Analysis
{
    [LeakChecked]
    public unsafe class AnalysisLeakTests
    {
        [Test]
        public void AnalyzeEdges_FreesItsScratch([Values(0f, 1e-4f)] float weldTolerance)
        {
            MeshBuffers sphere = UvSphereShape.Create(1f, 16, 8, Allocator.Persistent);
            try
            {
                EdgeReport report = MeshStats.AnalyzeEdges(sphere, weldTolerance, Allocator.Persistent);
                Assert.That(report.IsClosedAndOriented, Is.True);
                Assert.That(report.Genus, Is.EqualTo(0));
            }
            finally
            {
                sphere.Dispose();
            }
        }

        [Test]
        public void Weld_FreesItsScratch_InEveryOverload([Values(0f, 0.01f)] float tolerance)
        {
            var positions = new NativeList<float3>(8, Allocator.Persistent);
            var ids = new NativeList<int>(8, Allocator.Persistent);
            NativeArray<int> array = default;
            try
            {
                positions.Add(new float3(0f, 0f, 0f));
                positions.Add(new float3(1f, 0f, 0f));
                positions.Add(new float3(0.005f, 0f, 0f));
                positions.Add(new float3(1f, 0f, 0f));
                int expected = tolerance > 0f ? 2 : 3;

                Assert.That(PositionWelder.Weld(positions, tolerance, ids, Allocator.Persistent), Is.EqualTo(expected));
                array = PositionWelder.Weld(positions, tolerance, Allocator.Persistent, out int unique);
                Assert.That(unique, Is.EqualTo(expected));
                Assert.That(array[3], Is.EqualTo(array[1]));
                var raw = new int[4];
                fixed (int* rawIds = raw)
                    Assert.That(PositionWelder.Weld((float3*)positions.GetUnsafeReadOnlyPtr(), 4, tolerance, rawIds,
                        Allocator.Persistent), Is.EqualTo(expected));
                Assert.That(raw, Is.EqualTo(array.ToArray()));
            }
            finally
            {
                positions.Dispose();
                ids.Dispose();
                if (array.IsCreated) array.Dispose();
            }
        }

        [Test]
        public void MassProperties_FreeTheirScratch()
        {
            MeshBuffers box = BoxShape.Create(new float3(1f, 2f, 3f), Allocator.Persistent);
            try
            {
                MassProperties properties = MassPropertiesCalculator.Compute(box, 10f, 1e-5f, Allocator.Persistent);
                Assert.That(properties.IsFallback, Is.False);
                Assert.That(properties.Volume, Is.EqualTo(6f).Within(1e-4f));
            }
            finally
            {
                box.Dispose();
            }
        }
    }
}
