// Reads a .glb or .gltf with SharpGLTF into one mesh in scene coordinates: the default scene's triangles, a submesh per material.
using System;
using System.Collections.Generic;
using System.IO;
using System.Numerics;
using RealtimeDestruction.Core;
using SharpGLTF.Schema2;
using SharpGLTF.Validation;
using Unity.Collections;
using Unity.Mathematics;
using GltfMaterial = SharpGLTF.Schema2.Material;
using GltfMesh = SharpGLTF.Schema2.Mesh;

namespace RealtimeDestruction.Shatter
{
    /// <summary>
    /// glTF 2.0 input. The default scene (else the first) is walked from its roots; every triangle primitive of
    /// every node with a mesh is placed by the node's world matrix, so the whole scene becomes one object in scene
    /// coordinates (metres, +Y up, counter-clockwise front faces, as the tool's frame). Normals move by the inverse
    /// transpose, tangents by the matrix (handedness flipped with it), and a mirroring matrix (negative
    /// determinant) reverses the triangles' winding so they still face out. Strips, fans and non-indexed
    /// primitives become triangle lists (by SharpGLTF); points and lines are skipped with a warning.
    /// <para>Attributes: POSITION; NORMAL and TANGENT when every primitive has them (else normals are made by
    /// <see cref="InputMesh"/> and tangents dropped); TEXCOORD_0 to _7 and COLOR_0 when any primitive has them (zeros
    /// and white where one lacks them; a NaN or infinite UV becomes 0, such a colour white, such a normal or tangent
    /// a unit axis). UVs are stored with v flipped (origin bottom-left, as OBJ and Unity), which
    /// the GLB writer flips back. One submesh per material, in order of first use.</para>
    /// Skins and morph targets are ignored (the rest pose is taken), with a warning. Bad input throws
    /// <see cref="UsageException"/> with one line naming the file and the problem.
    /// </summary>
    public static class GltfInput
    {
        /// <summary>What <see cref="Read"/> found besides the mesh.</summary>
        public sealed class Content
        {
            public string[] SubMeshNames;
            public SurfaceMaterial[] Materials;
            public readonly List<string> Warnings = new List<string>();
        }

        public static bool IsGltfPath(string path)
        {
            string ext = Path.GetExtension(path ?? "").ToLowerInvariant();
            return ext == ".glb" || ext == ".gltf";
        }

        /// <summary>Loads <paramref name="path"/> and returns its mesh (<see cref="Allocator.Persistent"/>).</summary>
        public static MeshBuffers Read(string path, out Content content)
        {
            string name = Path.GetFileName(path);
            ModelRoot model = Load(path, name);
            content = new Content();
            try
            {
                return Build(model, name, content);
            }
            catch (Exception e) when (e is ModelException || e is ArgumentException || e is InvalidOperationException ||
                                      e is IndexOutOfRangeException || e is FormatException || e is OverflowException)
            {
                throw new UsageException(name + ": the glTF data is not valid: " + Clean(e.Message), e);
            }
        }

        static ModelRoot Load(string path, string name)
        {
            InputFile.Check(path);
            try
            {
                // External buffers and images are read through the same checks as INPUT (a regular file within the
                // size limit), so a reference to a device or FIFO neither blocks nor reads without end.
                string folder = Path.GetDirectoryName(Path.GetFullPath(path));
                ReadContext context = ReadContext.Create(asset =>
                    new ArraySegment<byte>(InputFile.ReadReferenced(Path.Combine(folder, asset), name, asset)));
                context.Validation = ValidationMode.Strict;
                return context.ReadSchema2(Path.GetFileName(path));
            }
            catch (UsageException) { throw; }
            catch (FileNotFoundException e)
            {
                throw new UsageException(name + ": a file it refers to is missing: " + Path.GetFileName(e.FileName ?? e.Message));
            }
            catch (DirectoryNotFoundException e)
            {
                throw new UsageException(name + ": a file it refers to is missing: " + Clean(e.Message));
            }
            catch (UnauthorizedAccessException)
            {
                throw new UsageException("INPUT cannot be read (permission denied): " + path);
            }
            catch (LinkException e) when (e.Message.StartsWith("Extensions:", StringComparison.Ordinal))
            {
                string list = Clean(e.Message.Substring("Extensions:".Length)).Trim();
                bool compression = list.Contains("KHR_draco_mesh_compression") || list.Contains("EXT_meshopt_compression");
                throw new UsageException(name + ": requires glTF extensions that shatter cannot read: " + list +
                                         (compression ? " (export it without mesh compression)" : ""), e);
            }
            catch (ModelException e)
            {
                string kind = Path.GetExtension(path).Equals(".glb", StringComparison.OrdinalIgnoreCase)
                    ? "not a valid GLB file" : "not a valid glTF file";
                throw new UsageException(name + ": " + kind + ": " + Clean(e.Message), e);
            }
            catch (Exception e) when (e is IOException || e is ArgumentException || e is InvalidOperationException ||
                                      e is FormatException || e is System.Text.Json.JsonException ||
                                      e is IndexOutOfRangeException || e is OverflowException || e is NotSupportedException)
            {
                throw new UsageException(name + ": cannot be read as glTF: " + Clean(e.Message), e);
            }
        }

        // SharpGLTF's messages end with "Model generated by <...> seems to be malformed; Please, check ...": the
        // reason is what comes before.
        static string Clean(string message)
        {
            string m = message ?? "";
            int cut = m.IndexOf("Model generated by", StringComparison.Ordinal);
            if (cut >= 0)
                m = m.Substring(0, cut);
            m = m.Trim();
            if (m.StartsWith("ModelRoot ", StringComparison.Ordinal))
                m = m.Substring("ModelRoot ".Length);
            return m.Length > 0 ? m : "malformed";
        }

        // One triangle primitive placed in the scene.
        struct Instance
        {
            public MeshPrimitive Primitive;
            public Matrix4x4 World;
        }

        static MeshBuffers Build(ModelRoot model, string name, Content content)
        {
            Scene scene = model.DefaultScene ?? (model.LogicalScenes.Count > 0 ? model.LogicalScenes[0] : null);
            if (scene == null)
                throw new UsageException(name + ": the file has no scene");

            var instances = new List<Instance>();
            int skipped = 0, skinned = 0, morphed = 0, singular = 0;
            // Depth first, parents before children, siblings in the file's order (children are pushed last-first).
            var stack = new Stack<Node>();
            PushReversed(stack, scene.VisualChildren);
            var seen = new HashSet<int>();
            while (stack.Count > 0)
            {
                Node node = stack.Pop();
                if (!seen.Add(node.LogicalIndex))
                    continue;
                PushReversed(stack, node.VisualChildren);
                GltfMesh mesh = node.Mesh;
                if (mesh == null)
                    continue;
                Matrix4x4 world = node.WorldMatrix;
                if (!IsFinite(world))
                    throw new UsageException(name + ": node " + Label(node.Name, node.LogicalIndex) + " has a transform that is not finite");
                if (node.Skin != null) skinned++;
                float det = world.GetDeterminant();
                if (!(Math.Abs(det) > 1e-30f))
                {
                    singular++;
                    continue;
                }
                foreach (MeshPrimitive primitive in mesh.Primitives)
                {
                    if (primitive.MorphTargetsCount > 0) morphed++;
                    if (!IsTriangles(primitive.DrawPrimitiveType))
                    {
                        skipped++;
                        continue;
                    }
                    if (primitive.GetVertexAccessor("POSITION") == null)
                        throw new UsageException(name + ": a primitive of mesh " + Label(mesh.Name, mesh.LogicalIndex) + " has no POSITION");
                    instances.Add(new Instance { Primitive = primitive, World = world });
                }
            }
            if (skipped > 0)
                content.Warnings.Add(skipped + " point or line primitive" + (skipped == 1 ? " was" : "s were") + " skipped: only triangles are fractured");
            if (skinned > 0)
                content.Warnings.Add("skins are ignored: " + skinned + " skinned mesh node" + (skinned == 1 ? " is" : "s are") + " taken in the rest pose of their node");
            if (morphed > 0)
                content.Warnings.Add("morph targets are ignored: the base shape of " + morphed + " primitive" + (morphed == 1 ? " is" : "s are") + " used");
            if (singular > 0)
                content.Warnings.Add(singular + " mesh node" + (singular == 1 ? " has" : "s have") + " a zero scale and " + (singular == 1 ? "was" : "were") + " skipped");
            if (instances.Count == 0)
                throw new UsageException(name + ": the default scene has no triangles" + (skipped > 0 ? " (only points or lines)" : ""));

            VertexLayout layout = Layout(instances, content);
            return Assemble(instances, layout, name, content);
        }

        static void PushReversed(Stack<Node> stack, IEnumerable<Node> nodes)
        {
            var list = new List<Node>(nodes);
            for (int i = list.Count - 1; i >= 0; i--)
                stack.Push(list[i]);
        }

        static bool IsTriangles(PrimitiveType type) =>
            type == PrimitiveType.TRIANGLES || type == PrimitiveType.TRIANGLE_STRIP || type == PrimitiveType.TRIANGLE_FAN;

        static bool IsFinite(in Matrix4x4 m) =>
            float.IsFinite(m.M11) && float.IsFinite(m.M12) && float.IsFinite(m.M13) && float.IsFinite(m.M14) &&
            float.IsFinite(m.M21) && float.IsFinite(m.M22) && float.IsFinite(m.M23) && float.IsFinite(m.M24) &&
            float.IsFinite(m.M31) && float.IsFinite(m.M32) && float.IsFinite(m.M33) && float.IsFinite(m.M34) &&
            float.IsFinite(m.M41) && float.IsFinite(m.M42) && float.IsFinite(m.M43) && float.IsFinite(m.M44);

        /// <summary>A glTF object's name for a one-line message: quoted, control characters as '?', at most 64
        /// characters; its index (#3) when it has no name.</summary>
        public static string Label(string name, int index)
        {
            if (string.IsNullOrEmpty(name))
                return "#" + index.ToString(System.Globalization.CultureInfo.InvariantCulture);
            var sb = new System.Text.StringBuilder("'");
            foreach (char c in name.Length > 64 ? name.Substring(0, 64) + "..." : name)
                sb.Append(char.IsControl(c) ? '?' : c);
            return sb.Append('\'').ToString();
        }

        static VertexLayout Layout(List<Instance> instances, Content content)
        {
            bool normals = true, tangents = true, colors = false;
            var dims = new UvDimensions();
            foreach (Instance instance in instances)
            {
                MeshPrimitive p = instance.Primitive;
                normals &= p.GetVertexAccessor("NORMAL") != null;
                tangents &= p.GetVertexAccessor("TANGENT") != null;
                colors |= p.GetVertexAccessor("COLOR_0") != null;
                for (int c = 0; c < VertexLayout.MaxUvChannels; c++)
                    if (p.GetVertexAccessor("TEXCOORD_" + c) != null)
                        dims[c] = 2;
            }
            bool anyTangents = false;
            foreach (Instance instance in instances)
                anyTangents |= instance.Primitive.GetVertexAccessor("TANGENT") != null;
            tangents &= normals;
            if (anyTangents && !tangents)
                content.Warnings.Add("tangents are dropped: not every primitive has TANGENT and NORMAL");
            return VertexLayout.Create(normals, tangents, colors, dims);
        }

        static unsafe MeshBuffers Assemble(List<Instance> instances, VertexLayout layout, string name, Content content)
        {
            // Submesh groups by material, in order of first use; -1 is glTF's default material.
            var groupOf = new Dictionary<int, int>();
            var groupMaterials = new List<GltfMaterial>();
            var groupTriangles = new List<List<int>>();
            var images = new Dictionary<int, TextureImage>();

            var mesh = new MeshBuffers(layout, 1024, 3072, 4, Allocator.Persistent);
            bool ok = false;
            try
            {
                float* attributes = stackalloc float[math.max(1, layout.Stride)];
                foreach (Instance instance in instances)
                {
                    MeshPrimitive p = instance.Primitive;
                    int key = p.Material != null ? p.Material.LogicalIndex : -1;
                    if (!groupOf.TryGetValue(key, out int group))
                    {
                        group = groupMaterials.Count;
                        groupOf[key] = group;
                        groupMaterials.Add(p.Material);
                        groupTriangles.Add(new List<int>());
                    }
                    AddPrimitive(ref mesh, p, instance.World, attributes, groupTriangles[group], name);
                }
                int total = 0;
                foreach (List<int> triangles in groupTriangles)
                    total += triangles.Count;
                if (total == 0)
                    throw new UsageException(name + ": the default scene has no triangles (every one is degenerate)");
                foreach (List<int> triangles in groupTriangles)
                {
                    foreach (int index in triangles)
                        mesh.Indices.Add(index);
                    mesh.CloseSubMesh();
                }
                ok = true;
            }
            finally
            {
                if (!ok)
                    mesh.Dispose();
            }

            content.SubMeshNames = new string[groupMaterials.Count];
            content.Materials = new SurfaceMaterial[groupMaterials.Count];
            for (int g = 0; g < groupMaterials.Count; g++)
            {
                GltfMaterial m = groupMaterials[g];
                content.SubMeshNames[g] = m == null ? "surface" : !string.IsNullOrEmpty(m.Name) ? m.Name : "material-" + m.LogicalIndex;
                content.Materials[g] = Surface(m, images, content);
            }
            return mesh;
        }

        // The attributes of one primitive, read once, and where each of its vertices went in the mesh.
        sealed class PrimitiveData
        {
            public IList<Vector3> Positions, Normals;
            public IList<Vector4> Tangents, Colors;
            public readonly IList<Vector2>[] Uvs = new IList<Vector2>[VertexLayout.MaxUvChannels];
            public Matrix4x4 World, NormalMatrix;
            public float Handedness;
            public int[] Remap;
        }

        static unsafe void AddPrimitive(ref MeshBuffers mesh, MeshPrimitive p, in Matrix4x4 world, float* a,
            List<int> triangles, string name)
        {
            VertexLayout layout = mesh.Layout;
            var d = new PrimitiveData { World = world };
            d.Positions = p.GetVertexAccessor("POSITION").AsVector3Array();
            d.Normals = layout.HasNormals ? p.GetVertexAccessor("NORMAL").AsVector3Array() : null;
            d.Tangents = layout.HasTangents ? p.GetVertexAccessor("TANGENT").AsVector4Array() : null;
            Accessor colorAccessor = p.GetVertexAccessor("COLOR_0");
            d.Colors = layout.HasColors && colorAccessor != null ? colorAccessor.AsColorArray(1f) : null;
            for (int c = 0; c < d.Uvs.Length; c++)
            {
                Accessor uv = layout.HasUv(c) ? p.GetVertexAccessor("TEXCOORD_" + c) : null;
                d.Uvs[c] = uv != null ? uv.AsVector2Array() : null;
            }
            int count = d.Positions.Count;
            bool mismatch = (d.Normals != null && d.Normals.Count != count) || (d.Tangents != null && d.Tangents.Count != count) ||
                            (d.Colors != null && d.Colors.Count != count);
            for (int c = 0; c < d.Uvs.Length; c++)
                mismatch |= d.Uvs[c] != null && d.Uvs[c].Count != count;
            if (mismatch)
                throw new UsageException(name + ": a primitive's attributes have different vertex counts");

            Matrix4x4.Invert(world, out Matrix4x4 inverse);
            d.NormalMatrix = Matrix4x4.Transpose(inverse);
            bool mirrored = world.GetDeterminant() < 0f;
            d.Handedness = mirrored ? -1f : 1f;
            d.Remap = new int[count];
            for (int i = 0; i < count; i++)
                d.Remap[i] = -1;

            foreach ((int A, int B, int C) t in p.GetTriangleIndices())
            {
                if ((uint)t.A >= (uint)count || (uint)t.B >= (uint)count || (uint)t.C >= (uint)count)
                    throw new UsageException(name + ": a triangle index is out of range of its primitive's vertices");
                if (t.A == t.B || t.B == t.C || t.A == t.C)
                    continue; // strips use repeated indices as joins; they draw nothing
                triangles.Add(Vertex(ref mesh, d, t.A, a));
                triangles.Add(Vertex(ref mesh, d, mirrored ? t.C : t.B, a));
                triangles.Add(Vertex(ref mesh, d, mirrored ? t.B : t.C, a));
            }
        }

        // Index in the mesh of vertex v of the primitive, added (transformed into the scene) on first use.
        static unsafe int Vertex(ref MeshBuffers mesh, PrimitiveData d, int v, float* a)
        {
            if (d.Remap[v] >= 0)
                return d.Remap[v];
            VertexLayout layout = mesh.Layout;
            Vector3 position = Vector3.Transform(d.Positions[v], d.World);
            if (layout.HasNormals)
            {
                Vector3 n = SafeNormalize(Vector3.TransformNormal(d.Normals[v], d.NormalMatrix), Vector3.Zero);
                a[layout.NormalOffset] = n.X;
                a[layout.NormalOffset + 1] = n.Y;
                a[layout.NormalOffset + 2] = n.Z;
            }
            if (layout.HasTangents)
            {
                Vector4 t = d.Tangents[v];
                Vector3 dir = SafeNormalize(Vector3.TransformNormal(new Vector3(t.X, t.Y, t.Z), d.World), Vector3.UnitX);
                a[layout.TangentOffset] = dir.X;
                a[layout.TangentOffset + 1] = dir.Y;
                a[layout.TangentOffset + 2] = dir.Z;
                a[layout.TangentOffset + 3] = (t.W < 0f ? -1f : 1f) * d.Handedness;
            }
            if (layout.HasColors)
            {
                Vector4 c = d.Colors != null ? d.Colors[v] : Vector4.One;
                if (!(float.IsFinite(c.X) && float.IsFinite(c.Y) && float.IsFinite(c.Z) && float.IsFinite(c.W)))
                    c = Vector4.One; // glTF's meaning of no colour
                a[layout.ColorOffset] = c.X;
                a[layout.ColorOffset + 1] = c.Y;
                a[layout.ColorOffset + 2] = c.Z;
                a[layout.ColorOffset + 3] = c.W;
            }
            for (int c = 0; c < VertexLayout.MaxUvChannels; c++)
            {
                if (!layout.HasUv(c))
                    continue;
                Vector2 uv = d.Uvs[c] != null ? d.Uvs[c][v] : Vector2.Zero;
                if (!(float.IsFinite(uv.X) && float.IsFinite(uv.Y)))
                    uv = Vector2.Zero;
                a[layout.UvOffset(c)] = uv.X;
                a[layout.UvOffset(c) + 1] = 1f - uv.Y;
            }
            d.Remap[v] = mesh.AddVertex(new float3(position.X, position.Y, position.Z), a);
            return d.Remap[v];
        }

        static Vector3 SafeNormalize(Vector3 v, Vector3 fallback)
        {
            // Scaled by its largest component first, so that neither 3e38 (whose square overflows) nor 1e-30
            // (whose square underflows) is lost.
            float largest = Math.Max(Math.Abs(v.X), Math.Max(Math.Abs(v.Y), Math.Abs(v.Z)));
            if (!(largest > 0f && float.IsFinite(largest)))
                return fallback;
            Vector3 scaled = v / largest;
            return scaled / scaled.Length();
        }

        static SurfaceMaterial Surface(GltfMaterial material, Dictionary<int, TextureImage> images, Content content)
        {
            var surface = new SurfaceMaterial { Source = material, Name = material?.Name };
            if (material == null)
                return surface;
            MaterialChannel? channel = material.FindChannel("BaseColor") ?? material.FindChannel("Diffuse");
            if (channel == null)
                return surface;
            Vector4 factor = channel.Value.Color;
            surface.BaseColorFactor = new float4(factor.X, factor.Y, factor.Z, factor.W);
            Texture texture = channel.Value.Texture;
            Image image = texture?.PrimaryImage ?? texture?.FallbackImage;
            if (image == null || image.Content.IsEmpty)
                return surface;
            if (!images.TryGetValue(image.LogicalIndex, out TextureImage decoded))
            {
                decoded = TextureImage.Create(image.Content.Content.ToArray(), image.Content.FileExtension);
                images[image.LogicalIndex] = decoded;
                if (!decoded.IsDecoded)
                    content.Warnings.Add("the base colour image of material " + Label(material.Name, material.LogicalIndex) +
                                         " (" + image.Content.FileExtension + ") cannot be decoded: the preview and the cap colour use its factor alone");
            }
            surface.BaseColorTexture = decoded;
            surface.BaseColorUvSet = channel.Value.TextureCoordinate;
            return surface;
        }
    }
}
