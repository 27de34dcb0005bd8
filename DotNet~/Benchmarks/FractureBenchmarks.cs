// Whole fractures (every generation, islands and mass properties included), timed with BenchmarkDotNet.
using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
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
    /// <see cref="FractureOperation"/> scheduled on the job system and completed, reused between iterations
    /// (its buffers stay warm, as they do for any operation kept for reuse), with the default settings: impact at
    /// the top centre, four-way split, caps. Generations 5 and 6 give up to 32 and 64 pieces before islands.
    /// Set BENCH_ALL_CORES=1 so the job workers get both cores, and BENCH_MESHES (comma-separated) to time only
    /// some of the meshes. The Output triangles column gives the pieces' total triangle count (exact, recorded at
    /// setup).
    /// </summary>
    [MemoryDiagnoser]
    [Config(typeof(FractureConfig))]
    public class FractureBenchmarks
    {
        /// <summary>Output triangles of each case, recorded at setup: key "Mesh/Generations". The run is in-process,
        /// so the summary's column reads them from here.</summary>
        internal static readonly ConcurrentDictionary<string, int> OutputTriangles = new ConcurrentDictionary<string, int>();

        [ParamsSource(nameof(Meshes))]
        public string Mesh;

        /// <summary>The meshes timed: BENCH_MESHES when set, else the bunny, spot and icosphere-5.</summary>
        public static IEnumerable<string> Meshes =>
            Environment.GetEnvironmentVariable("BENCH_MESHES") is string chosen && chosen.Length > 0
                ? chosen.Split(',')
                : new[] { "stanford-bunny.obj", "spot.obj", "icosphere-5" };

        [Params(5, 6)]
        public int Generations;

        MeshBuffers m_Input;
        FractureOperation m_Operation;
        FractureSettings m_Settings;

        [GlobalSetup]
        public void Setup()
        {
            m_Input = BenchmarkMeshes.Load(Mesh);
            var bounds = MeshStats.Bounds(m_Input);
            m_Settings = FractureSettings.Default;
            m_Settings.Generations = Generations;
            m_Settings.Seed = 1;
            m_Settings.ImpactPoint = new float3(bounds.Center.x, bounds.Max.y, bounds.Center.z);
            m_Settings.ImpactDirection = new float3(0f, -1f, 0f);
            m_Operation = new FractureOperation();
            Fracture();
            var result = m_Operation.CompleteInPlace();
            int triangles = 0;
            for (int i = 0; i < result.Count; i++)
                triangles += result.Meshes.Entries[i].IndexCount / 3;
            OutputTriangles[Key(Mesh, Generations)] = triangles;
        }

        static string Key(object mesh, object generations) =>
            Convert.ToString(mesh, CultureInfo.InvariantCulture) + "/" + Convert.ToString(generations, CultureInfo.InvariantCulture);

        /// <summary>Read in place (<see cref="FractureOperation.CompleteInPlace"/>), as the Destructible component
        /// does: no copy of the pieces, no fresh memory.</summary>
        [Benchmark(Baseline = true)]
        public int Fracture()
        {
            m_Operation.Schedule(m_Input, m_Settings);
            return m_Operation.CompleteInPlace().Count;
        }

        /// <summary>The same fracture run synchronously on the calling thread (<see cref="FractureOperation.Run"/>),
        /// read in place: the one-thread figure, whatever BENCH_ALL_CORES says.</summary>
        [Benchmark]
        public int FractureRun()
        {
            m_Operation.Run(m_Input, m_Settings);
            return m_Operation.CompleteInPlace().Count;
        }

        /// <summary>The result taken by the caller (<c>Complete(Allocator.Persistent)</c>) and disposed: its buffers
        /// are new memory every time.</summary>
        [Benchmark]
        public int FractureTaken()
        {
            m_Operation.Schedule(m_Input, m_Settings);
            var result = m_Operation.Complete(Allocator.Persistent);
            int count = result.Count;
            result.Dispose();
            return count;
        }

        [GlobalCleanup]
        public void Cleanup()
        {
            m_Operation.Dispose();
            m_Input.Dispose();
        }

        sealed class FractureConfig : ManualConfig
        {
            public FractureConfig()
            {
                AddColumn(new OutputTrianglesColumn());
            }
        }

        /// <summary>The triangles of all the pieces the case made.</summary>
        sealed class OutputTrianglesColumn : IColumn
        {
            public string Id => "FractureOutputTriangles";
            public string ColumnName => "Output triangles";
            public bool AlwaysShow => true;
            public ColumnCategory Category => ColumnCategory.Custom;
            public int PriorityInCategory => 0;
            public bool IsNumeric => true;
            public UnitType UnitType => UnitType.Dimensionless;
            public string Legend => "Triangles of all the pieces the fracture made";
            public bool IsAvailable(Summary summary) => true;
            public bool IsDefault(Summary summary, BenchmarkCase benchmarkCase) => false;
            public string GetValue(Summary summary, BenchmarkCase benchmarkCase) => GetValue(summary, benchmarkCase, summary.Style);

            public string GetValue(Summary summary, BenchmarkCase benchmarkCase, SummaryStyle style)
            {
                string key = Key(benchmarkCase.Parameters["Mesh"], benchmarkCase.Parameters["Generations"]);
                return OutputTriangles.TryGetValue(key, out int triangles) ? triangles.ToString(CultureInfo.InvariantCulture) : "?";
            }
        }
    }
}
