// One plane cut through the middle of a mesh, timed with BenchmarkDotNet.
using BenchmarkDotNet.Attributes;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Benchmarks
{
    /// <summary>
    /// One <see cref="PlaneCut.Cut"/> of a mesh by an oblique plane through its bounds' centre, caps included,
    /// into reused output and scratch buffers (the steady state of a fracture job). icosphere-5 is the
    /// 20,480-triangle sphere used by other slicers' published figures; stanford-bunny has 69,451 triangles.
    /// </summary>
    [MemoryDiagnoser]
    public class CutBenchmarks
    {
        [Params("icosphere-5", "stanford-bunny.obj", "spot.obj", "rocker-arm.obj")]
        public string Mesh;

        [Params(SplitMode.FourWay, SplitMode.ThreeWay)]
        public SplitMode Split;

        MeshBuffers m_Input;
        MeshBuffers m_Positive;
        MeshBuffers m_Negative;
        CutScratch m_Scratch;
        CutPlane m_Plane;
        CutOptions m_Options;

        [GlobalSetup]
        public void Setup()
        {
            m_Input = BenchmarkMeshes.Load(Mesh);
            m_Positive = new MeshBuffers(m_Input.Layout, 16, 16, 2, Allocator.Persistent);
            m_Negative = new MeshBuffers(m_Input.Layout, 16, 16, 2, Allocator.Persistent);
            m_Scratch = new CutScratch(Allocator.Persistent);
            var bounds = MeshStats.Bounds(m_Input);
            m_Plane = CutPlane.FromPointNormal(bounds.Center, math.normalize(new float3(0.3f, 1f, 0.2f)));
            m_Options = CutOptions.Default;
            m_Options.Split = Split;
            m_Options.GenerateCaps = System.Environment.GetEnvironmentVariable("BENCH_NO_CAPS") != "1";
            Cut();
        }

        [Benchmark]
        public int Cut()
        {
            var result = PlaneCut.Cut(m_Input, m_Plane, m_Options, ref m_Positive, ref m_Negative, ref m_Scratch);
            return result.CapTriangleCount;
        }

        [GlobalCleanup]
        public void Cleanup()
        {
            m_Input.Dispose();
            m_Positive.Dispose();
            m_Negative.Dispose();
            m_Scratch.Dispose();
        }
    }
}
