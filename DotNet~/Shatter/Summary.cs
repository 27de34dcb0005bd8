// The schema of summary.json: the input, the settings, every fragment, timings and warnings.
using System.Collections.Generic;
using System.IO;
using System.Text.Json;
using System.Text.Json.Serialization;
using Unity.Mathematics;

namespace RealtimeDestruction.Shatter
{
    /// <summary>
    /// What summary.json holds (camelCase keys). Lengths are in the input's units, volumes in units cubed, masses in
    /// kg when the input is in metres (density in kg/m^3). Vectors are [x, y, z] in the input's frame.
    /// </summary>
    public sealed class Summary
    {
        public string Tool { get; set; } = "shatter";
        public SummaryInput Input { get; set; }
        public SummarySettings Settings { get; set; }
        public List<SummaryFragment> Fragments { get; set; } = new List<SummaryFragment>();
        public SummaryTotals Totals { get; set; }
        public SummaryOutputs Outputs { get; set; }
        public SummaryTimings TimingsMs { get; set; }
        public List<string> Warnings { get; set; } = new List<string>();

        static readonly JsonSerializerOptions s_Json = new JsonSerializerOptions
        {
            PropertyNamingPolicy = JsonNamingPolicy.CamelCase,
            WriteIndented = true,
            DefaultIgnoreCondition = JsonIgnoreCondition.Never,
        };

        public void Write(string path) => File.WriteAllText(path, JsonSerializer.Serialize(this, s_Json) + "\n");

        public static Summary Read(string path) => JsonSerializer.Deserialize<Summary>(File.ReadAllText(path), s_Json);

        public static float[] Vector(float3 v) => new[] { v.x, v.y, v.z };
    }

    public sealed class SummaryInput
    {
        /// <summary>The INPUT path as given, or null for the built-in sample.</summary>
        public string Path { get; set; }
        public string Description { get; set; }
        public int Triangles { get; set; }
        public int Vertices { get; set; }
        public int SubMeshes { get; set; }
        /// <summary>After welding positions at <see cref="ShatterRun.WeldTolerance"/>, every edge is shared by exactly
        /// two triangles that traverse it in opposite directions (watertight, manifold, consistently wound).</summary>
        public bool Closed { get; set; }
        public int BoundaryEdges { get; set; }
        public int NonManifoldEdges { get; set; }
        /// <summary>Edges whose triangles traverse them the same way (one of the two wound the other way round).</summary>
        public int MisorientedEdges { get; set; }
        /// <summary>Signed volume (divergence theorem); of the outward-wound input when the fracture reoriented it.</summary>
        public double Volume { get; set; }
        public float[] BoundsMin { get; set; }
        public float[] BoundsMax { get; set; }
        /// <summary>Attributes the tool made because the file lacked them: "normals", "uv".</summary>
        public List<string> GeneratedAttributes { get; set; }
    }

    public sealed class SummarySettings
    {
        /// <summary>"planes" or "voronoi".</summary>
        public string Pattern { get; set; }
        public int Generations { get; set; }
        /// <summary>Voronoi cells asked for (--pieces, or decided by --material), or null for the planes.</summary>
        public int? Cells { get; set; }
        /// <summary>The preset given with --material, or null.</summary>
        public string Material { get; set; }
        /// <summary>The --speed in m/s, or null.</summary>
        public float? Speed { get; set; }
        public uint Seed { get; set; }
        public float[] Impact { get; set; }
        public float[] Direction { get; set; }
        public string Split { get; set; }
        /// <summary>Threads used in total: the job workers and the main thread.</summary>
        public int Threads { get; set; }
        public float Density { get; set; }
        public float ImpactFocus { get; set; }
        public float DirectionBias { get; set; }
        public float ImpactRadius { get; set; }
        public float MinPieceSize { get; set; }
        public int MaxPieces { get; set; }
    }

    public sealed class SummaryFragment
    {
        public string File { get; set; }
        public int Triangles { get; set; }
        public int CapTriangles { get; set; }
        public bool Closed { get; set; }
        public double Volume { get; set; }
        /// <summary>Centre of mass (the bounds' centre when <see cref="MassIsEstimate"/>).</summary>
        public float[] Centroid { get; set; }
        public float Mass { get; set; }
        /// <summary>True when the piece is open and its mass is that of its bounding box.</summary>
        public bool MassIsEstimate { get; set; }
        /// <summary>The generation whose cut made the piece (0: the uncut input).</summary>
        public int Generation { get; set; }
        /// <summary>The piece's id in the fracture, and the id of the piece it was cut from (-1: the input).</summary>
        public int Id { get; set; }
        public int Parent { get; set; }
    }

    public sealed class SummaryTotals
    {
        public int Fragments { get; set; }
        public int Triangles { get; set; }
        public double Volume { get; set; }
        public float Mass { get; set; }
        /// <summary>(sum of fragment volumes - input volume) / input volume; meaningful for a closed input.</summary>
        public double VolumeRelativeError { get; set; }
    }

    public sealed class SummaryOutputs
    {
        public string Glb { get; set; }
        public string Materials { get; set; }
        public string Preview { get; set; }
        public int PreviewWidth { get; set; }
        public int PreviewHeight { get; set; }
        /// <summary>The base colour images written beside the OBJ files for the .mtl's map_Kd (glTF input).</summary>
        public List<string> Textures { get; set; }
    }

    public sealed class SummaryTimings
    {
        public double Load { get; set; }
        public double Fracture { get; set; }
        public double Write { get; set; }
    }
}
