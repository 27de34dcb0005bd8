// Runs the shatter tool in-process in a temporary folder and reloads what it wrote.
using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;

namespace RealtimeDestruction.Shatter.Tests
{
    /// <summary>What one call of <see cref="ShatterTool.Run"/> returned and printed.</summary>
    public sealed class ShatterOutcome
    {
        public int ExitCode;
        public string Stdout;
        public string Stderr;
        /// <summary>The --out folder the run was given (it exists only after a successful run).</summary>
        public string OutputDirectory;

        public string[] FragmentFiles => Directory.GetFiles(OutputDirectory, "fragment-*.obj").OrderBy(f => f, StringComparer.Ordinal).ToArray();

        public override string ToString() => "exit " + ExitCode + "\nstdout: " + Stdout + "\nstderr: " + Stderr;
    }

    /// <summary>
    /// A temporary working folder per test (<see cref="Root"/>), deleted afterwards, and helpers to run the tool
    /// in it and to write small input meshes.
    /// </summary>
    public sealed class ShatterHarness : IDisposable
    {
        public readonly string Root;

        public ShatterHarness()
        {
            Root = Path.Combine(Path.GetTempPath(), "shatter-tests-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(Root);
        }

        public string PathOf(string name) => Path.Combine(Root, name);

        /// <summary>Runs shatter with <paramref name="args"/> and --out <paramref name="outName"/> (in <see cref="Root"/>).</summary>
        public ShatterOutcome Run(string outName, params string[] args)
        {
            string outDir = PathOf(outName);
            var stdout = new StringWriter();
            var stderr = new StringWriter();
            int code = ShatterTool.Run(args.Concat(new[] { "--out", outDir }).ToArray(), stdout, stderr);
            return new ShatterOutcome { ExitCode = code, Stdout = stdout.ToString(), Stderr = stderr.ToString(), OutputDirectory = outDir };
        }

        public string Write(string name, string text)
        {
            string path = PathOf(name);
            File.WriteAllText(path, text);
            return path;
        }

        /// <summary>Names in <see cref="Root"/> other than the given input files: what a run left behind.</summary>
        public string[] EntriesExcept(params string[] inputs)
        {
            return Directory.EnumerateFileSystemEntries(Root).Select(Path.GetFileName)
                .Where(n => !inputs.Contains(n)).OrderBy(n => n, StringComparer.Ordinal).ToArray();
        }

        public void Dispose()
        {
            try
            {
                if (Directory.Exists(Root))
                    Directory.Delete(Root, true);
            }
            catch (IOException)
            {
                // A leftover temp folder must not fail the test run.
            }
        }

        /// <summary>A unit cube as OBJ text, outward counter-clockwise quads, each face its own UVs and normal,
        /// in two groups (the +X, +Y, +Z faces in "front", the others in "back"). Closed once positions weld.</summary>
        public static string CubeObj(bool withHole = false)
        {
            var sb = new System.Text.StringBuilder("# unit cube\n");
            for (int i = 0; i < 8; i++)
                sb.Append("v ").Append(Half(i & 1)).Append(' ').Append(Half((i >> 1) & 1)).Append(' ').Append(Half((i >> 2) & 1)).Append('\n');
            sb.Append("vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n");
            sb.Append("vn 1 0 0\nvn 0 1 0\nvn 0 0 1\nvn -1 0 0\nvn 0 -1 0\nvn 0 0 -1\n");
            // Corners (1-based) counter-clockwise seen from outside.
            string[] front = { "2 4 8 6 1", "3 7 8 4 2", "5 6 8 7 3" };
            string[] back = { "1 5 7 3 4", "1 2 6 5 5", "1 3 4 2 6" };
            sb.Append("g front\n");
            foreach (string face in front)
                AppendFace(sb, face);
            sb.Append("g back\n");
            foreach (string face in withHole ? back.Take(2) : back)
                AppendFace(sb, face);
            return sb.ToString();
        }

        static string Half(int bit) => bit != 0 ? "0.5" : "-0.5";

        static void AppendFace(System.Text.StringBuilder sb, string face)
        {
            string[] p = face.Split(' ');
            sb.Append("f");
            for (int k = 0; k < 4; k++)
                sb.Append(' ').Append(p[k]).Append('/').Append(k + 1).Append('/').Append(p[4]);
            sb.Append('\n');
        }

        /// <summary>The same unit cube as OFF text (positions only, one submesh).</summary>
        public const string CubeOff =
            "OFF\n# unit cube\n8 6 12\n" +
            "-0.5 -0.5 -0.5\n0.5 -0.5 -0.5\n-0.5 0.5 -0.5\n0.5 0.5 -0.5\n" +
            "-0.5 -0.5 0.5\n0.5 -0.5 0.5\n-0.5 0.5 0.5\n0.5 0.5 0.5\n\n" +
            "4 1 3 7 5\n4 2 6 7 3\n4 4 5 7 6\n4 0 4 6 2\n4 0 1 5 4\n4 0 2 3 1\n";

        /// <summary>Loads an OBJ the tool wrote, with the test fixtures' strict reader.</summary>
        public static MeshBuffers LoadObj(string path, out string[] subMeshNames)
        {
            return ObjReader.Parse(File.ReadAllText(path), Allocator.Persistent, out subMeshNames, Path.GetFileName(path));
        }

        public static EdgeReport Edges(in MeshBuffers mesh) => MeshStats.AnalyzeEdges(mesh, ShatterRun.WeldTolerance, Allocator.Temp);
    }
}
