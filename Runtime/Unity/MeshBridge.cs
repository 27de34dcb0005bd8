// Unity Mesh to MeshBuffers and back, through the job-friendly MeshData API; any vertex layout in, float layout out.
using System;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;
using Unity.Mathematics;
using UnityEngine;
using UnityEngine.Rendering;

namespace RealtimeDestruction
{
    /// <summary>
    /// Moves mesh data between Unity meshes and <see cref="MeshBuffers"/> without touching the managed Mesh arrays.
    /// <list type="bullet">
    /// <item>In: <see cref="Read(Mesh, AllocatorManager.AllocatorHandle)"/> snapshots the mesh with
    /// Mesh.AcquireReadOnlyMeshData and reads every attribute present (position, normal, tangent, colour, UV 0 to 7)
    /// with MeshData.GetVertices/GetNormals/GetTangents/GetColors/GetUVs, which convert from whatever format and stream
    /// the mesh stores them in (half, normalized, interleaved or not), then interleaves them with
    /// <see cref="VertexStreamLayout"/>. Indices come from GetIndices, 16- or 32-bit alike, base vertex applied.
    /// Submeshes that are not triangle lists are read as empty (with a warning). The source mesh is not modified.</item>
    /// <item>Out: <see cref="Write(in MeshBuffers, Mesh)"/> and <see cref="CreateMeshes"/> write through
    /// Mesh.AllocateWritableMeshData: positions Float32 x 3 in stream 0, the other attributes present as Float32 in
    /// stream 1; 16-bit indices unless a mesh has more than 65535 vertices; one triangle submesh per range, with its
    /// bounds and vertex range; the mesh bounds set.</item>
    /// </list>
    /// A mesh that is not readable (Read/Write disabled in its import settings) cannot be fractured; see
    /// <see cref="NotReadableMessage"/>. Main thread only, except <see cref="WriteMeshData"/>, which jobs call.
    /// </summary>
    public static class MeshBridge
    {
        /// <summary>Meshes with more vertices than this get 32-bit indices.</summary>
        public const int MaxVerticesFor16BitIndices = 65535;

        /// <summary>The error for a mesh whose data scripts cannot read, naming the mesh and the setting to change.</summary>
        public static string NotReadableMessage(Mesh mesh)
        {
            string name = mesh != null ? mesh.name : "(null)";
            return "Mesh '" + name + "' cannot be fractured because it is not readable (Mesh.isReadable is false). " +
                   "Select the model it comes from, enable 'Read/Write' in the Model tab of its import settings and " +
                   "click Apply (for a mesh made by a script, do not call UploadMeshData(true) on it).";
        }

        /// <summary>
        /// Reads <paramref name="mesh"/> into new buffers allocated with <paramref name="allocator"/> (the caller
        /// disposes them). Throws ArgumentNullException for a null mesh and InvalidOperationException with
        /// <see cref="NotReadableMessage"/> for a mesh that is not readable.
        /// </summary>
        public static MeshBuffers Read(Mesh mesh, AllocatorManager.AllocatorHandle allocator)
        {
            if (mesh == null)
                throw new ArgumentNullException(nameof(mesh), "No mesh to read.");
            if (!mesh.isReadable)
                throw new InvalidOperationException(NotReadableMessage(mesh));
            using (Mesh.MeshDataArray snapshot = Mesh.AcquireReadOnlyMeshData(mesh))
            {
                return Read(snapshot[0], allocator, mesh.name);
            }
        }

        /// <summary>Reads one MeshData (read-only or writable) into new buffers; <paramref name="name"/> is used in
        /// warnings.</summary>
        public static unsafe MeshBuffers Read(Mesh.MeshData data, AllocatorManager.AllocatorHandle allocator, string name)
        {
            int vertexCount = data.vertexCount;
            int subMeshCount = data.subMeshCount;
            int indexCount = 0;
            for (int s = 0; s < subMeshCount; s++)
            {
                SubMeshDescriptor d = data.GetSubMesh(s);
                if (d.topology == MeshTopology.Triangles)
                    indexCount += d.indexCount;
            }

            // One Float32 stream per attribute, as the MeshData getters deliver them.
            var streams = new VertexStreamLayout();
            var arrays = new NativeArray<float>[VertexStreamLayout.MaxStreams];
            byte** pointers = stackalloc byte*[VertexStreamLayout.MaxStreams];
            try
            {
                int stream = 0;
                var positions = new NativeArray<Vector3>(vertexCount, Allocator.Temp, NativeArrayOptions.UninitializedMemory);
                data.GetVertices(positions);
                arrays[stream] = positions.Reinterpret<float>(UnsafeUtility.SizeOf<Vector3>());
                streams.Add(VertexChannel.Position, VertexElementFormat.Float32, 3, stream++);
                if (data.HasVertexAttribute(VertexAttribute.Normal))
                {
                    var normals = new NativeArray<Vector3>(vertexCount, Allocator.Temp, NativeArrayOptions.UninitializedMemory);
                    data.GetNormals(normals);
                    arrays[stream] = normals.Reinterpret<float>(UnsafeUtility.SizeOf<Vector3>());
                    streams.Add(VertexChannel.Normal, VertexElementFormat.Float32, 3, stream++);
                }
                if (data.HasVertexAttribute(VertexAttribute.Tangent))
                {
                    var tangents = new NativeArray<Vector4>(vertexCount, Allocator.Temp, NativeArrayOptions.UninitializedMemory);
                    data.GetTangents(tangents);
                    arrays[stream] = tangents.Reinterpret<float>(UnsafeUtility.SizeOf<Vector4>());
                    streams.Add(VertexChannel.Tangent, VertexElementFormat.Float32, 4, stream++);
                }
                if (data.HasVertexAttribute(VertexAttribute.Color))
                {
                    var colors = new NativeArray<Color>(vertexCount, Allocator.Temp, NativeArrayOptions.UninitializedMemory);
                    data.GetColors(colors);
                    arrays[stream] = colors.Reinterpret<float>(UnsafeUtility.SizeOf<Color>());
                    streams.Add(VertexChannel.Color, VertexElementFormat.Float32, 4, stream++);
                }
                for (int channel = 0; channel < VertexLayout.MaxUvChannels; channel++)
                {
                    var attribute = (VertexAttribute)((int)VertexAttribute.TexCoord0 + channel);
                    if (!data.HasVertexAttribute(attribute))
                        continue;
                    int dimension = math.clamp(data.GetVertexAttributeDimension(attribute), 2, 4);
                    arrays[stream] = ReadUvs(data, channel, dimension, vertexCount);
                    streams.Add(VertexChannel.TexCoord0 + channel, VertexElementFormat.Float32, dimension, stream++);
                }
                for (int s = 0; s < stream; s++)
                    pointers[s] = (byte*)arrays[s].GetUnsafeReadOnlyPtr();

                var result = new MeshBuffers(streams.ToVertexLayout(), vertexCount, indexCount, subMeshCount, allocator);
                VertexStreamCodec.Unpack(streams, pointers, vertexCount, ref result);
                ReadIndices(data, ref result, name);
                return result;
            }
            finally
            {
                for (int s = 0; s < arrays.Length; s++)
                    if (arrays[s].IsCreated)
                        arrays[s].Dispose();
            }
        }

        static NativeArray<float> ReadUvs(Mesh.MeshData data, int channel, int dimension, int vertexCount)
        {
            switch (dimension)
            {
                case 2:
                {
                    var uvs = new NativeArray<Vector2>(vertexCount, Allocator.Temp, NativeArrayOptions.UninitializedMemory);
                    data.GetUVs(channel, uvs);
                    return uvs.Reinterpret<float>(UnsafeUtility.SizeOf<Vector2>());
                }
                case 3:
                {
                    var uvs = new NativeArray<Vector3>(vertexCount, Allocator.Temp, NativeArrayOptions.UninitializedMemory);
                    data.GetUVs(channel, uvs);
                    return uvs.Reinterpret<float>(UnsafeUtility.SizeOf<Vector3>());
                }
                default:
                {
                    var uvs = new NativeArray<Vector4>(vertexCount, Allocator.Temp, NativeArrayOptions.UninitializedMemory);
                    data.GetUVs(channel, uvs);
                    return uvs.Reinterpret<float>(UnsafeUtility.SizeOf<Vector4>());
                }
            }
        }

        static void ReadIndices(Mesh.MeshData data, ref MeshBuffers result, string name)
        {
            int subMeshCount = data.subMeshCount;
            for (int s = 0; s < subMeshCount; s++)
            {
                SubMeshDescriptor d = data.GetSubMesh(s);
                if (d.topology != MeshTopology.Triangles)
                {
                    Debug.LogWarning("Mesh '" + name + "': submesh " + s + " is made of " + d.topology +
                                     ", not triangles; it is left out of the fracture.");
                    result.CloseSubMesh();
                    continue;
                }
                if (d.indexCount > 0)
                {
                    var indices = new NativeArray<int>(d.indexCount, Allocator.Temp, NativeArrayOptions.UninitializedMemory);
                    data.GetIndices(indices, s, true);
                    result.Indices.AddRange(indices);
                    indices.Dispose();
                }
                result.CloseSubMesh();
            }
        }

        /// <summary>
        /// The actual layout of a MeshData's vertex buffers (elements at the offsets and streams Unity reports, with
        /// each stream's stride), for the attributes a <see cref="VertexStreamLayout"/> can hold (skinning attributes
        /// are left out). Throws NotSupportedException for an attribute in an integer format.
        /// </summary>
        public static VertexStreamLayout DescribeVertexStreams(Mesh.MeshData data)
        {
            if (!TryDescribeVertexStreams(data, out VertexStreamLayout layout, out VertexAttribute attribute))
            {
                VertexAttributeFormat format = data.GetVertexAttributeFormat(attribute);
                if ((int)format > (int)VertexAttributeFormat.SNorm16)
                    throw new NotSupportedException("Vertex attribute " + attribute + " is stored as " + format +
                                                    ", an integer format; only float and normalized formats are supported.");
                throw new NotSupportedException("Vertex attribute " + attribute + " has a layout the package cannot read " +
                                                "(its stream, offset or dimension is out of range).");
            }
            return layout;
        }

        /// <summary><see cref="DescribeVertexStreams"/> without the exception, for Burst jobs: false, with the
        /// attribute in <paramref name="unsupported"/>, for an attribute in an integer format or one the layout
        /// refuses (<see cref="VertexStreamLayout.TryAdd"/>).</summary>
        internal static bool TryDescribeVertexStreams(Mesh.MeshData data, out VertexStreamLayout layout,
            out VertexAttribute unsupported)
        {
            layout = new VertexStreamLayout();
            unsupported = VertexAttribute.Position;
            for (int a = (int)VertexAttribute.Position; a <= (int)VertexAttribute.TexCoord7; a++)
            {
                var attribute = (VertexAttribute)a;
                if (!data.HasVertexAttribute(attribute))
                    continue;
                VertexAttributeFormat format = data.GetVertexAttributeFormat(attribute);
                if ((int)format > (int)VertexAttributeFormat.SNorm16)
                {
                    unsupported = attribute;
                    return false;
                }
                if (!layout.TryAdd(new VertexStreamElement((VertexChannel)a, (VertexElementFormat)(int)format,
                        data.GetVertexAttributeDimension(attribute), data.GetVertexAttributeStream(attribute),
                        data.GetVertexAttributeOffset(attribute))))
                {
                    unsupported = attribute;
                    return false;
                }
            }
            int streamCount = layout.StreamCount;
            for (int s = 0; s < streamCount; s++)
            {
                if (layout.TrySetStride(s, data.GetVertexBufferStride(s)))
                    continue;
                for (int e = 0; e < layout.ElementCount; e++)
                {
                    if (layout.GetElement(e).Stream == s)
                    {
                        unsupported = (VertexAttribute)(int)layout.GetElement(e).Channel;
                        break;
                    }
                }
                return false;
            }
            return true;
        }

        /// <summary>The SetVertexBufferParams descriptors of <paramref name="layout"/>'s elements, in its order
        /// (allocated with <paramref name="allocator"/>; the caller disposes it).</summary>
        public static NativeArray<VertexAttributeDescriptor> Descriptors(in VertexStreamLayout layout, Allocator allocator)
        {
            var result = new NativeArray<VertexAttributeDescriptor>(layout.ElementCount, allocator);
            for (int i = 0; i < layout.ElementCount; i++)
            {
                VertexStreamElement e = layout.GetElement(i);
                result[i] = new VertexAttributeDescriptor((VertexAttribute)(int)e.Channel,
                    (VertexAttributeFormat)(int)e.Format, e.Dimension, e.Stream);
            }
            return result;
        }

        /// <summary>
        /// Replaces the contents of <paramref name="target"/> with <paramref name="source"/> through
        /// Mesh.AllocateWritableMeshData(1) (see the type's summary for the layout), and sets its bounds. The target
        /// must be a mesh the caller owns, never a model asset.
        /// </summary>
        public static unsafe void Write(in MeshBuffers source, Mesh target)
        {
            if (target == null)
                throw new ArgumentNullException(nameof(target), "No mesh to write to.");
            Mesh.MeshDataArray writable = Mesh.AllocateWritableMeshData(1);
            Bounds bounds;
            try
            {
                bounds = WriteMeshData(source.Layout, (float3*)source.Positions.GetUnsafeReadOnlyPtr(),
                    (float*)source.Attributes.GetUnsafeReadOnlyPtr(), source.VertexCount,
                    (int*)source.Indices.GetUnsafeReadOnlyPtr(), (SubMeshRange*)source.SubMeshes.GetUnsafeReadOnlyPtr(),
                    source.SubMeshCount, writable[0]);
            }
            catch
            {
                writable.Dispose();
                throw;
            }
            Mesh.ApplyAndDisposeWritableMeshData(writable, target, MeshUpdateFlags.DontRecalculateBounds);
            target.bounds = bounds;
        }

        /// <summary>
        /// New meshes, one per entry of <paramref name="batch"/>, named <paramref name="namePrefix"/> and their index.
        /// All are written by one parallel Burst job (<see cref="PendingMeshWrite"/>), completed before this returns
        /// (the main thread helps), then applied at once. The caller owns the meshes (Destroy them when done).
        /// </summary>
        public static Mesh[] CreateMeshes(in MeshBatch batch, string namePrefix)
        {
            using (PendingMeshWrite write = PendingMeshWrite.Schedule(batch, default, namePrefix))
                return write.Complete();
        }

        /// <summary>
        /// Writes one mesh into a writable MeshData: vertex buffers (positions Float32 x 3 in stream 0, the layout's
        /// other attributes as Float32 in stream 1), indices (16-bit unless more than
        /// <see cref="MaxVerticesFor16BitIndices"/> vertices), one triangle submesh per range with its bounds and vertex
        /// range. Returns the bounds of all vertices. Throws NotSupportedException if Unity made a vertex layout the
        /// package cannot encode into (<see cref="TryWriteMeshData"/>, which jobs call, reports it instead).
        /// </summary>
        public static unsafe Bounds WriteMeshData(in VertexLayout layout, float3* positions, float* attributes, int vertexCount,
            int* indices, SubMeshRange* subMeshes, int subMeshCount, Mesh.MeshData target)
        {
            if (!TryWriteMeshData(layout, positions, attributes, vertexCount, indices, subMeshes, subMeshCount, target,
                    out Bounds bounds))
                throw new NotSupportedException("The written vertex layout holds an integer format.");
            return bounds;
        }

        /// <summary>
        /// <see cref="WriteMeshData"/> for Burst jobs: false, with nothing but the vertex buffer parameters set, if
        /// the vertex layout Unity made cannot be encoded into (only float formats are asked for, so it is not
        /// expected); the job reports that as a status, never by throwing.
        /// </summary>
        internal static unsafe bool TryWriteMeshData(in VertexLayout layout, float3* positions, float* attributes,
            int vertexCount, int* indices, SubMeshRange* subMeshes, int subMeshCount, Mesh.MeshData target, out Bounds bounds)
        {
            bounds = default;
            VertexStreamLayout wanted = VertexStreamLayout.ForMeshBuffers(layout, true);
            using (NativeArray<VertexAttributeDescriptor> descriptors = Descriptors(wanted, Allocator.Temp))
            {
                target.SetVertexBufferParams(vertexCount, descriptors);
            }
            // Encode with the layout Unity actually made, not the one asked for, in case it pads or reorders. Only
            // float formats were asked for, so the description is not expected to fail.
            if (!TryDescribeVertexStreams(target, out VertexStreamLayout actual, out _))
                return false;
            byte** streams = stackalloc byte*[VertexStreamLayout.MaxStreams];
            int streamCount = actual.StreamCount;
            for (int s = 0; s < streamCount; s++)
                streams[s] = vertexCount > 0 ? (byte*)target.GetVertexData<byte>(s).GetUnsafePtr() : null;
            VertexStreamCodec.Pack(actual, layout, positions, attributes, vertexCount, streams);

            int indexCount = 0;
            for (int s = 0; s < subMeshCount; s++)
                indexCount = math.max(indexCount, subMeshes[s].IndexStart + subMeshes[s].IndexCount);
            bool wide = vertexCount > MaxVerticesFor16BitIndices;
            target.SetIndexBufferParams(indexCount, wide ? IndexFormat.UInt32 : IndexFormat.UInt16);
            if (indexCount > 0)
            {
                if (wide)
                {
                    NativeArray<int> destination = target.GetIndexData<int>();
                    UnsafeUtility.MemCpy(destination.GetUnsafePtr(), indices, (long)indexCount * sizeof(int));
                }
                else
                {
                    NativeArray<ushort> destination = target.GetIndexData<ushort>();
                    var p = (ushort*)destination.GetUnsafePtr();
                    for (int i = 0; i < indexCount; i++)
                        p[i] = (ushort)indices[i];
                }
            }

            target.subMeshCount = subMeshCount;
            var all = Aabb.Empty;
            for (int s = 0; s < subMeshCount; s++)
            {
                SubMeshRange range = subMeshes[s];
                var box = Aabb.Empty;
                int first = int.MaxValue, last = -1;
                for (int i = range.IndexStart; i < range.IndexStart + range.IndexCount; i++)
                {
                    int v = indices[i];
                    box.Encapsulate(positions[v]);
                    first = math.min(first, v);
                    last = math.max(last, v);
                }
                var descriptor = new SubMeshDescriptor(range.IndexStart, range.IndexCount, MeshTopology.Triangles);
                if (last >= 0)
                {
                    descriptor.bounds = ToBounds(box);
                    descriptor.firstVertex = first;
                    descriptor.vertexCount = last - first + 1;
                    all.Encapsulate(box);
                }
                target.SetSubMesh(s, descriptor, MeshUpdateFlags.DontRecalculateBounds);
            }
            for (int v = 0; v < vertexCount; v++)
                all.Encapsulate(positions[v]);
            bounds = all.IsEmpty ? new Bounds() : ToBounds(all);
            return true;
        }

        /// <summary>Unity bounds of a non-empty box.</summary>
        public static Bounds ToBounds(Aabb box)
        {
            float3 center = box.Center;
            float3 size = box.Size;
            return new Bounds(new Vector3(center.x, center.y, center.z), new Vector3(size.x, size.y, size.z));
        }
    }
}
