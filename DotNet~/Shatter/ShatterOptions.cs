// The parsed command line of shatter: what to fracture, how, and where the outputs go.
using RealtimeDestruction.Core;
using Unity.Mathematics;

namespace RealtimeDestruction.Shatter
{
    /// <summary>
    /// Option values after parsing and range checks. Null means "not given": the tool then uses its default
    /// (see <see cref="ShatterTool"/> for each option's default).
    /// </summary>
    public sealed class ShatterOptions
    {
        /// <summary>Path of the .glb, .gltf, .obj or .off input; null for the built-in sample.</summary>
        public string InputPath;
        /// <summary>Fracture generations (each cuts every piece again); exclusive with <see cref="Material"/>.</summary>
        public int? Generations;
        /// <summary>Recursive planes (the default) or Voronoi cells.</summary>
        public FracturePattern Pattern = FracturePattern.Planes;
        /// <summary>Voronoi cells; exclusive with <see cref="Material"/>, which then decides them.</summary>
        public int? Pieces;
        /// <summary>Name of a material preset; with <see cref="Speed"/> it decides the generations.</summary>
        public string Material;
        /// <summary>Impact speed in m/s, for <see cref="Material"/>.</summary>
        public float? Speed;
        public uint Seed = 1;
        /// <summary>Impact point in the input's local space; null = the top centre of the bounds.</summary>
        public float3? Impact;
        /// <summary>Impact direction in the input's local space (need not be unit); null = straight down (-Y).</summary>
        public float3? Direction;
        public SplitMode Split = SplitMode.FourWay;
        /// <summary>Threads in total, the main thread included (job workers + 1); null = leave the job system's
        /// default.</summary>
        public int? Threads;
        /// <summary>Output folder, created or replaced as a whole at the end of a successful run.</summary>
        public string OutputDirectory = "shatter-out";
    }
}
