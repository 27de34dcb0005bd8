// Runs the benchmarks in-process, on one core by default, so the figures are the kernel's alone.
using System;
using BenchmarkDotNet.Configs;
using BenchmarkDotNet.Exporters.Json;
using BenchmarkDotNet.Jobs;
using BenchmarkDotNet.Running;
using BenchmarkDotNet.Toolchains.InProcess.Emit;

namespace RealtimeDestruction.Benchmarks
{
    public static class Program
    {
        public static int Main(string[] args)
        {
            // In-process: the project is built once, in the Benchmark configuration the caller chose, and
            // BenchmarkDotNet does not rebuild it with its own settings.
            // BENCH_QUICK=1 takes BenchmarkDotNet's short run (3 iterations) for a quick look while developing.
            var baseJob = Environment.GetEnvironmentVariable("BENCH_QUICK") == "1" ? Job.ShortRun : Job.Default;
            var job = baseJob.WithToolchain(InProcessEmitToolchain.Instance);
            if (Environment.GetEnvironmentVariable("BENCH_ALL_CORES") != "1")
                job = job.WithAffinity((IntPtr)1);
            // Besides the default CSV, Markdown and HTML reports, the full JSON one (exact means in ns and
            // allocated bytes), which DotNet~/BenchmarkReport reads for the ladder's table and plot.
            var config = DefaultConfig.Instance.AddJob(job.AsDefault()).AddExporter(JsonExporter.Full);
            BenchmarkSwitcher.FromAssembly(typeof(Program).Assembly).Run(args, config);
            return 0;
        }
    }
}
