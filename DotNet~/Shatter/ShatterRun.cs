// The shatter pipeline: load, fracture, measure the pieces, write every output into a temporary folder, move it into place.
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Jobs.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Shatter
{
    /// <summary>What a successful run produced, for the console.</summary>
    public sealed class ShatterReport
    {
        public string OutputDirectory;
        public Summary Summary;
        public List<string> Warnings => Summary.Warnings;

        public string OneLine()
        {
            SummaryTimings t = Summary.TimingsMs;
            return string.Format(CultureInfo.InvariantCulture,
                "shatter: {0} ({1} triangles) -> {2} fragments in {3} (load {4:0.#} ms, fracture {5:0.#} ms, write {6:0.#} ms)",
                Escape.Text(Summary.Input.Path ?? "sample"), Summary.Input.Triangles, Summary.Totals.Fragments, Escape.Text(OutputDirectory),
                t.Load, t.Fracture, t.Write);
        }
    }

    /// <summary>
    /// Runs one fracture from <see cref="ShatterOptions"/>. Input and option errors throw <see cref="UsageException"/>
    /// before anything is written. Outputs go through an <see cref="OutputFolder"/>: all of them or none.
    /// </summary>
    public static class ShatterRun
    {
        /// <summary>Positions closer than this (input units) count as one when checking that a mesh is closed.</summary>
        public const float WeldTolerance = 1e-6f;
        /// <summary>Relative difference between the fragments' total volume and a closed input's above which a
        /// warning says how large it is.</summary>
        public const double VolumeTolerance = 1e-4;
        public const string GlbFileName = "fragments.glb";
        public const string MaterialFileName = "fragments.mtl";
        public const string PreviewFileName = "preview.png";
        public const string SummaryFileName = "summary.json";

        public static ShatterReport Execute(ShatterOptions options, ProgressBar progress)
        {
            // The output location is checked, and its temporary folder made, before the input is read: a location
            // that cannot be written fails at once, not after the fracture.
            string outDir = Path.GetFullPath(options.OutputDirectory);
            var summary = new Summary();
            using (OutputFolder folder = OutputFolder.Begin(outDir, options.OutputDirectory))
            {
                var clock = Stopwatch.StartNew();
                progress.Report(0.0, "loading");
                using (InputMesh input = InputMesh.Load(options.InputPath))
                    FractureAndWrite(options, input, folder, summary, clock, progress);
            }
            return new ShatterReport { OutputDirectory = options.OutputDirectory, Summary = summary };
        }

        static void FractureAndWrite(ShatterOptions options, InputMesh input, OutputFolder folder, Summary summary, Stopwatch clock,
            ProgressBar progress)
        {
            var fragments = new List<Fragment>();
            EdgeReport inputEdges = MeshStats.AnalyzeEdges(input.Mesh, WeldTolerance, Allocator.Temp);
            double inputVolume = MeshStats.SignedVolume(input.Mesh);
            Aabb bounds = MeshStats.Bounds(input.Mesh);
            summary.Input = new SummaryInput
            {
                Path = options.InputPath,
                Description = input.Description,
                Triangles = input.TriangleCount,
                Vertices = input.Mesh.VertexCount,
                SubMeshes = input.Mesh.SubMeshCount,
                Closed = inputEdges.IsClosedAndOriented,
                BoundaryEdges = inputEdges.BoundaryEdges,
                NonManifoldEdges = inputEdges.NonManifoldEdges,
                MisorientedEdges = inputEdges.MisorientedEdges,
                Volume = inputVolume,
                BoundsMin = Summary.Vector(bounds.Min),
                BoundsMax = Summary.Vector(bounds.Max),
                GeneratedAttributes = new List<string>(input.Generated),
            };
            summary.Warnings.AddRange(input.Warnings);
            if (!inputEdges.IsClosedAndOriented)
                summary.Warnings.Add(string.Format(CultureInfo.InvariantCulture,
                    "the input is open ({0} boundary edges, {1} non-manifold, {2} inconsistently wound): cuts through it " +
                    "leave uncapped loops, its pieces are open and their volumes and masses are estimates",
                    inputEdges.BoundaryEdges, inputEdges.NonManifoldEdges, inputEdges.MisorientedEdges));
            double loadMs = clock.Elapsed.TotalMilliseconds;

            // The volume the impact's mass comes from: the bounding box's for an open input (the calculator's fallback).
            double massVolume = MassPropertiesCalculator.Compute(input.Mesh, 1f, inputEdges).Volume;
            FractureSettings settings = Settings(options, bounds, massVolume, summary);
            settings.Cut.CapColor = new float4(SurfaceMaterial.CapColorOf(input.Materials, PreviewRenderer.CapColor), 1f);
            progress.Report(0.1, "fracturing");
            clock.Restart();
            try
            {
                using (FractureResult result = Fracture.Run(input.Mesh, settings, Allocator.Persistent))
                {
                    double fractureMs = clock.Elapsed.TotalMilliseconds;
                    if (result.Status != CutStatus.Valid)
                        throw new InvalidOperationException("the fracture refused the input: " + result.Status);
                    if (result.Count == 0)
                        throw new InvalidOperationException("the fracture returned no pieces");
                    clock.Restart();
                    for (int i = 0; i < result.Count; i++)
                        fragments.Add(Measure(result, i));
                    summary.TimingsMs = new SummaryTimings { Load = Round(loadMs), Fracture = Round(fractureMs) };
                    AddNotes(summary, result.Notes, settings);
                }
                AddFragments(summary, fragments, settings);

                WriteOutputs(folder, summary, fragments, input, settings, clock, progress);
            }
            finally
            {
                foreach (Fragment f in fragments)
                    f.Dispose();
            }
        }

        static FractureSettings Settings(ShatterOptions options, Aabb bounds, double massVolume, Summary summary)
        {
            FractureSettings settings = FractureSettings.Default;
            settings.Seed = options.Seed;
            settings.ImpactPoint = options.Impact ?? new float3(bounds.Center.x, bounds.Max.y, bounds.Center.z);
            settings.ImpactDirection = math.normalize(options.Direction ?? new float3(0f, -1f, 0f));
            settings.Cut.Split = options.Split;
            settings.Cut.CapColor = new float4(PreviewRenderer.CapColor, 1f);
            settings.Generations = options.Generations ?? ShatterTool.DefaultGenerations;
            settings.Pattern = options.Pattern;
            settings.CellCount = options.Pieces ?? ShatterTool.DefaultPieces;
            if (options.Material != null)
            {
                MaterialOutcome outcome = MaterialImpact.Evaluate(options.Material, options.Speed ?? 0f, massVolume);
                settings.Generations = outcome.Decision.Generations;
                settings.CellCount = ImpactResponse.VoronoiCells(outcome.Decision.Generations);
                settings.Density = outcome.Properties.Density;
                settings.MinPieceSize = outcome.Properties.MinFragmentSize;
                if (!outcome.Decision.Breaks)
                    summary.Warnings.Add(string.Format(CultureInfo.InvariantCulture,
                        "{0} hit at {1} m/s does not break (it needs more than {2} m/s): one fragment, the whole input",
                        outcome.Preset, options.Speed ?? 0f, outcome.Properties.Strength));
            }
            if (!bounds.Contains(settings.ImpactPoint, 1e-3f * math.length(bounds.Size)))
                summary.Warnings.Add("the impact point lies outside the input's bounds");

            bool voronoi = settings.Pattern == FracturePattern.Voronoi;
            summary.Settings = new SummarySettings
            {
                Pattern = voronoi ? "voronoi" : "planes",
                Generations = settings.Generations,
                Cells = voronoi ? settings.CellCount : (int?)null,
                Material = options.Material == null ? null : options.Material.Trim().ToLowerInvariant(),
                Speed = options.Material == null ? (float?)null : options.Speed,
                Seed = settings.Seed,
                Impact = Summary.Vector(settings.ImpactPoint),
                Direction = Summary.Vector(settings.ImpactDirection),
                // Voronoi cells always use the three-way split (VoronoiCellJob), whatever --split says.
                Split = voronoi || settings.Cut.Split == SplitMode.ThreeWay ? "three-way" : "four-way",
                Threads = JobsUtility.JobWorkerCount + 1,
                Density = settings.Density,
                ImpactFocus = settings.ImpactFocus,
                DirectionBias = settings.DirectionBias,
                ImpactRadius = settings.ImpactRadius,
                MinPieceSize = settings.MinPieceSize,
                MaxPieces = settings.MaxPieces,
            };
            return settings;
        }

        static Fragment Measure(in FractureResult result, int index)
        {
            var mesh = new MeshBuffers(result.Meshes.Layout, 64, 192, 2, Allocator.Persistent);
            result.Meshes.CopyTo(index, ref mesh);
            var fragment = new Fragment
            {
                Index = index,
                FileName = Fragment.FileNameOf(index),
                Mesh = mesh,
                Piece = result.Pieces[index],
                Triangles = mesh.IndexCount / 3,
                CapTriangles = mesh.SubMeshCount > 0 ? mesh.SubMeshes[mesh.SubMeshCount - 1].TriangleCount : 0,
                Edges = MeshStats.AnalyzeEdges(mesh, WeldTolerance, Allocator.Temp),
                Volume = MeshStats.SignedVolume(mesh),
            };
            return fragment;
        }

        static void AddFragments(Summary summary, List<Fragment> fragments, in FractureSettings settings)
        {
            var totals = new SummaryTotals { Fragments = fragments.Count };
            var open = new List<string>();
            foreach (Fragment f in fragments)
            {
                summary.Fragments.Add(new SummaryFragment
                {
                    File = f.FileName,
                    Triangles = f.Triangles,
                    CapTriangles = f.CapTriangles,
                    Closed = f.Closed,
                    Volume = f.Volume,
                    Centroid = Summary.Vector(f.Centroid),
                    Mass = f.Mass,
                    MassIsEstimate = f.Piece.Mass.IsFallback,
                    Generation = f.Piece.Generation,
                    Id = f.Piece.Id,
                    Parent = f.Piece.Parent,
                });
                totals.Triangles += f.Triangles;
                totals.Volume += f.Volume;
                totals.Mass += f.Mass;
                if (!f.Closed)
                    open.Add(f.FileName);
            }
            double inputVolume = summary.Input.Volume;
            totals.VolumeRelativeError = inputVolume != 0.0 ? (totals.Volume - inputVolume) / inputVolume : 0.0;
            summary.Totals = totals;

            if (summary.Input.Closed)
                summary.Warnings.AddRange(ClosedInputWarnings(open, fragments.Count, inputVolume, totals.Volume));
            // At 0 generations the plane pattern makes no cut, so it cannot have stopped at the budget (a parts
            // budget that merged islands has its own warning).
            bool cuts = settings.Pattern == FracturePattern.Voronoi || settings.Generations > 0;
            if (cuts && settings.MaxPieces > 0 && fragments.Count >= settings.MaxPieces)
                summary.Warnings.Add("the fracture stopped at the maximum of " + settings.MaxPieces + " pieces");
        }

        /// <summary>The warnings about the fragments of a closed input, each whenever it applies: the fragments not
        /// closed at the weld (<paramref name="open"/>, named), and a total volume whose relative error against
        /// <paramref name="inputVolume"/> exceeds <see cref="VolumeTolerance"/>, saying how large it is.</summary>
        public static List<string> ClosedInputWarnings(IReadOnlyList<string> open, int fragmentCount, double inputVolume,
            double totalVolume)
        {
            var warnings = new List<string>();
            if (open.Count > 0)
                warnings.Add(string.Format(CultureInfo.InvariantCulture,
                    "{0} of {1} fragments are not closed at the {2:G2} weld although the input is: {3}",
                    open.Count, fragmentCount, WeldTolerance, string.Join(", ", open)));
            double relative = inputVolume != 0.0 ? (totalVolume - inputVolume) / inputVolume : 0.0;
            if (Math.Abs(relative) > VolumeTolerance)
                warnings.Add(string.Format(CultureInfo.InvariantCulture,
                    "the fragments' volumes add up to {0:G6}, the input's is {1:G6}: a relative error of {2:+0.###E+00;-0.###E+00}, " +
                    "beyond the tolerance of {3:G2}", totalVolume, inputVolume, relative, VolumeTolerance));
            return warnings;
        }

        // Warnings for the fallbacks the fracture took with this input.
        public static void AddNotes(Summary summary, FractureNotes notes, in FractureSettings settings)
        {
            if ((notes & FractureNotes.InputReoriented) != 0)
            {
                summary.Input.Volume = Math.Abs(summary.Input.Volume); // the outward-wound input's
                summary.Warnings.Add("the input is closed but wound inside out (negative volume): it was fractured as its " +
                                     "outward-wound self, so the fragments face outward and have positive volumes");
            }
            if ((notes & FractureNotes.PartsMerged) != 0)
                summary.Warnings.Add("the input has more separate parts than the maximum of " + settings.MaxPieces +
                                     " pieces: the largest parts are fragments of their own, the smallest stay together in one");
            if ((notes & FractureNotes.SectionUncapped) != 0)
                summary.Warnings.Add("a Voronoi cell's cut left a section it could not close or cap: at least one fragment " +
                                     "is open and the volumes need not add up to the input's");
        }

        static void WriteOutputs(OutputFolder folder, Summary summary, List<Fragment> fragments, InputMesh input,
            in FractureSettings settings, Stopwatch clock, ProgressBar progress)
        {
            string temp = folder.TemporaryPath;
            var materials = ObjFragmentWriter.MaterialNames(input.SubMeshNames);
            float3 capColor = settings.Cut.CapColor.xyz;
            string[] textures = TextureFiles.Write(temp, input.Materials, summary.Warnings);
            ObjFragmentWriter.WriteMaterials(Path.Combine(temp, MaterialFileName), materials, input.Materials, textures, capColor);
            for (int i = 0; i < fragments.Count; i++)
            {
                progress.Report(0.2 + 0.5 * i / fragments.Count, "writing " + fragments[i].FileName);
                ObjFragmentWriter.Write(Path.Combine(temp, fragments[i].FileName), fragments[i], materials,
                    MaterialFileName, input.Description);
            }
            progress.Report(0.7, "writing " + GlbFileName);
            GlbWriter.Write(Path.Combine(temp, GlbFileName), fragments, materials, input.Materials, capColor);
            progress.Report(0.8, "rendering " + PreviewFileName);
            PreviewRenderer.Write(Path.Combine(temp, PreviewFileName), fragments, input.Materials, capColor);

            summary.Outputs = new SummaryOutputs
            {
                Glb = GlbFileName,
                Materials = MaterialFileName,
                Preview = PreviewFileName,
                PreviewWidth = PreviewRenderer.Width,
                PreviewHeight = PreviewRenderer.Height,
                Textures = TextureFiles.Distinct(textures),
            };
            summary.TimingsMs.Write = Round(clock.Elapsed.TotalMilliseconds);
            summary.Write(Path.Combine(temp, SummaryFileName));
            progress.Report(1.0, "done");
            folder.Commit();
        }

        static double Round(double ms) => Math.Round(ms, 2);
    }
}
