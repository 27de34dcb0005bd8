// The ladder's report: reads BenchmarkDotNet's exports of LadderBenchmarks (the full JSON for the means and
// allocated bytes, the CSV for the Pieces column), fits the scaling exponent, draws the log-log plot with
// ScottPlot and prints the Markdown table for the README.
//
//   dotnet run --project DotNet~/BenchmarkReport -- [RESULTS_DIR] [--png PATH]
//
// RESULTS_DIR defaults to BenchmarkDotNet.Artifacts/results in the working directory or the nearest one above
// it; PATH defaults to Documentation~/images/benchmark-ladder.png in the package root (the folder holding
// package.json).
using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.Json;

namespace RealtimeDestruction.BenchmarkReport
{
    /// <summary>One benchmark case of the ladder.</summary>
    internal sealed class LadderRow
    {
        public string Method;
        public int Level;
        public long Triangles;
        public double MeanMs;
        public double StdDevMs;
        public long AllocatedBytes;
        public int Pieces = -1;
    }

    public static class Program
    {
        const string OneCut = "OneCut";
        const string Fracture32 = "Fracture32";
        const string ReportName = "RealtimeDestruction.Benchmarks.LadderBenchmarks";

        public static int Main(string[] args)
        {
            try
            {
                string resultsDir = null;
                string png = null;
                for (int i = 0; i < args.Length; i++)
                {
                    if (args[i] == "--png" && i + 1 < args.Length)
                        png = args[++i];
                    else if (args[i].StartsWith("-", StringComparison.Ordinal))
                        throw new ArgumentException("unknown option " + args[i] + "; usage: BenchmarkReport [RESULTS_DIR] [--png PATH]");
                    else
                        resultsDir = args[i];
                }
                resultsDir ??= FindResultsDir();
                png ??= Path.Combine(FindPackageRoot(), "Documentation~", "images", "benchmark-ladder.png");

                List<LadderRow> rows = Load(resultsDir);
                Console.Write(Report(rows, resultsDir));
                Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(png)));
                Plotter.Draw(rows, png);
                Console.WriteLine();
                Console.WriteLine("Plot written to " + Path.GetFullPath(png));
                return 0;
            }
            catch (Exception e) when (e is IOException || e is ArgumentException || e is FormatException || e is JsonException || e is InvalidDataException)
            {
                Console.Error.WriteLine("BenchmarkReport: " + e.Message);
                return 2;
            }
        }

        static string FindResultsDir()
        {
            for (var dir = new DirectoryInfo(Directory.GetCurrentDirectory()); dir != null; dir = dir.Parent)
            {
                foreach (string candidate in new[]
                {
                    Path.Combine(dir.FullName, "BenchmarkDotNet.Artifacts", "results"),
                    Path.Combine(dir.FullName, "DotNet~", "BenchmarkDotNet.Artifacts", "results"),
                })
                {
                    if (File.Exists(Path.Combine(candidate, ReportName + "-report-full.json")))
                        return candidate;
                }
            }
            throw new DirectoryNotFoundException("no " + ReportName + "-report-full.json found in BenchmarkDotNet.Artifacts/results here or above; run the ladder first or pass RESULTS_DIR.");
        }

        static string FindPackageRoot()
        {
            for (var dir = new DirectoryInfo(Directory.GetCurrentDirectory()); dir != null; dir = dir.Parent)
            {
                if (File.Exists(Path.Combine(dir.FullName, "package.json")))
                    return dir.FullName;
            }
            throw new DirectoryNotFoundException("the package root (a folder with package.json) was not found above the working directory; pass --png PATH.");
        }

        internal static List<LadderRow> Load(string resultsDir)
        {
            string json = Path.Combine(resultsDir, ReportName + "-report-full.json");
            if (!File.Exists(json))
                throw new FileNotFoundException("missing " + json);
            var rows = new List<LadderRow>();
            using (JsonDocument doc = JsonDocument.Parse(File.ReadAllText(json)))
            {
                foreach (JsonElement b in doc.RootElement.GetProperty("Benchmarks").EnumerateArray())
                {
                    var row = new LadderRow { Method = b.GetProperty("Method").GetString() };
                    row.Level = ParseLevel(b.GetProperty("Parameters").GetString());
                    row.Triangles = 20L << (2 * row.Level);
                    if (!b.TryGetProperty("Statistics", out JsonElement stats) || stats.ValueKind != JsonValueKind.Object)
                        throw new InvalidDataException(row.Method + " Level=" + row.Level + " has no statistics (did it fail?)");
                    row.MeanMs = stats.GetProperty("Mean").GetDouble() / 1e6;
                    row.StdDevMs = stats.GetProperty("StandardDeviation").GetDouble() / 1e6;
                    if (b.TryGetProperty("Memory", out JsonElement memory) && memory.ValueKind == JsonValueKind.Object)
                        row.AllocatedBytes = memory.GetProperty("BytesAllocatedPerOperation").GetInt64();
                    rows.Add(row);
                }
            }

            // The Pieces column exists only in the summary's tables: take it from the CSV report.
            string csv = Path.Combine(resultsDir, ReportName + "-report.csv");
            if (File.Exists(csv))
            {
                string[] lines = File.ReadAllLines(csv);
                if (lines.Length > 0)
                {
                    List<string> header = SplitCsv(lines[0]);
                    int method = header.IndexOf("Method"), level = header.IndexOf("Level"), pieces = header.IndexOf("Pieces");
                    if (method >= 0 && level >= 0 && pieces >= 0)
                    {
                        foreach (string line in lines.Skip(1).Where(l => l.Length > 0))
                        {
                            List<string> cells = SplitCsv(line);
                            if (cells.Count <= Math.Max(method, Math.Max(level, pieces)))
                                continue;
                            LadderRow row = rows.FirstOrDefault(r => r.Method == cells[method]
                                && r.Level.ToString(CultureInfo.InvariantCulture) == cells[level]);
                            if (row != null && int.TryParse(cells[pieces], NumberStyles.Integer, CultureInfo.InvariantCulture, out int p))
                                row.Pieces = p;
                        }
                    }
                }
            }
            if (rows.Count == 0)
                throw new InvalidDataException(json + " holds no benchmarks");
            return rows.OrderBy(r => r.Method).ThenBy(r => r.Level).ToList();
        }

        static int ParseLevel(string parameters)
        {
            foreach (string part in (parameters ?? "").Split('&', ',', ' '))
            {
                if (part.StartsWith("Level=", StringComparison.Ordinal))
                    return int.Parse(part.Substring("Level=".Length), NumberStyles.Integer, CultureInfo.InvariantCulture);
            }
            throw new FormatException("no Level parameter in '" + parameters + "'");
        }

        /// <summary>Splits one CSV line, honouring double quotes (BenchmarkDotNet quotes cells holding the separator).</summary>
        internal static List<string> SplitCsv(string line)
        {
            var cells = new List<string>();
            var cell = new StringBuilder();
            bool quoted = false;
            for (int i = 0; i < line.Length; i++)
            {
                char c = line[i];
                if (quoted)
                {
                    if (c == '"' && i + 1 < line.Length && line[i + 1] == '"') { cell.Append('"'); i++; }
                    else if (c == '"') quoted = false;
                    else cell.Append(c);
                }
                else if (c == '"') quoted = true;
                else if (c == ',' || c == ';') { cells.Add(cell.ToString().Trim()); cell.Clear(); }
                else cell.Append(c);
            }
            cells.Add(cell.ToString().Trim());
            return cells;
        }

        /// <summary>Least-squares slope of log(ms) against log(triangles): time grows as triangles^slope.</summary>
        internal static double Exponent(IEnumerable<LadderRow> rows)
        {
            var points = rows.Select(r => (x: Math.Log(r.Triangles), y: Math.Log(r.MeanMs))).ToList();
            if (points.Count < 2)
                return double.NaN;
            double mx = points.Average(p => p.x), my = points.Average(p => p.y);
            double sxy = points.Sum(p => (p.x - mx) * (p.y - my));
            double sxx = points.Sum(p => (p.x - mx) * (p.x - mx));
            return sxy / sxx;
        }

        internal static string Report(List<LadderRow> rows, string source)
        {
            var ci = CultureInfo.InvariantCulture;
            var sb = new StringBuilder();
            var levels = rows.Select(r => r.Level).Distinct().OrderBy(l => l).ToList();
            sb.AppendLine("| triangles | one cut | 32 pieces (5 generations) | pieces | allocated, one cut | allocated, 32 pieces |");
            sb.AppendLine("|---:|---:|---:|---:|---:|---:|");
            foreach (int level in levels)
            {
                LadderRow cut = rows.FirstOrDefault(r => r.Level == level && r.Method == OneCut);
                LadderRow frac = rows.FirstOrDefault(r => r.Level == level && r.Method == Fracture32);
                sb.Append("| ").Append((20L << (2 * level)).ToString("N0", ci))
                  .Append(" | ").Append(cut == null ? "-" : FormatMs(cut.MeanMs))
                  .Append(" | ").Append(frac == null ? "-" : FormatMs(frac.MeanMs))
                  .Append(" | ").Append(frac == null || frac.Pieces < 0 ? "-" : frac.Pieces.ToString(ci))
                  .Append(" | ").Append(cut == null ? "-" : FormatBytes(cut.AllocatedBytes))
                  .Append(" | ").Append(frac == null ? "-" : FormatBytes(frac.AllocatedBytes))
                  .AppendLine(" |");
            }
            sb.AppendLine();
            sb.AppendLine("Scaling exponent k (time ~ triangles^k, least-squares slope of log ms against log triangles) and");
            sb.AppendLine("the time ratio per doubling of the triangles (2^k):");
            sb.AppendLine();
            sb.AppendLine("| benchmark | k, all levels | per doubling | k, 20,480 triangles and up | per doubling | per doubling, last step |");
            sb.AppendLine("|---|---:|---:|---:|---:|---:|");
            foreach (string method in new[] { OneCut, Fracture32 })
            {
                var mine = rows.Where(r => r.Method == method).ToList();
                if (mine.Count == 0)
                    continue;
                double all = Exponent(mine);
                double upper = Exponent(mine.Where(r => r.Triangles >= 20480));
                sb.Append("| ").Append(method == OneCut ? "one cut" : "32 pieces")
                  .Append(" | ").Append(all.ToString("0.00", ci))
                  .Append(" | ").Append(Math.Pow(2, all).ToString("0.00", ci)).Append('x')
                  .Append(" | ").Append(upper.ToString("0.00", ci))
                  .Append(" | ").Append(Math.Pow(2, upper).ToString("0.00", ci)).Append('x')
                  .Append(" | ").Append(LastStep(mine))
                  .AppendLine(" |");
            }
            sb.AppendLine();
            sb.AppendLine("The last step is the ratio between the two largest spheres, taken per doubling of the triangles.");
            sb.AppendLine();
            sb.AppendLine("(from " + Path.GetFullPath(source) + ")");
            return sb.ToString();
        }

        /// <summary>The time ratio per doubling between the two largest meshes, with their sizes.</summary>
        static string LastStep(List<LadderRow> rows)
        {
            var ci = CultureInfo.InvariantCulture;
            var top = rows.OrderByDescending(r => r.Triangles).Take(2).ToList();
            if (top.Count < 2)
                return "-";
            double doublings = Math.Log(top[0].Triangles / (double)top[1].Triangles, 2);
            double ratio = Math.Pow(top[0].MeanMs / top[1].MeanMs, 1 / doublings);
            return ratio.ToString("0.00", ci) + "x (" + top[1].Triangles.ToString("N0", ci) + " to " + top[0].Triangles.ToString("N0", ci) + ")";
        }

        internal static string FormatMs(double ms)
        {
            var ci = CultureInfo.InvariantCulture;
            if (ms >= 100) return ms.ToString("N0", ci) + " ms";
            if (ms >= 10) return ms.ToString("0.0", ci) + " ms";
            if (ms >= 1) return ms.ToString("0.00", ci) + " ms";
            return ms.ToString("0.000", ci) + " ms";
        }

        internal static string FormatBytes(long bytes)
        {
            var ci = CultureInfo.InvariantCulture;
            if (bytes < 1024) return bytes.ToString(ci) + " B";
            if (bytes < 1024 * 1024) return (bytes / 1024.0).ToString("0.0", ci) + " KB";
            return (bytes / (1024.0 * 1024.0)).ToString("0.0", ci) + " MB";
        }
    }
}
