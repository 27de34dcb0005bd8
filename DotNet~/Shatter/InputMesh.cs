// Loads what shatter fractures: an OBJ, OFF or glTF file, or the built-in sample; validates it and completes its attributes.
using System;
using System.Collections.Generic;
using System.IO;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Shatter
{
    /// <summary>
    /// The input mesh, in its own coordinate frame, from <see cref="Allocator.Persistent"/> (disposed with this object).
    /// It always has normals and UV0: when the file has none they are made here (<see cref="Generated"/> says which),
    /// area-weighted vertex normals and a planar projection on the two longest axes of the bounds, so fragments and
    /// caps always carry both.
    /// </summary>
    public sealed class InputMesh : IDisposable
    {
        public MeshBuffers Mesh;
        /// <summary>One name per submesh: the OBJ's o/g/usemtl names joined by '/', or "surface".</summary>
        public string[] SubMeshNames;
        /// <summary>The path given on the command line, or null for the sample.</summary>
        public string Path;
        /// <summary>What the input is, for the report: the file name or a description of the sample.</summary>
        public string Description;
        /// <summary>Attributes made by the tool because the input lacked them ("normals", "uv").</summary>
        public readonly List<string> Generated = new List<string>();
        /// <summary>The surface material of each submesh for a glTF input (<see cref="GltfInput"/>); null otherwise.</summary>
        public SurfaceMaterial[] Materials;
        /// <summary>What loading changed or dropped, for the report (e.g. UVs whose indices had no vt lines).</summary>
        public readonly List<string> Warnings = new List<string>();

        /// <summary>Largest absolute coordinate accepted. Beyond it, products of coordinates in single precision
        /// could overflow to infinity: the largest is a piece's inertia, density x length^5 (at +-1e6 and the
        /// densest preset about 1e35, below float's 3.4e38), after the cut's cross products and the masses. The
        /// input is refused before anything is fractured instead.</summary>
        public const float MaxCoordinate = 1e6f;

        /// <summary>Largest absolute UV, vertex colour or tangent component accepted: the cut interpolates them in
        /// single precision, and beyond it a UV has no fractional precision left (a texture's repeat cannot be told
        /// apart). A larger or non-finite one is refused before anything is fractured.</summary>
        public const float MaxAttribute = 1e6f;

        /// <summary>The built-in sample's description.</summary>
        public const string SampleDescription = "built-in sample: UV sphere, radius 0.5, 48 x 24 segments";

        /// <summary>Loads <paramref name="path"/> (.obj, .off, .glb or .gltf), or the sample when it is null. Bad input throws
        /// <see cref="UsageException"/> with a one-line reason; nothing native is left allocated then.</summary>
        public static InputMesh Load(string path)
        {
            var input = new InputMesh { Path = path };
            MeshBuffers raw;
            bool[] missingUv = null, missingNormals = null;
            if (path == null)
            {
                raw = UvSphereShape.Create(0.5f, 48, 24, Allocator.Persistent);
                input.SubMeshNames = new[] { "surface" };
                input.Description = SampleDescription;
            }
            else if (GltfInput.IsGltfPath(path))
            {
                raw = GltfInput.Read(path, out GltfInput.Content content);
                input.SubMeshNames = content.SubMeshNames;
                input.Materials = content.Materials;
                input.Warnings.AddRange(content.Warnings);
                input.Description = System.IO.Path.GetFileName(path);
            }
            else
            {
                raw = Read(path, out input.SubMeshNames, out missingUv, out missingNormals, input.Warnings);
                input.Description = System.IO.Path.GetFileName(path);
            }

            bool keepRaw = false;
            try
            {
                CutStatus status = MeshValidation.Validate(raw, -1);
                if (status != CutStatus.Valid)
                    throw new UsageException(Name(path) + ": " + Describe(status));
                CheckRange(raw, path);
                CheckAttributes(raw, path);
                FillMissing(ref raw, missingUv, missingNormals, input);
                input.Mesh = Complete(raw, input.Generated, out keepRaw);
                NormaliseNormals(ref input.Mesh, input);
            }
            finally
            {
                if (!keepRaw)
                    raw.Dispose();
            }
            return input;
        }

        public int TriangleCount => Mesh.IndexCount / 3;

        public void Dispose()
        {
            if (Mesh.IsCreated)
                Mesh.Dispose();
        }

        static string Name(string path) => Escape.Text(path ?? "sample");

        // Refuses coordinates beyond MaxCoordinate, naming the first such vertex.
        static void CheckRange(in MeshBuffers mesh, string path)
        {
            for (int v = 0; v < mesh.VertexCount; v++)
            {
                float3 p = mesh.Positions[v];
                float largest = math.cmax(math.abs(p));
                if (largest > MaxCoordinate)
                    throw new UsageException(string.Format(System.Globalization.CultureInfo.InvariantCulture,
                        "{0}: a coordinate of {1:R} is beyond the supported range of +-{2:R}: products of coordinates " +
                        "would overflow single precision; scale the mesh down",
                        Name(path), largest, MaxCoordinate));
            }
        }

        // Refuses a UV, colour or tangent component beyond MaxAttribute or not finite, naming the first.
        static unsafe void CheckAttributes(in MeshBuffers mesh, string path)
        {
            VertexLayout layout = mesh.Layout;
            if (mesh.Attributes.Length == 0)
                return;
            float* a = mesh.Attributes.GetUnsafeReadOnlyPtr();
            for (int v = 0; v < mesh.VertexCount; v++)
            {
                float* vertex = a + (long)v * layout.Stride;
                for (int c = 0; c < VertexLayout.MaxUvChannels; c++)
                    if (layout.HasUv(c))
                        CheckAttribute(vertex + layout.UvOffset(c), layout.UvDimension(c), c == 0 ? "UV" : "UV" + c, v, path);
                if (layout.HasColors)
                    CheckAttribute(vertex + layout.ColorOffset, 4, "colour", v, path);
                if (layout.HasTangents)
                    CheckAttribute(vertex + layout.TangentOffset, 4, "tangent", v, path);
            }
        }

        static unsafe void CheckAttribute(float* values, int count, string what, int vertex, string path)
        {
            for (int i = 0; i < count; i++)
                if (!(Math.Abs(values[i]) <= MaxAttribute))
                    throw new UsageException(string.Format(System.Globalization.CultureInfo.InvariantCulture,
                        "{0}: vertex {1} has a {2} component of {3:R}, beyond the supported range of +-{4:R}",
                        Name(path), vertex, what, values[i], MaxAttribute));
        }

        // Makes every normal unit length, in place: scaled by its largest component first, so 3e38 (whose square
        // overflows) and 1e-30 (whose square underflows) keep their direction. A zero or non-finite normal gets the
        // generated smooth normal (area-weighted, as for a mesh without normals), listed under Generated with a warning.
        static unsafe void NormaliseNormals(ref MeshBuffers mesh, InputMesh input)
        {
            VertexLayout layout = mesh.Layout;
            if (!layout.HasNormals || mesh.VertexCount == 0)
                return;
            float* a = mesh.Attributes.GetUnsafePtr();
            float3[] smooth = null;
            int replaced = 0;
            for (int v = 0; v < mesh.VertexCount; v++)
            {
                float* n = a + (long)v * layout.Stride + layout.NormalOffset;
                var normal = new float3(n[0], n[1], n[2]);
                float largest = math.cmax(math.abs(normal));
                if (largest > 0f && math.isfinite(largest))
                {
                    if (math.abs(math.dot(normal, normal) - 1f) <= 1e-6f)
                        continue; // unit already: kept bit for bit
                    float3 scaled = normal / largest;
                    normal = scaled / math.length(scaled);
                }
                else
                {
                    if (smooth == null)
                        smooth = VertexNormals(mesh);
                    normal = smooth[v];
                    replaced++;
                }
                Write(n, 0, normal.x, normal.y, normal.z);
            }
            if (replaced == 0)
                return;
            if (!input.Generated.Contains("normals"))
                input.Generated.Add("normals");
            input.Warnings.Add(string.Format(System.Globalization.CultureInfo.InvariantCulture,
                "{0} of {1} vertices had a zero or non-finite normal: given the generated smooth normal", replaced,
                mesh.VertexCount));
        }

        static MeshBuffers Read(string path, out string[] subMeshNames, out bool[] missingUv, out bool[] missingNormals,
            List<string> warnings)
        {
            missingUv = missingNormals = null;
            string text;
            try
            {
                text = InputFile.ReadText(path);
            }
            catch (FileNotFoundException) { throw new UsageException("INPUT not found: " + Escape.Text(path)); }
            catch (DirectoryNotFoundException) { throw new UsageException("INPUT not found: " + Escape.Text(path)); }
            catch (UnauthorizedAccessException) { throw new UsageException("INPUT cannot be read (permission denied): " + Escape.Text(path)); }
            catch (IOException e) { throw new UsageException("INPUT cannot be read: " + Escape.Text(path) + ": " + e.Message); }
            if (text.Trim().Length == 0)
                throw new UsageException("INPUT is empty: " + path);

            string name = System.IO.Path.GetFileName(path);
            try
            {
                if (System.IO.Path.GetExtension(path).Equals(".off", StringComparison.OrdinalIgnoreCase))
                {
                    subMeshNames = new[] { "surface" };
                    return OffReader.Parse(text, Allocator.Persistent, name);
                }
                MeshBuffers mesh = ObjReader.ParseLenient(text, Allocator.Persistent, out subMeshNames, out missingUv,
                    out missingNormals, out List<string> readWarnings, name);
                warnings.AddRange(readWarnings);
                for (int i = 0; i < subMeshNames.Length; i++)
                    if (subMeshNames[i] == "default")
                        subMeshNames[i] = "surface";
                return mesh;
            }
            catch (FormatException e)
            {
                throw new UsageException(e.Message);
            }
        }

        static string Describe(CutStatus status)
        {
            switch (status)
            {
                case CutStatus.EmptyMesh: return "the mesh is empty (no vertices or no triangles)";
                case CutStatus.NonFinitePosition: return "a vertex position is NaN or infinite";
                case CutStatus.IndexOutOfRange: return "a triangle index is out of range";
                case CutStatus.IndexCountNotMultipleOfThree: return "the index count is not a multiple of 3";
                default: return "the mesh is not valid (" + status + ")";
            }
        }

        // Gives the vertices that an OBJ's faces left without a UV or a normal (a file mixing corners with and without
        // vt/vn) the generated ones, in place: the same area-weighted normals and planar projection as a mesh without
        // the attribute gets (see Complete), with a warning saying how many.
        static unsafe void FillMissing(ref MeshBuffers mesh, bool[] missingUv, bool[] missingNormals, InputMesh input)
        {
            VertexLayout layout = mesh.Layout;
            int uvCount = layout.HasUv(0) ? Count(missingUv) : 0;
            int normalCount = layout.HasNormals ? Count(missingNormals) : 0;
            if (uvCount == 0 && normalCount == 0)
                return;
            float3[] normals = normalCount > 0 ? VertexNormals(mesh) : null;
            Aabb bounds = MeshStats.Bounds(mesh);
            ProjectionAxes(bounds, out int ua, out int va, out float scale);
            float* a = mesh.Attributes.GetUnsafePtr();
            for (int v = 0; v < mesh.VertexCount; v++)
            {
                float* vertex = a + (long)v * layout.Stride;
                if (normalCount > 0 && missingNormals[v])
                    Write(vertex, layout.NormalOffset, normals[v].x, normals[v].y, normals[v].z);
                if (uvCount > 0 && missingUv[v])
                {
                    float3 p = mesh.Positions[v];
                    Write(vertex, layout.UvOffset(0), (p[ua] - bounds.Min[ua]) / scale, (p[va] - bounds.Min[va]) / scale);
                }
            }
            if (normalCount > 0)
            {
                input.Generated.Add("normals");
                input.Warnings.Add(string.Format(System.Globalization.CultureInfo.InvariantCulture,
                    "{0} of {1} vertices had no normal (their faces reference no vn): generated", normalCount, mesh.VertexCount));
            }
            if (uvCount > 0)
            {
                input.Generated.Add("uv");
                input.Warnings.Add(string.Format(System.Globalization.CultureInfo.InvariantCulture,
                    "{0} of {1} vertices had no UV (their faces reference no vt): generated by planar projection", uvCount,
                    mesh.VertexCount));
            }
        }

        static int Count(bool[] flags)
        {
            int n = 0;
            if (flags != null)
                foreach (bool f in flags)
                    if (f) n++;
            return n;
        }

        // Returns raw itself (isRaw) when it has normals and UV0, else a new copy with them added.
        static unsafe MeshBuffers Complete(MeshBuffers raw, List<string> generated, out bool isRaw)
        {
            VertexLayout old = raw.Layout;
            bool addNormals = !old.HasNormals, addUv = !old.HasUv(0);
            isRaw = !addNormals && !addUv;
            if (isRaw)
                return raw;
            if (addNormals) generated.Add("normals");
            if (addUv) generated.Add("uv");

            var dims = new UvDimensions();
            for (int c = 0; c < VertexLayout.MaxUvChannels; c++)
                dims[c] = old.UvDimension(c);
            if (addUv)
                dims[0] = 2;
            VertexLayout layout = VertexLayout.Create(true, old.HasTangents, old.HasColors, dims);

            int n = raw.VertexCount;
            float3[] normals = addNormals ? VertexNormals(raw) : null;
            Aabb bounds = MeshStats.Bounds(raw);
            ProjectionAxes(bounds, out int ua, out int va, out float scale);

            var mesh = new MeshBuffers(layout, n, raw.IndexCount, raw.SubMeshCount, Allocator.Persistent);
            float* src = raw.Attributes.Length > 0 ? raw.Attributes.GetUnsafeReadOnlyPtr() : null;
            float* dst = stackalloc float[math.max(1, layout.Stride)];
            for (int v = 0; v < n; v++)
            {
                float* a = src + (long)v * old.Stride;
                float3 p = raw.Positions[v];
                float3 normal = addNormals ? normals[v] : new float3(a[old.NormalOffset], a[old.NormalOffset + 1], a[old.NormalOffset + 2]);
                Write(dst, layout.NormalOffset, normal.x, normal.y, normal.z);
                if (old.HasTangents)
                    Copy(a + old.TangentOffset, dst + layout.TangentOffset, 4);
                if (old.HasColors)
                    Copy(a + old.ColorOffset, dst + layout.ColorOffset, 4);
                for (int c = 0; c < VertexLayout.MaxUvChannels; c++)
                {
                    if (c == 0 && addUv)
                        Write(dst, layout.UvOffset(0), (p[ua] - bounds.Min[ua]) / scale, (p[va] - bounds.Min[va]) / scale);
                    else if (old.HasUv(c))
                        Copy(a + old.UvOffset(c), dst + layout.UvOffset(c), old.UvDimension(c));
                }
                mesh.AddVertex(p, dst);
            }
            for (int i = 0; i < raw.IndexCount; i++)
                mesh.Indices.Add(raw.Indices[i]);
            for (int s = 0; s < raw.SubMeshCount; s++)
                mesh.SubMeshes.Add(raw.SubMeshes[s]);
            return mesh;
        }

        static unsafe void Write(float* dst, int offset, params float[] values)
        {
            for (int i = 0; i < values.Length; i++)
                dst[offset + i] = values[i];
        }

        static unsafe void Copy(float* from, float* to, int count)
        {
            for (int i = 0; i < count; i++)
                to[i] = from[i];
        }

        // Sum of the face normals cross(b - a, c - a) around each vertex (area-weighted), normalised; +Y where it cancels.
        static float3[] VertexNormals(in MeshBuffers mesh)
        {
            var sum = new double[3 * mesh.VertexCount];
            for (int i = 0; i + 2 < mesh.IndexCount; i += 3)
            {
                int a = mesh.Indices[i], b = mesh.Indices[i + 1], c = mesh.Indices[i + 2];
                float3 pa = mesh.Positions[a], pb = mesh.Positions[b], pc = mesh.Positions[c];
                double ux = (double)pb.x - pa.x, uy = (double)pb.y - pa.y, uz = (double)pb.z - pa.z;
                double vx = (double)pc.x - pa.x, vy = (double)pc.y - pa.y, vz = (double)pc.z - pa.z;
                double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
                Accumulate(sum, a, nx, ny, nz);
                Accumulate(sum, b, nx, ny, nz);
                Accumulate(sum, c, nx, ny, nz);
            }
            var normals = new float3[mesh.VertexCount];
            for (int v = 0; v < normals.Length; v++)
            {
                double x = sum[3 * v], y = sum[3 * v + 1], z = sum[3 * v + 2];
                double length = Math.Sqrt(x * x + y * y + z * z);
                normals[v] = length > 0 ? new float3((float)(x / length), (float)(y / length), (float)(z / length)) : new float3(0, 1, 0);
            }
            return normals;
        }

        static void Accumulate(double[] sum, int v, double x, double y, double z)
        {
            sum[3 * v] += x;
            sum[3 * v + 1] += y;
            sum[3 * v + 2] += z;
        }

        // The planar UV projection's axes: the two longest of the bounds, one UV unit across the longest.
        static void ProjectionAxes(Aabb bounds, out int u, out int v, out float scale)
        {
            float3 size = bounds.Size;
            int shortest = size.x <= size.y && size.x <= size.z ? 0 : size.y <= size.z ? 1 : 2;
            u = shortest == 0 ? 2 : 0;
            v = shortest == 1 ? 2 : 1;
            scale = math.max(math.cmax(size), 1e-20f);
        }
    }
}
