// Mirrors: UnityCsReference 2022.3 Runtime/Export/Graphics/Mesh.cs (AcquireReadOnlyMeshData(Mesh),
// AllocateWritableMeshData(int), ApplyAndDisposeWritableMeshData(MeshDataArray, Mesh|Mesh[], MeshUpdateFlags),
// UploadMeshData), Runtime/Export/Graphics/Mesh.bindings.cs (constructor, isReadable, vertexCount, subMeshCount,
// bounds) and Runtime/Export/Graphics/MeshData.cs (Mesh.MeshDataArray, Mesh.MeshData).
// Written for the .NET stand-in. A Mesh keeps its data in managed arrays: vertex streams laid out as Unity lays them
// out (per stream, attributes in VertexAttribute order, no padding; each attribute's size a multiple of 4 bytes; up to
// 4 streams), an index buffer of 16- or 32-bit indices, and submesh descriptors. MeshData works on an unmanaged
// snapshot (read-only) or new buffers (writable), allocated through UnsafeUtility.Malloc with Allocator.Persistent so
// that an undisposed MeshDataArray shows up as a leak, as Unity's leak detection reports it; GetVertexData and
// GetIndexData return views that fail once the array is disposed.
// Deviations: read-only MeshData does not refuse writes into the views GetVertexData returns (Unity does, through its
// safety system); GetVertices/GetNormals/... fill components the stored attribute lacks with 0 (Unity's conversion of
// missing components is not documented); SetSubMesh without DontRecalculateBounds computes the submesh bounds and
// vertex range from Float32/Float16/normalized positions, and ApplyAndDispose without DontRecalculateBounds sets the
// mesh bounds to the union of the submesh bounds (inferred from the documentation, not read from Unity's native code).
using System;
using System.Collections.Generic;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using UnityEngine.Rendering;

namespace UnityEngine
{
    /// <summary>A triangle mesh.</summary>
    public sealed partial class Mesh : Object
    {
        // Managed contents: what the native mesh holds in Unity.
        VertexAttributeDescriptor[] m_Attributes = Array.Empty<VertexAttributeDescriptor>();
        int m_VertexCount;
        byte[][] m_Streams = Array.Empty<byte[]>();
        IndexFormat m_IndexFormat = IndexFormat.UInt16;
        byte[] m_Indices = Array.Empty<byte>();
        SubMeshDescriptor[] m_SubMeshes = { new SubMeshDescriptor(0, 0) };
        Bounds m_Bounds;
        bool m_Readable = true;

        public Mesh()
        {
        }

        public bool isReadable => m_Readable;

        internal bool canAccess => m_Readable;

        public int vertexCount => m_VertexCount;

        public int subMeshCount
        {
            get => m_SubMeshes.Length;
            set
            {
                if (value < 0)
                    throw new ArgumentException("subMeshCount can't be set to negative value");
                Array.Resize(ref m_SubMeshes, value);
            }
        }

        public Bounds bounds
        {
            get => m_Bounds;
            set => m_Bounds = value;
        }

        /// <summary>Sends the data to the GPU; with <paramref name="markNoLongerReadable"/> the CPU copy is dropped and
        /// the mesh is no longer readable (the stand-in keeps the data but refuses access, as Unity does).</summary>
        public void UploadMeshData(bool markNoLongerReadable)
        {
            if (canAccess && markNoLongerReadable)
                m_Readable = false;
        }

        public static MeshDataArray AcquireReadOnlyMeshData(Mesh mesh) => new MeshDataArray(mesh);

        public static MeshDataArray AllocateWritableMeshData(int meshCount) => new MeshDataArray(meshCount);

        public static void ApplyAndDisposeWritableMeshData(MeshDataArray data, Mesh mesh, MeshUpdateFlags flags = MeshUpdateFlags.Default)
        {
            if (mesh == null)
                throw new ArgumentNullException(nameof(mesh), "Mesh is null");
            if (data.Length != 1)
                throw new InvalidOperationException($"{nameof(MeshDataArray)} length must be 1 to apply to one mesh, was {data.Length}");
            data.ApplyToMeshesAndDispose(new[] { mesh }, flags);
        }

        public static void ApplyAndDisposeWritableMeshData(MeshDataArray data, Mesh[] meshes, MeshUpdateFlags flags = MeshUpdateFlags.Default)
        {
            if (meshes == null)
                throw new ArgumentNullException(nameof(meshes), "Mesh array is null");
            if (data.Length != meshes.Length)
                throw new InvalidOperationException($"{nameof(MeshDataArray)} length ({data.Length}) must match destination meshes array length ({meshes.Length})");
            data.ApplyToMeshesAndDispose(meshes, flags);
        }

        static string NotAccessible(Mesh mesh) =>
            $"Not allowed to access vertex data on mesh '{mesh.name}' (isReadable is false; Read/Write must be enabled in import settings)";

        /// <summary>Snapshots (or allocates) the buffers of one MeshData.</summary>
        internal sealed unsafe class Storage
        {
            public bool Writable;
            public int VertexCount;
            public VertexAttributeDescriptor[] Attributes = Array.Empty<VertexAttributeDescriptor>();
            public int[] Offsets = Array.Empty<int>();
            public readonly int[] Strides = new int[MaxStreams];
            public readonly byte*[] Streams = new byte*[MaxStreams];
            public readonly long[] StreamBytes = new long[MaxStreams];
            public IndexFormat IndexFormat = IndexFormat.UInt16;
            public byte* Indices;
            public long IndexBytes;
            public List<SubMeshDescriptor> SubMeshes = new List<SubMeshDescriptor>();

            public const int MaxStreams = 4;

            public int StreamCount
            {
                get
                {
                    int count = 0;
                    foreach (VertexAttributeDescriptor a in Attributes)
                        count = Math.Max(count, a.stream + 1);
                    return count;
                }
            }

            public int IndexOfAttribute(VertexAttribute attribute)
            {
                for (int i = 0; i < Attributes.Length; i++)
                    if (Attributes[i].attribute == attribute)
                        return i;
                return -1;
            }

            public int IndexSize => IndexFormat == IndexFormat.UInt16 ? 2 : 4;
            public int IndexCount => (int)(IndexBytes / IndexSize);

            /// <summary>Lays out the vertex buffers as Unity does and allocates them (zeroed).</summary>
            public void SetVertexLayout(int vertexCount, VertexAttributeDescriptor[] attributes)
            {
                if (vertexCount < 0)
                    throw new ArgumentOutOfRangeException(nameof(vertexCount), "vertex count can't be negative");
                var sorted = (VertexAttributeDescriptor[])attributes.Clone();
                for (int i = 0; i < sorted.Length; i++)
                {
                    VertexAttributeDescriptor a = sorted[i];
                    if (a.dimension < 1 || a.dimension > 4)
                        throw new ArgumentException($"Invalid vertex attribute {a.attribute} dimension {a.dimension}: must be 1 to 4");
                    if (a.stream < 0 || a.stream >= MaxStreams)
                        throw new ArgumentException($"Invalid vertex attribute {a.attribute} stream {a.stream}: must be 0 to 3");
                    if (FormatSize(a.format) * a.dimension % 4 != 0)
                        throw new ArgumentException($"Vertex attribute {a.attribute} of {a.format} x {a.dimension} is not a multiple of 4 bytes");
                    for (int j = 0; j < i; j++)
                        if (sorted[j].attribute == a.attribute)
                            throw new ArgumentException($"Vertex attribute {a.attribute} is given twice");
                }
                Array.Sort(sorted, (l, r) => ((int)l.attribute).CompareTo((int)r.attribute));
                FreeVertices();
                VertexCount = vertexCount;
                Attributes = sorted;
                Offsets = new int[sorted.Length];
                Array.Clear(Strides, 0, Strides.Length);
                for (int i = 0; i < sorted.Length; i++)
                {
                    Offsets[i] = Strides[sorted[i].stream];
                    Strides[sorted[i].stream] += FormatSize(sorted[i].format) * sorted[i].dimension;
                }
                for (int s = 0; s < MaxStreams; s++)
                {
                    StreamBytes[s] = (long)Strides[s] * vertexCount;
                    if (Strides[s] > 0)
                        Streams[s] = Allocate(StreamBytes[s]);
                }
            }

            public void SetIndexLayout(int indexCount, IndexFormat format)
            {
                if (indexCount < 0)
                    throw new ArgumentOutOfRangeException(nameof(indexCount), "index count can't be negative");
                FreeIndices();
                IndexFormat = format;
                IndexBytes = (long)indexCount * IndexSize;
                Indices = Allocate(IndexBytes);
            }

            public int ReadIndex(int i) => IndexFormat == IndexFormat.UInt16 ? ((ushort*)Indices)[i] : ((int*)Indices)[i];

            public Vector3 ReadPosition(int vertex)
            {
                int a = IndexOfAttribute(VertexAttribute.Position);
                var result = new float[4];
                ReadAttribute(a, vertex, result);
                return new Vector3(result[0], result[1], result[2]);
            }

            /// <summary>Decodes attribute <paramref name="index"/> of <paramref name="vertex"/> into up to 4 floats
            /// (components it lacks are 0).</summary>
            public void ReadAttribute(int index, int vertex, float[] result)
            {
                Array.Clear(result, 0, result.Length);
                VertexAttributeDescriptor a = Attributes[index];
                byte* p = Streams[a.stream] + (long)vertex * Strides[a.stream] + Offsets[index];
                int size = FormatSize(a.format);
                for (int k = 0; k < a.dimension && k < result.Length; k++)
                    result[k] = Decode(p + k * size, a.format);
            }

            static float Decode(byte* p, VertexAttributeFormat format)
            {
                switch (format)
                {
                    case VertexAttributeFormat.Float32: return *(float*)p;
                    case VertexAttributeFormat.Float16: return HalfToSingle(*(ushort*)p);
                    case VertexAttributeFormat.UNorm8: return *p / 255f;
                    case VertexAttributeFormat.SNorm8: return Math.Max(*(sbyte*)p / 127f, -1f);
                    case VertexAttributeFormat.UNorm16: return *(ushort*)p / 65535f;
                    case VertexAttributeFormat.SNorm16: return Math.Max(*(short*)p / 32767f, -1f);
                    case VertexAttributeFormat.UInt8: return *p;
                    case VertexAttributeFormat.SInt8: return *(sbyte*)p;
                    case VertexAttributeFormat.UInt16: return *(ushort*)p;
                    case VertexAttributeFormat.SInt16: return *(short*)p;
                    case VertexAttributeFormat.UInt32: return *(uint*)p;
                    default: return *(int*)p;
                }
            }

            /// <summary>IEEE 754 binary16 to float (exact; .NET Standard 2.1 has no System.Half).</summary>
            static float HalfToSingle(ushort h)
            {
                int sign = (h >> 15) != 0 ? -1 : 1;
                int exponent = (h >> 10) & 0x1F;
                int mantissa = h & 0x3FF;
                if (exponent == 0)
                    return sign * mantissa * (float)Math.Pow(2, -24);
                if (exponent == 31)
                    return mantissa == 0 ? sign * float.PositiveInfinity : float.NaN;
                return sign * (1f + mantissa / 1024f) * (float)Math.Pow(2, exponent - 15);
            }

            public static int FormatSize(VertexAttributeFormat format)
            {
                switch (format)
                {
                    case VertexAttributeFormat.Float32:
                    case VertexAttributeFormat.UInt32:
                    case VertexAttributeFormat.SInt32:
                        return 4;
                    case VertexAttributeFormat.Float16:
                    case VertexAttributeFormat.UNorm16:
                    case VertexAttributeFormat.SNorm16:
                    case VertexAttributeFormat.UInt16:
                    case VertexAttributeFormat.SInt16:
                        return 2;
                    default:
                        return 1;
                }
            }

            /// <summary>Bounds and vertex range of a submesh from its indices and the positions.</summary>
            public void ComputeSubMeshExtent(ref SubMeshDescriptor desc)
            {
                int first = int.MaxValue, last = -1;
                Vector3 min = default, max = default;
                for (int i = desc.indexStart; i < desc.indexStart + desc.indexCount; i++)
                {
                    int v = ReadIndex(i) + desc.baseVertex;
                    if (v < 0 || v >= VertexCount)
                        continue;
                    Vector3 p = ReadPosition(v);
                    if (last < 0)
                    {
                        min = p;
                        max = p;
                    }
                    min = new Vector3(Math.Min(min.x, p.x), Math.Min(min.y, p.y), Math.Min(min.z, p.z));
                    max = new Vector3(Math.Max(max.x, p.x), Math.Max(max.y, p.y), Math.Max(max.z, p.z));
                    first = Math.Min(first, v);
                    last = Math.Max(last, v);
                }
                if (last < 0)
                {
                    desc.bounds = new Bounds();
                    desc.firstVertex = 0;
                    desc.vertexCount = 0;
                    return;
                }
                desc.bounds = new Bounds((min + max) * 0.5f, max - min);
                desc.firstVertex = first;
                desc.vertexCount = last - first + 1;
            }

            public void CopyFrom(Mesh mesh)
            {
                SetVertexLayout(mesh.m_VertexCount, mesh.m_Attributes);
                for (int s = 0; s < mesh.m_Streams.Length; s++)
                    if (mesh.m_Streams[s] != null && mesh.m_Streams[s].Length > 0)
                        fixed (byte* source = mesh.m_Streams[s])
                            UnsafeUtility.MemCpy(Streams[s], source, mesh.m_Streams[s].Length);
                SetIndexLayout(mesh.m_Indices.Length / (mesh.m_IndexFormat == IndexFormat.UInt16 ? 2 : 4), mesh.m_IndexFormat);
                if (mesh.m_Indices.Length > 0)
                    fixed (byte* source = mesh.m_Indices)
                        UnsafeUtility.MemCpy(Indices, source, mesh.m_Indices.Length);
                SubMeshes = new List<SubMeshDescriptor>(mesh.m_SubMeshes);
            }

            public void CopyTo(Mesh mesh, MeshUpdateFlags flags)
            {
                mesh.m_VertexCount = VertexCount;
                mesh.m_Attributes = (VertexAttributeDescriptor[])Attributes.Clone();
                int streamCount = StreamCount;
                mesh.m_Streams = new byte[streamCount][];
                for (int s = 0; s < streamCount; s++)
                {
                    mesh.m_Streams[s] = new byte[StreamBytes[s]];
                    if (StreamBytes[s] > 0)
                        fixed (byte* destination = mesh.m_Streams[s])
                            UnsafeUtility.MemCpy(destination, Streams[s], StreamBytes[s]);
                }
                mesh.m_IndexFormat = IndexFormat;
                mesh.m_Indices = new byte[IndexBytes];
                if (IndexBytes > 0)
                    fixed (byte* destination = mesh.m_Indices)
                        UnsafeUtility.MemCpy(destination, Indices, IndexBytes);
                mesh.m_SubMeshes = SubMeshes.ToArray();
                if ((flags & MeshUpdateFlags.DontRecalculateBounds) == 0)
                {
                    bool any = false;
                    Vector3 min = default, max = default;
                    foreach (SubMeshDescriptor d in SubMeshes)
                    {
                        if (d.vertexCount == 0)
                            continue;
                        Vector3 dMin = d.bounds.min, dMax = d.bounds.max;
                        min = any ? new Vector3(Math.Min(min.x, dMin.x), Math.Min(min.y, dMin.y), Math.Min(min.z, dMin.z)) : dMin;
                        max = any ? new Vector3(Math.Max(max.x, dMax.x), Math.Max(max.y, dMax.y), Math.Max(max.z, dMax.z)) : dMax;
                        any = true;
                    }
                    mesh.m_Bounds = any ? new Bounds((min + max) * 0.5f, max - min) : new Bounds();
                }
            }

            static byte* Allocate(long bytes) =>
                (byte*)UnsafeUtility.Malloc(Math.Max(bytes, 1), 16, Allocator.Persistent);

            void FreeVertices()
            {
                for (int s = 0; s < MaxStreams; s++)
                {
                    if (Streams[s] != null)
                        UnsafeUtility.Free(Streams[s], Allocator.Persistent);
                    Streams[s] = null;
                    StreamBytes[s] = 0;
                }
            }

            void FreeIndices()
            {
                if (Indices != null)
                    UnsafeUtility.Free(Indices, Allocator.Persistent);
                Indices = null;
                IndexBytes = 0;
            }

            public void Free()
            {
                FreeVertices();
                FreeIndices();
            }
        }

        /// <summary>Snapshots of (or new data for) several meshes, guarded by one safety handle.</summary>
        public unsafe partial struct MeshDataArray : IDisposable
        {
            Storage[] m_Storage;
            int m_Length;
            AtomicSafetyHandle m_Safety;

            public int Length => m_Length;

            public MeshData this[int index]
            {
                get
                {
                    AtomicSafetyHandle.CheckReadAndThrow(m_Safety);
                    if ((uint)index >= (uint)m_Length)
                        throw new IndexOutOfRangeException($"Index {index} is out of range of '{Length}' Length.");
                    return new MeshData(m_Storage[index], m_Safety);
                }
            }

            public void Dispose()
            {
                if (m_Storage == null)
                    return;
                AtomicSafetyHandle.Release(m_Safety);
                foreach (Storage s in m_Storage)
                    s.Free();
                m_Storage = null;
                m_Length = 0;
            }

            internal MeshDataArray(Mesh mesh)
            {
                if (mesh == null)
                    throw new ArgumentNullException(nameof(mesh), "Mesh is null");
                if (!mesh.canAccess)
                    throw new InvalidOperationException(NotAccessible(mesh));
                var storage = new Storage { Writable = false };
                storage.CopyFrom(mesh);
                m_Storage = new[] { storage };
                m_Length = 1;
                m_Safety = AtomicSafetyHandle.Create();
            }

            internal MeshDataArray(int meshesCount)
            {
                if (meshesCount < 0)
                    throw new InvalidOperationException($"Mesh count can not be negative (was {meshesCount})");
                m_Storage = new Storage[meshesCount];
                for (int i = 0; i < meshesCount; i++)
                    m_Storage[i] = new Storage { Writable = true };
                m_Length = meshesCount;
                m_Safety = AtomicSafetyHandle.Create();
            }

            internal void ApplyToMeshesAndDispose(Mesh[] meshes, MeshUpdateFlags flags)
            {
                AtomicSafetyHandle.CheckWriteAndThrow(m_Safety);
                for (int i = 0; i < m_Length; i++)
                {
                    Mesh m = meshes[i];
                    if (m == null)
                        throw new ArgumentNullException(nameof(meshes), $"Mesh at index {i} is null");
                    if (!m.canAccess)
                        throw new InvalidOperationException(NotAccessible(m));
                    if (!m_Storage[i].Writable)
                        throw new InvalidOperationException("Only writable MeshData can be applied to a Mesh (use Mesh.AllocateWritableMeshData)");
                }
                for (int i = 0; i < m_Length; i++)
                    m_Storage[i].CopyTo(meshes[i], flags);
                Dispose();
            }
        }

        /// <summary>One mesh's data, for reading or writing from jobs.</summary>
        public partial struct MeshData
        {
            readonly Storage m_Storage;
            AtomicSafetyHandle m_Safety;

            internal MeshData(Storage storage, AtomicSafetyHandle safety)
            {
                m_Storage = storage;
                m_Safety = safety;
            }

            void CheckReadAccess() => AtomicSafetyHandle.CheckReadAndThrow(m_Safety);

            void CheckWriteAccess()
            {
                AtomicSafetyHandle.CheckWriteAndThrow(m_Safety);
                if (!m_Storage.Writable)
                    throw new InvalidOperationException("Not allowed to write to a read-only MeshData (from Mesh.AcquireReadOnlyMeshData)");
            }

            public int vertexCount
            {
                get
                {
                    CheckReadAccess();
                    return m_Storage.VertexCount;
                }
            }

            public int GetVertexBufferStride(int stream)
            {
                CheckReadAccess();
                return stream >= 0 && stream < Storage.MaxStreams ? m_Storage.Strides[stream] : 0;
            }

            public bool HasVertexAttribute(VertexAttribute attr)
            {
                CheckReadAccess();
                return m_Storage.IndexOfAttribute(attr) >= 0;
            }

            public int GetVertexAttributeDimension(VertexAttribute attr)
            {
                CheckReadAccess();
                int i = m_Storage.IndexOfAttribute(attr);
                return i >= 0 ? m_Storage.Attributes[i].dimension : 0;
            }

            public VertexAttributeFormat GetVertexAttributeFormat(VertexAttribute attr)
            {
                CheckReadAccess();
                int i = m_Storage.IndexOfAttribute(attr);
                return i >= 0 ? m_Storage.Attributes[i].format : VertexAttributeFormat.Float32;
            }

            public int GetVertexAttributeStream(VertexAttribute attr)
            {
                CheckReadAccess();
                int i = m_Storage.IndexOfAttribute(attr);
                return i >= 0 ? m_Storage.Attributes[i].stream : -1;
            }

            public int GetVertexAttributeOffset(VertexAttribute attr)
            {
                CheckReadAccess();
                int i = m_Storage.IndexOfAttribute(attr);
                return i >= 0 ? m_Storage.Offsets[i] : -1;
            }

            public void GetVertices(NativeArray<Vector3> outVertices) => CopyAttributeInto(outVertices, VertexAttribute.Position, 3);
            public void GetNormals(NativeArray<Vector3> outNormals) => CopyAttributeInto(outNormals, VertexAttribute.Normal, 3);
            public void GetTangents(NativeArray<Vector4> outTangents) => CopyAttributeInto(outTangents, VertexAttribute.Tangent, 4);
            public void GetColors(NativeArray<Color> outColors) => CopyAttributeInto(outColors, VertexAttribute.Color, 4);

            public void GetUVs(int channel, NativeArray<Vector2> outUVs)
            {
                CheckUvChannel(channel);
                CopyAttributeInto(outUVs, VertexAttribute.TexCoord0 + channel, 2);
            }

            public void GetUVs(int channel, NativeArray<Vector3> outUVs)
            {
                CheckUvChannel(channel);
                CopyAttributeInto(outUVs, VertexAttribute.TexCoord0 + channel, 3);
            }

            public void GetUVs(int channel, NativeArray<Vector4> outUVs)
            {
                CheckUvChannel(channel);
                CopyAttributeInto(outUVs, VertexAttribute.TexCoord0 + channel, 4);
            }

            static void CheckUvChannel(int channel)
            {
                if (channel < 0 || channel > 7)
                    throw new ArgumentOutOfRangeException(nameof(channel), channel, "The uv index is invalid. Must be in the range 0 to 7.");
            }

            unsafe void CopyAttributeInto<T>(NativeArray<T> buffer, VertexAttribute channel, int dim) where T : struct
            {
                CheckReadAccess();
                int index = m_Storage.IndexOfAttribute(channel);
                if (index < 0)
                    throw new InvalidOperationException($"Mesh data does not have {channel} vertex component");
                if (buffer.Length < m_Storage.VertexCount)
                    throw new InvalidOperationException($"Not enough space in output buffer (need {m_Storage.VertexCount}, has {buffer.Length})");
                var destination = (float*)buffer.GetUnsafePtr();
                var value = new float[4];
                for (int v = 0; v < m_Storage.VertexCount; v++)
                {
                    m_Storage.ReadAttribute(index, v, value);
                    for (int k = 0; k < dim; k++)
                        destination[(long)v * dim + k] = value[k];
                }
            }

            public unsafe NativeArray<T> GetVertexData<T>(int stream = 0) where T : struct
            {
                CheckReadAccess();
                if (stream < 0 || stream >= m_Storage.StreamCount)
                    throw new ArgumentOutOfRangeException($"{nameof(stream)} out of bounds, should be below {m_Storage.StreamCount} but was {stream}");
                long size = m_Storage.StreamBytes[stream];
                int stride = UnsafeUtility.SizeOf<T>();
                if (size % stride != 0)
                    throw new ArgumentException($"Type passed to {nameof(GetVertexData)} can't capture the vertex buffer. Mesh vertex buffer size is {size} which is not a multiple of type size {stride}");
                var array = NativeArrayUnsafeUtility.ConvertExistingDataToNativeArray<T>(m_Storage.Streams[stream], (int)(size / stride), Allocator.None);
                NativeArrayUnsafeUtility.SetAtomicSafetyHandle(ref array, m_Safety);
                return array;
            }

            public void SetVertexBufferParams(int vertexCount, params VertexAttributeDescriptor[] attributes)
            {
                CheckWriteAccess();
                m_Storage.SetVertexLayout(vertexCount, attributes);
            }

            public void SetVertexBufferParams(int vertexCount, NativeArray<VertexAttributeDescriptor> attributes)
            {
                CheckWriteAccess();
                m_Storage.SetVertexLayout(vertexCount, attributes.ToArray());
            }

            public void SetIndexBufferParams(int indexCount, IndexFormat format)
            {
                CheckWriteAccess();
                m_Storage.SetIndexLayout(indexCount, format);
            }

            public IndexFormat indexFormat
            {
                get
                {
                    CheckReadAccess();
                    return m_Storage.IndexFormat;
                }
            }

            public unsafe void GetIndices(NativeArray<int> outIndices, int submesh, bool applyBaseVertex = true)
            {
                CheckReadAccess();
                if (submesh < 0 || submesh >= subMeshCount)
                    throw new IndexOutOfRangeException($"Specified submesh ({submesh}) is out of range. Must be greater or equal to 0 and less than subMeshCount ({subMeshCount}).");
                SubMeshDescriptor d = m_Storage.SubMeshes[submesh];
                if (outIndices.Length < d.indexCount)
                    throw new InvalidOperationException($"Not enough space in output buffer (need {d.indexCount}, has {outIndices.Length})");
                var destination = (int*)outIndices.GetUnsafePtr();
                int offset = applyBaseVertex ? d.baseVertex : 0;
                for (int i = 0; i < d.indexCount; i++)
                    destination[i] = m_Storage.ReadIndex(d.indexStart + i) + offset;
            }

            public unsafe NativeArray<T> GetIndexData<T>() where T : struct
            {
                CheckReadAccess();
                long size = m_Storage.IndexBytes;
                int stride = UnsafeUtility.SizeOf<T>();
                if (size % stride != 0)
                    throw new ArgumentException($"Type passed to {nameof(GetIndexData)} can't capture the index buffer. Mesh index buffer size is {size} which is not a multiple of type size {stride}");
                var array = NativeArrayUnsafeUtility.ConvertExistingDataToNativeArray<T>(m_Storage.Indices, (int)(size / stride), Allocator.None);
                NativeArrayUnsafeUtility.SetAtomicSafetyHandle(ref array, m_Safety);
                return array;
            }

            public int subMeshCount
            {
                get
                {
                    CheckReadAccess();
                    return m_Storage.SubMeshes.Count;
                }
                set
                {
                    CheckWriteAccess();
                    if (value < 0)
                        throw new ArgumentException("subMeshCount can't be set to negative value");
                    while (m_Storage.SubMeshes.Count > value)
                        m_Storage.SubMeshes.RemoveAt(m_Storage.SubMeshes.Count - 1);
                    while (m_Storage.SubMeshes.Count < value)
                        m_Storage.SubMeshes.Add(new SubMeshDescriptor(0, 0));
                }
            }

            public SubMeshDescriptor GetSubMesh(int index)
            {
                CheckReadAccess();
                if (index < 0 || index >= m_Storage.SubMeshes.Count)
                    throw new IndexOutOfRangeException($"Specified submesh index ({index}) is out of range. Must be greater or equal to 0 and less than subMeshCount ({m_Storage.SubMeshes.Count}).");
                return m_Storage.SubMeshes[index];
            }

            public void SetSubMesh(int index, SubMeshDescriptor desc, MeshUpdateFlags flags = MeshUpdateFlags.Default)
            {
                CheckWriteAccess();
                if (index < 0 || index >= m_Storage.SubMeshes.Count)
                    throw new IndexOutOfRangeException($"Specified submesh index ({index}) is out of range. Must be greater or equal to 0 and less than subMeshCount ({m_Storage.SubMeshes.Count}).");
                if (desc.indexStart < 0 || desc.indexCount < 0 || (long)desc.indexStart + desc.indexCount > m_Storage.IndexCount)
                    throw new ArgumentException($"Bad submesh index range: start {desc.indexStart}, count {desc.indexCount}, index buffer of {m_Storage.IndexCount}");
                if ((flags & MeshUpdateFlags.DontValidateIndices) == 0)
                {
                    for (int i = desc.indexStart; i < desc.indexStart + desc.indexCount; i++)
                    {
                        int v = m_Storage.ReadIndex(i) + desc.baseVertex;
                        if (v < 0 || v >= m_Storage.VertexCount)
                            throw new ArgumentException($"Index buffer element #{i} ({v}) is out of bounds; mesh only has {m_Storage.VertexCount} vertices.");
                    }
                }
                if ((flags & MeshUpdateFlags.DontRecalculateBounds) == 0 && m_Storage.IndexOfAttribute(VertexAttribute.Position) >= 0)
                    m_Storage.ComputeSubMeshExtent(ref desc);
                m_Storage.SubMeshes[index] = desc;
            }
        }
    }
}
