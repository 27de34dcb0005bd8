// The triangle-count ladder: one cut and a whole fracture into 32 pieces of subdivided spheres from 1,280 to
// 1,310,720 triangles, so the scaling exponent can be fitted (DotNet~/BenchmarkReport does the fit and the plot).
using System.Collections.Concurrent;
using System.Globalization;
using BenchmarkDotNet.Attributes;
using BenchmarkDotNet.Columns;
using BenchmarkDotNet.Configs;
using BenchmarkDotNet.Reports;
using BenchmarkDotNet.Running;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Benchmarks
{
    /// <summary>
    /// Icosphere levels 3 to 8 (20·4^level triangles: 1,280, 5,120, 20,480, 81,920, 327,680, 1,310,720). Two
    /// benchmarks per level: <see cref="OneCut"/>, the same cut as <see cref="CutBenchmarks"/> (oblique plane
    /// through the centre, four-way split, caps, reused buffers), and <see cref="Fracture32"/>, the same whole
    /// fracture as <see cref="FractureBenchmarks"/> with 5 generations (32 pieces). The iteration counts are cut
    /// down so the 1M-triangle cases stay within seconds; the Pieces column gives the pieces each made.
    /// </summary>
    [MemoryDiagnoser]
    [WarmupCount(3)]
    [IterationCount(10)]
    [Config(typeof(LadderConfig))]
    public class LadderBenchmarks
    {
        /// <summary>Pieces made by each case, recorded at setup: key "Method/Level". The run is in-process, so
        /// the summary's <see cref="PiecesColumn"/> reads them from here.</summary>
        internal static readonly ConcurrentDictionary<string, int> Pieces = new ConcurrentDictionary<string, int>();

        [Params(3, 4, 5, 6, 7, 8)]
        public int Level;

        MeshBuffers m_Input;
        MeshBuffers m_Positive;
        MeshBuffers m_Negative;
        CutScratch m_Scratch;
        CutPlane m_Plane;
        CutOptions m_Options;
        FractureOperation m_Operation;
        FractureSettings m_Settings;

        [GlobalSetup(Target = nameof(OneCut))]
        public void SetupCut()
        {
            m_Input = IcosphereShape.Create(1f, Level, Allocator.Persistent);
            m_Positive = new MeshBuffers(m_Input.Layout, 16, 16, 2, Allocator.Persistent);
            m_Negative = new MeshBuffers(m_Input.Layout, 16, 16, 2, Allocator.Persistent);
            m_Scratch = new CutScratch(Allocator.Persistent);
            var bounds = MeshStats.Bounds(m_Input);
            m_Plane = CutPlane.FromPointNormal(bounds.Center, math.normalize(new float3(0.3f, 1f, 0.2f)));
            m_Options = CutOptions.Default;
            m_Options.Split = SplitMode.FourWay;
            m_Options.GenerateCaps = true;
            OneCut();
            int pieces = (m_Positive.IndexCount > 0 ? 1 : 0) + (m_Negative.IndexCount > 0 ? 1 : 0);
            Pieces[nameof(OneCut) + "/" + Level.ToString(CultureInfo.InvariantCulture)] = pieces;
        }

        [GlobalSetup(Target = nameof(Fracture32))]
        public void SetupFracture()
        {
            m_Input = IcosphereShape.Create(1f, Level, Allocator.Persistent);
            var bounds = MeshStats.Bounds(m_Input);
            m_Settings = FractureSettings.Default;
            m_Settings.Generations = 5;
            m_Settings.Seed = 1;
            m_Settings.ImpactPoint = new float3(bounds.Center.x, bounds.Max.y, bounds.Center.z);
            m_Settings.ImpactDirection = new float3(0f, -1f, 0f);
            m_Operation = new FractureOperation();
            int pieces = Fracture32();
            Pieces[nameof(Fracture32) + "/" + Level.ToString(CultureInfo.InvariantCulture)] = pieces;
        }

        /// <summary>One plane cut of the sphere, caps included; returns the cap triangles.</summary>
        [Benchmark]
        public int OneCut()
        {
            var result = PlaneCut.Cut(m_Input, m_Plane, m_Options, ref m_Positive, ref m_Negative, ref m_Scratch);
            return result.CapTriangleCount;
        }

        /// <summary>A whole fracture, 5 generations, islands and mass properties included, read in place as the
        /// Destructible component reads it; returns the pieces.</summary>
        [Benchmark]
        public int Fracture32()
        {
            m_Operation.Schedule(m_Input, m_Settings);
            return m_Operation.CompleteInPlace().Count;
        }

        [GlobalCleanup(Target = nameof(OneCut))]
        public void CleanupCut()
        {
            m_Input.Dispose();
            m_Positive.Dispose();
            m_Negative.Dispose();
            m_Scratch.Dispose();
        }

        [GlobalCleanup(Target = nameof(Fracture32))]
        public void CleanupFracture()
        {
            m_Operation.Dispose();
            m_Input.Dispose();
        }

        sealed class LadderConfig : ManualConfig
        {
            public LadderConfig()
            {
                AddColumn(new PiecesColumn());
                AddColumn(new TrianglesColumn());
            }
        }

        /// <summary>The pieces the case made (2 for a cut that leaves both halves non-empty).</summary>
        sealed class PiecesColumn : IColumn
        {
            public string Id => "LadderPieces";
            public string ColumnName => "Pieces";
            public bool AlwaysShow => true;
            public ColumnCategory Category => ColumnCategory.Custom;
            public int PriorityInCategory => 0;
            public bool IsNumeric => true;
            public UnitType UnitType => UnitType.Dimensionless;
            public string Legend => "Pieces the case made";
            public bool IsAvailable(Summary summary) => true;
            public bool IsDefault(Summary summary, BenchmarkCase benchmarkCase) => false;
            public string GetValue(Summary summary, BenchmarkCase benchmarkCase) => GetValue(summary, benchmarkCase, summary.Style);

            public string GetValue(Summary summary, BenchmarkCase benchmarkCase, SummaryStyle style)
            {
                string key = benchmarkCase.Descriptor.WorkloadMethod.Name + "/"
                    + System.Convert.ToString(benchmarkCase.Parameters["Level"], CultureInfo.InvariantCulture);
                return Pieces.TryGetValue(key, out int pieces) ? pieces.ToString(CultureInfo.InvariantCulture) : "?";
            }
        }

        /// <summary>The sphere's triangle count, 20·4^level.</summary>
        sealed class TrianglesColumn : IColumn
        {
            public string Id => "LadderTriangles";
            public string ColumnName => "Triangles";
            public bool AlwaysShow => true;
            public ColumnCategory Category => ColumnCategory.Custom;
            public int PriorityInCategory => 1;
            public bool IsNumeric => true;
            public UnitType UnitType => UnitType.Dimensionless;
            public string Legend => "Triangles of the input sphere";
            public bool IsAvailable(Summary summary) => true;
            public bool IsDefault(Summary summary, BenchmarkCase benchmarkCase) => false;
            public string GetValue(Summary summary, BenchmarkCase benchmarkCase) => GetValue(summary, benchmarkCase, summary.Style);

            public string GetValue(Summary summary, BenchmarkCase benchmarkCase, SummaryStyle style)
            {
                int level = System.Convert.ToInt32(benchmarkCase.Parameters["Level"], CultureInfo.InvariantCulture);
                return IcosphereShape.TriangleCount(level).ToString(CultureInfo.InvariantCulture);
            }
        }
    }
}
