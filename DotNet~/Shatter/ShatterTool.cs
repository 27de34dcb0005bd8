// The shatter command line: options (System.CommandLine), validation, and the mapping of failures to exit codes.
using System;
using System.Collections.Generic;
using System.CommandLine;
using System.CommandLine.Parsing;
using System.Globalization;
using System.IO;
using System.Text.RegularExpressions;
using RealtimeDestruction.Core;
using Unity.Jobs.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Shatter
{
    /// <summary>
    /// <c>shatter [INPUT] [options]</c>: fractures a mesh with the package's fracture and writes the pieces.
    /// <see cref="Run"/> is the whole program, callable in-process (the tests do): it never calls
    /// <see cref="Environment.Exit"/> and writes only to the writers it is given and to the output folder.
    /// Exit codes: <see cref="ExitSuccess"/>, <see cref="ExitFailure"/> (an unexpected error, e.g. a disk full),
    /// <see cref="ExitBadInput"/> (bad input file or option; one line on stderr, no output folder written).
    /// </summary>
    public static class ShatterTool
    {
        public const int ExitSuccess = 0;
        public const int ExitFailure = 1;
        public const int ExitBadInput = 2;

        /// <summary>Generations when neither --generations nor --material is given: the fracture's default.</summary>
        public static int DefaultGenerations => FractureSettings.Default.Generations;
        /// <summary>Most generations accepted: the fracture's own limit.</summary>
        public const int MaxGenerations = FractureSettings.MaxGenerations;
        /// <summary>Voronoi cells when neither --pieces nor --material is given: as many as the default generations
        /// make pieces.</summary>
        public static int DefaultPieces => ImpactResponse.VoronoiCells(DefaultGenerations);
        /// <summary>Most Voronoi cells accepted: the fracture's own limit.</summary>
        public const int MaxPieces = FractureSettings.MaxCells;

        /// <summary>
        /// Runs shatter with <paramref name="args"/> (as on the command line, without the program name). The report
        /// goes to <paramref name="stdout"/>, errors and warnings to <paramref name="stderr"/>; the progress bar is
        /// drawn only when <paramref name="stderr"/> is the console's and the console's stderr is a terminal.
        /// </summary>
        public static int Run(string[] args, TextWriter stdout, TextWriter stderr)
        {
            if (args == null) throw new ArgumentNullException(nameof(args));
            if (stdout == null) throw new ArgumentNullException(nameof(stdout));
            if (stderr == null) throw new ArgumentNullException(nameof(stderr));

            var cli = new Cli();
            ParseResult parse = cli.Root.Parse(args);
            if (parse.Errors.Count > 0)
            {
                stderr.WriteLine("shatter: " + OneLine(parse.Errors[0].Message) + " (see --help)");
                return ExitBadInput;
            }

            int exitCode = ExitSuccess;
            cli.Root.SetAction(result =>
            {
                exitCode = Execute(cli.Read(result), stdout, stderr);
                return exitCode;
            });
            int invoked = parse.Invoke(new InvocationConfiguration { Output = stdout, Error = stderr });
            return invoked != ExitSuccess ? invoked : exitCode;
        }

        /// <summary>The most threads <c>--threads</c> accepts: the job system's most workers and the main thread.</summary>
        public static int MaxThreads => JobsUtility.JobWorkerMaximumCount + 1;

        static int Execute(ShatterOptions options, TextWriter stdout, TextWriter stderr)
        {
            bool interactive = ReferenceEquals(stderr, Console.Error) && !Console.IsErrorRedirected;
            int previousWorkers = JobsUtility.JobWorkerCount;
            try
            {
                // N threads in total: the main thread, which completes the jobs, and N - 1 workers.
                if (options.Threads.HasValue)
                    JobsUtility.JobWorkerCount = options.Threads.Value - 1;
                using (var progress = new ProgressBar(stderr, interactive))
                {
                    ShatterReport report = ShatterRun.Execute(options, progress);
                    progress.Finish();
                    foreach (string warning in report.Warnings)
                        stderr.WriteLine("shatter: warning: " + Escape.Text(warning));
                    stdout.WriteLine(report.OneLine());
                }
                return ExitSuccess;
            }
            catch (UsageException e)
            {
                stderr.WriteLine("shatter: " + OneLine(e.Message));
                return ExitBadInput;
            }
            catch (Exception e)
            {
                stderr.WriteLine("shatter: failed: " + e.GetType().Name + ": " + OneLine(e.Message));
                return ExitFailure;
            }
            finally
            {
                if (options.Threads.HasValue)
                    JobsUtility.JobWorkerCount = previousWorkers;
            }
        }

        // A message as one line: runs of white space (System.CommandLine lists choices on lines of their own) become one space.
        static string OneLine(string text) => Regex.Replace((text ?? "").Trim(), @"\s+", " ");

        /// <summary>The options and their validation; <see cref="Read"/> turns a valid parse into options.</summary>
        sealed class Cli
        {
            public readonly RootCommand Root;
            readonly Argument<string> m_Input;
            readonly Option<int?> m_Generations;
            readonly Option<string> m_Pattern;
            readonly Option<int?> m_Pieces;
            readonly Option<string> m_Material;
            readonly Option<float?> m_Speed;
            readonly Option<uint> m_Seed;
            readonly Option<float3?> m_Impact;
            readonly Option<float3?> m_Direction;
            readonly Option<string> m_Split;
            readonly Option<int?> m_Threads;
            readonly Option<string> m_Out;

            public Cli()
            {
                m_Input = new Argument<string>("INPUT")
                {
                    Description = "A glTF 2.0 .glb or .gltf scene, a Wavefront .obj or an .off mesh. Without it, a built-in UV-mapped sample.",
                    Arity = ArgumentArity.ZeroOrOne,
                };
                m_Input.Validators.Add(r =>
                {
                    string path = r.GetValueOrDefault<string>();
                    if (path == null) return;
                    string ext = Path.GetExtension(path).ToLowerInvariant();
                    if (ext != ".obj" && ext != ".off" && !GltfInput.IsGltfPath(path))
                        r.AddError("INPUT must be a .glb, .gltf, .obj or .off file: " + path);
                });
                m_Generations = new Option<int?>("--generations", "-g")
                {
                    Description = "Fracture generations: each one cuts every piece again (default " + DefaultGenerations +
                                  "; 0 to " + MaxGenerations + ").",
                    HelpName = "N",
                    CustomParser = r => ParseInt(r, "--generations", 0, MaxGenerations),
                };
                m_Pattern = new Option<string>("--pattern")
                {
                    Description = "How the mesh breaks: planes (recursive plane cuts, the report's method) or voronoi " +
                                  "(cells around sites crowded near the impact, every cell in parallel).",
                    DefaultValueFactory = _ => "planes",
                };
                m_Pattern.AcceptOnlyFromAmong("planes", "voronoi");
                m_Pieces = new Option<int?>("--pieces", "-n")
                {
                    Description = "Voronoi cells, for --pattern voronoi (default " + DefaultPieces + "; 1 to " + MaxPieces +
                                  "; a cell of a concave mesh may give several pieces).",
                    HelpName = "N",
                    CustomParser = r => ParseInt(r, "--pieces", 1, MaxPieces),
                };
                m_Material = new Option<string>("--material", "-m")
                {
                    Description = "A material preset (" + string.Join(", ", MaterialImpact.PresetNames()) +
                                  "); with --speed it decides the generations (or the Voronoi cells), as the runtime component does.",
                    HelpName = "NAME",
                };
                m_Material.Validators.Add(r =>
                {
                    string name = r.GetValueOrDefault<string>();
                    if (name != null && !MaterialImpact.IsPreset(name))
                        r.AddError("unknown --material '" + name + "' (one of " + string.Join(", ", MaterialImpact.PresetNames()) + ")");
                });
                m_Speed = new Option<float?>("--speed")
                {
                    Description = "Impact speed in m/s, for --material (a drop from 3 m hits at " +
                                  ImpactResponse.DropSpeed(3f).ToString("0.00", CultureInfo.InvariantCulture) + " m/s).",
                    HelpName = "M/S",
                    CustomParser = r => ParseSpeed(r),
                };
                m_Seed = new Option<uint>("--seed", "-s")
                {
                    Description = "Random seed of the fracture planes: the same seed gives the same pieces.",
                    HelpName = "S",
                    DefaultValueFactory = _ => 1u,
                    CustomParser = r => ParseSeed(r),
                };
                m_Impact = new Option<float3?>("--impact")
                {
                    Description = "Impact point in the input's coordinates (default: the top centre of its bounds).",
                    HelpName = "X,Y,Z",
                    CustomParser = r => ParseVector(r, "--impact", false),
                };
                m_Direction = new Option<float3?>("--direction")
                {
                    Description = "Impact direction (default 0,-1,0: downwards).",
                    HelpName = "X,Y,Z",
                    CustomParser = r => ParseVector(r, "--direction", true),
                };
                m_Split = new Option<string>("--split")
                {
                    Description = "How a cut splits a crossing triangle: four-way (the report's) or three-way.",
                    DefaultValueFactory = _ => "four-way",
                };
                m_Split.AcceptOnlyFromAmong("four-way", "three-way");
                m_Threads = new Option<int?>("--threads", "-t")
                {
                    Description = "Threads in total, the main thread included (1 to " + MaxThreads + ": 1 runs every " +
                                  "job on the main thread; default: one per core). Results are the same for any N.",
                    HelpName = "N",
                    CustomParser = r => ParseInt(r, "--threads", 1, MaxThreads),
                };
                m_Out = new Option<string>("--out", "-o")
                {
                    Description = "Output folder, replaced as a whole when the run succeeds.",
                    HelpName = "DIR",
                    DefaultValueFactory = _ => "shatter-out",
                };
                m_Out.Validators.Add(r =>
                {
                    string dir = r.GetValueOrDefault<string>();
                    if (string.IsNullOrWhiteSpace(dir))
                        r.AddError("--out needs a folder name");
                });

                Root = new RootCommand(
                    "Fractures a mesh with the Realtime Destruction package and writes the fragments (OBJ and GLB), " +
                    "summary.json and preview.png, an exploded view.")
                {
                    m_Input, m_Generations, m_Pattern, m_Pieces, m_Material, m_Speed, m_Seed, m_Impact, m_Direction, m_Split, m_Threads, m_Out,
                };
                Root.Validators.Add(r =>
                {
                    bool hasGenerations = r.GetResult(m_Generations) != null;
                    bool hasMaterial = r.GetResult(m_Material) != null;
                    bool hasSpeed = r.GetResult(m_Speed) != null;
                    bool hasPieces = r.GetResult(m_Pieces) != null;
                    bool voronoi = r.GetValue(m_Pattern) == "voronoi";
                    if (hasPieces && !voronoi)
                        r.AddError("--pieces is for --pattern voronoi (the planes take --generations)");
                    else if (hasGenerations && voronoi)
                        r.AddError("--generations is for --pattern planes (Voronoi cells take --pieces)");
                    else if (hasPieces && hasMaterial)
                        r.AddError("give either --pieces or --material with --speed, not both");
                    else if (hasGenerations && hasMaterial)
                        r.AddError("give either --generations or --material with --speed, not both");
                    else if (hasMaterial && !hasSpeed)
                        r.AddError("--material needs --speed M/S (the impact speed)");
                    else if (hasSpeed && !hasMaterial)
                        r.AddError("--speed needs --material NAME");
                });
            }

            public ShatterOptions Read(ParseResult r)
            {
                return new ShatterOptions
                {
                    InputPath = r.GetValue(m_Input),
                    Generations = r.GetValue(m_Generations),
                    Pattern = r.GetValue(m_Pattern) == "voronoi" ? FracturePattern.Voronoi : FracturePattern.Planes,
                    Pieces = r.GetValue(m_Pieces),
                    Material = r.GetValue(m_Material),
                    Speed = r.GetValue(m_Speed),
                    Seed = r.GetValue(m_Seed),
                    Impact = r.GetValue(m_Impact),
                    Direction = r.GetValue(m_Direction),
                    Split = r.GetValue(m_Split) == "three-way" ? SplitMode.ThreeWay : SplitMode.FourWay,
                    Threads = r.GetValue(m_Threads),
                    OutputDirectory = r.GetValue(m_Out),
                };
            }

            static string Token(ArgumentResult r) => r.Tokens.Count == 1 ? r.Tokens[0].Value : null;

            static int? ParseInt(ArgumentResult r, string name, int min, int max)
            {
                string text = Token(r);
                if (!int.TryParse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int value) ||
                    value < min || value > max)
                {
                    r.AddError(name + " must be a whole number from " + min + " to " + max + ", not '" + text + "'");
                    return null;
                }
                return value;
            }

            static uint ParseSeed(ArgumentResult r)
            {
                string text = Token(r);
                if (!uint.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out uint value))
                {
                    r.AddError("--seed must be a whole number from 0 to " + uint.MaxValue + ", not '" + text + "'");
                    return 0;
                }
                return value;
            }

            static float? ParseSpeed(ArgumentResult r)
            {
                string text = Token(r);
                if (!float.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out float value) ||
                    !(value >= 0f && value < float.PositiveInfinity))
                {
                    r.AddError("--speed must be a finite speed >= 0 in m/s, not '" + text + "'");
                    return null;
                }
                return value;
            }

            // "X,Y,Z" in invariant culture, every component finite; a direction must also be non-zero.
            static float3? ParseVector(ArgumentResult r, string name, bool direction)
            {
                if (r.Tokens.Count != 1)
                {
                    r.AddError(name + " needs one value X,Y,Z");
                    return null;
                }
                string text = r.Tokens[0].Value;
                string[] parts = text.Split(',');
                var values = new float[3];
                bool ok = parts.Length == 3;
                for (int i = 0; ok && i < 3; i++)
                    ok = float.TryParse(parts[i].Trim(), NumberStyles.Float, CultureInfo.InvariantCulture, out values[i]) &&
                         float.IsFinite(values[i]);
                if (!ok)
                {
                    r.AddError(name + " must be three finite numbers X,Y,Z, not '" + text + "'");
                    return null;
                }
                var v = new float3(values[0], values[1], values[2]);
                if (direction && !(math.lengthsq(v) > 1e-12f))
                {
                    r.AddError(name + " must not be zero");
                    return null;
                }
                return v;
            }
        }
    }
}
