// Unity meshes to MeshBuffers and back through MeshData: custom formats and streams, 16/32-bit indices, submeshes.
// Pure [Test]s: on .NET they run against the Mesh stand-in, in Unity against the engine itself.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;
using UnityEngine;
using UnityEngine.Rendering;
using Object = UnityEngine.Object;

namespace RealtimeDestruction.Tests.Runtime
{
    public unsafe class MeshBridgeTests
    {
        /// <summary>A box (24 vertices, 12 triangles) with normals, a colour per face and box-projected UVs, split
        /// into two submeshes of three faces each.</summary>
        static MeshBuffers Box(AllocatorManager.AllocatorHandle allocator)
        {
            MeshBuffers box = BoxShape.CreateWithAlternatingSubMeshes(new float3(1f, 2f, 0.5f), allocator);
            return box;
        }

        /// <summary>Writes <paramref name="source"/> into a new mesh with the given vertex attributes (any formats and
        /// streams; attributes the source lacks get the converter's defaults) and 16-bit indices.</summary>
        static Mesh MakeMesh(in MeshBuffers source, VertexAttributeDescriptor[] attributes, string name)
        {
            var mesh = new Mesh { name = name };
            Mesh.MeshDataArray writable = Mesh.AllocateWritableMeshData(1);
            Mesh.MeshData data = writable[0];
            data.SetVertexBufferParams(source.VertexCount, attributes);
            VertexStreamLayout layout = MeshBridge.DescribeVertexStreams(data);
            byte** streams = stackalloc byte*[VertexStreamLayout.MaxStreams];
            for (int s = 0; s < layout.StreamCount; s++)
                streams[s] = (byte*)data.GetVertexData<byte>(s).GetUnsafePtr();
            VertexStreamCodec.Pack(layout, source, streams);
            data.SetIndexBufferParams(source.IndexCount, IndexFormat.UInt16);
            NativeArray<ushort> indices = data.GetIndexData<ushort>();
            for (int i = 0; i < source.IndexCount; i++)
                indices[i] = (ushort)source.Indices[i];
            data.subMeshCount = source.SubMeshCount;
            for (int s = 0; s < source.SubMeshCount; s++)
                data.SetSubMesh(s, new SubMeshDescriptor(source.SubMeshes[s].IndexStart, source.SubMeshes[s].IndexCount));
            Mesh.ApplyAndDisposeWritableMeshData(writable, mesh);
            return mesh;
        }

        [Test]
        public void Read_CompactMultiStreamMesh_DecodesEveryAttribute()
        {
            MeshBuffers box = Box(Allocator.Temp);
            Mesh mesh = null;
            MeshBuffers read = default;
            try
            {
                mesh = MakeMesh(box, new[]
                {
                    new VertexAttributeDescriptor(VertexAttribute.Position, VertexAttributeFormat.Float32, 3, 0),
                    new VertexAttributeDescriptor(VertexAttribute.Normal, VertexAttributeFormat.SNorm8, 4, 1),
                    new VertexAttributeDescriptor(VertexAttribute.Tangent, VertexAttributeFormat.SNorm16, 4, 1),
                    new VertexAttributeDescriptor(VertexAttribute.TexCoord0, VertexAttributeFormat.Float16, 2, 1),
                }, "compact box");
                read = MeshBridge.Read(mesh, Allocator.Temp);
                Assert.That(read.VertexCount, Is.EqualTo(box.VertexCount));
                Assert.That(read.Layout == box.Layout, Is.True, "same attributes as the source");
                Assert.That(read.SubMeshCount, Is.EqualTo(2));
                for (int s = 0; s < 2; s++)
                    Assert.That(read.SubMeshes[s].Equals(box.SubMeshes[s]), Is.True, "submesh " + s);
                for (int i = 0; i < box.IndexCount; i++)
                    Assert.That(read.Indices[i], Is.EqualTo(box.Indices[i]));
                VertexLayout l = box.Layout;
                for (int v = 0; v < box.VertexCount; v++)
                {
                    for (int k = 0; k < 3; k++)
                    {
                        Assert.That(read.Positions[v][k], Is.EqualTo(box.Positions[v][k]), "Float32 position");
                        Assert.That(read.Attributes[v * l.Stride + l.NormalOffset + k],
                            Is.EqualTo(box.Attributes[v * l.Stride + l.NormalOffset + k]).Within(0.5f / 127f + 1e-6f), "SNorm8 normal");
                    }
                    for (int k = 0; k < 4; k++)
                        Assert.That(read.Attributes[v * l.Stride + l.TangentOffset + k],
                            Is.EqualTo(box.Attributes[v * l.Stride + l.TangentOffset + k]).Within(0.5f / 32767f + 1e-6f), "SNorm16 tangent");
                    for (int k = 0; k < 2; k++)
                    {
                        float uv = box.Attributes[v * l.Stride + l.UvOffset(0) + k];
                        Assert.That(read.Attributes[v * l.Stride + l.UvOffset(0) + k], Is.EqualTo(uv).Within(math.abs(uv) / 2048f + 1e-7f), "Float16 UV");
                    }
                }
            }
            finally
            {
                if (read.IsCreated) read.Dispose();
                box.Dispose();
                if (mesh != null) Object.DestroyImmediate(mesh);
            }
        }

        [Test]
        public void WriteThenRead_RoundTripsExactly()
        {
            MeshBuffers box = Box(Allocator.Temp);
            var mesh = new Mesh { name = "round trip" };
            MeshBuffers read = default;
            try
            {
                MeshBridge.Write(box, mesh);
                Assert.That(mesh.vertexCount, Is.EqualTo(box.VertexCount));
                Assert.That(mesh.subMeshCount, Is.EqualTo(2));
                Assert.That(mesh.bounds.size.y, Is.EqualTo(2f).Within(1e-6f), "bounds set");
                Assert.That(mesh.bounds.center.x, Is.EqualTo(0f).Within(1e-6f));
                read = MeshBridge.Read(mesh, Allocator.Temp);
                Assert.That(read.Layout == box.Layout, Is.True);
                for (int v = 0; v < box.VertexCount; v++)
                    Assert.That(read.Positions[v].Equals(box.Positions[v]), Is.True, "position " + v);
                for (int i = 0; i < box.Attributes.Length; i++)
                    Assert.That(read.Attributes[i], Is.EqualTo(box.Attributes[i]), "attribute float " + i);
                for (int i = 0; i < box.IndexCount; i++)
                    Assert.That(read.Indices[i], Is.EqualTo(box.Indices[i]));
            }
            finally
            {
                if (read.IsCreated) read.Dispose();
                box.Dispose();
                Object.DestroyImmediate(mesh);
            }
        }

        [Test]
        public void Write_SmallMesh_Uses16BitIndices_LargeMesh32Bit()
        {
            MeshBuffers small = Box(Allocator.Temp);
            var large = new MeshBuffers(VertexLayout.PositionsOnly, 70000, 3, 1, Allocator.Temp);
            var smallMesh = new Mesh();
            var largeMesh = new Mesh();
            try
            {
                for (int v = 0; v < 70000; v++)
                    large.AddVertex(new float3(v * 1e-3f, (v % 7) * 0.1f, (v % 3) * 0.2f), null);
                large.Indices.Add(0);
                large.Indices.Add(1);
                large.Indices.Add(69999);
                large.CloseSubMesh();
                MeshBridge.Write(small, smallMesh);
                MeshBridge.Write(large, largeMesh);
                using (Mesh.MeshDataArray a = Mesh.AcquireReadOnlyMeshData(smallMesh))
                    Assert.That(a[0].indexFormat, Is.EqualTo(IndexFormat.UInt16));
                using (Mesh.MeshDataArray a = Mesh.AcquireReadOnlyMeshData(largeMesh))
                {
                    Assert.That(a[0].indexFormat, Is.EqualTo(IndexFormat.UInt32));
                    var indices = new NativeArray<int>(3, Allocator.Temp);
                    a[0].GetIndices(indices, 0, true);
                    Assert.That(indices[2], Is.EqualTo(69999), "an index above 65535 survives");
                    SubMeshDescriptor d = a[0].GetSubMesh(0);
                    Assert.That(d.firstVertex, Is.EqualTo(0));
                    Assert.That(d.vertexCount, Is.EqualTo(70000), "the submesh's vertex range");
                    indices.Dispose();
                }
            }
            finally
            {
                small.Dispose();
                large.Dispose();
                Object.DestroyImmediate(smallMesh);
                Object.DestroyImmediate(largeMesh);
            }
        }

        [Test]
        public void Write_PutsPositionsInTheirOwnStream()
        {
            MeshBuffers box = Box(Allocator.Temp);
            var mesh = new Mesh();
            try
            {
                MeshBridge.Write(box, mesh);
                using (Mesh.MeshDataArray a = Mesh.AcquireReadOnlyMeshData(mesh))
                {
                    Mesh.MeshData data = a[0];
                    Assert.That(data.GetVertexAttributeStream(VertexAttribute.Position), Is.EqualTo(0));
                    Assert.That(data.GetVertexBufferStride(0), Is.EqualTo(12));
                    Assert.That(data.GetVertexAttributeStream(VertexAttribute.Normal), Is.EqualTo(1));
                    Assert.That(data.GetVertexAttributeFormat(VertexAttribute.TexCoord0), Is.EqualTo(VertexAttributeFormat.Float32));
                }
            }
            finally
            {
                box.Dispose();
                Object.DestroyImmediate(mesh);
            }
        }

        [Test]
        public void CreateMeshes_MakesOneMeshPerBatchEntry()
        {
            MeshBuffers box = Box(Allocator.Temp);
            var batch = new MeshBatch(box.Layout, 64, 64, Allocator.TempJob);
            Mesh[] meshes = null;
            try
            {
                batch.Add(box);
                batch.Add(box);
                batch.Add(box);
                meshes = MeshBridge.CreateMeshes(batch, "piece");
                Assert.That(meshes, Has.Length.EqualTo(3));
                Assert.That(meshes[2].name, Is.EqualTo("piece 2"));
                foreach (Mesh m in meshes)
                {
                    Assert.That(m.vertexCount, Is.EqualTo(box.VertexCount));
                    Assert.That(m.subMeshCount, Is.EqualTo(box.SubMeshCount));
                    Assert.That(m.bounds.size.x, Is.EqualTo(1f).Within(1e-6f));
                }
            }
            finally
            {
                if (meshes != null)
                    foreach (Mesh m in meshes)
                        Object.DestroyImmediate(m);
                batch.Dispose();
                box.Dispose();
            }
        }

        [Test]
        public void Read_NotReadableMesh_FailsNamingTheMeshAndTheSetting()
        {
            MeshBuffers box = Box(Allocator.Temp);
            var mesh = new Mesh { name = "Locked Rock" };
            try
            {
                MeshBridge.Write(box, mesh);
                mesh.UploadMeshData(true);
                Assert.That(mesh.isReadable, Is.False);
                var e = Assert.Throws<InvalidOperationException>(() => MeshBridge.Read(mesh, Allocator.Temp));
                Assert.That(e.Message, Does.Contain("Locked Rock"));
                Assert.That(e.Message, Does.Contain("Read/Write"));
            }
            finally
            {
                box.Dispose();
                Object.DestroyImmediate(mesh);
            }
        }

        [Test]
        public void Read_NullMesh_Throws()
        {
            Assert.Throws<ArgumentNullException>(() => MeshBridge.Read(null, Allocator.Temp));
        }

        [Test]
        public void DescribeVertexStreams_ReportsUnityOffsetsAndStrides()
        {
            var mesh = new Mesh();
            try
            {
                using (Mesh.MeshDataArray writable = Mesh.AllocateWritableMeshData(1))
                {
                    Mesh.MeshData data = writable[0];
                    // Given out of order: Unity lays each stream out in VertexAttribute order.
                    data.SetVertexBufferParams(4,
                        new VertexAttributeDescriptor(VertexAttribute.TexCoord0, VertexAttributeFormat.Float16, 2, 0),
                        new VertexAttributeDescriptor(VertexAttribute.Position, VertexAttributeFormat.Float32, 3, 0),
                        new VertexAttributeDescriptor(VertexAttribute.Color, VertexAttributeFormat.UNorm8, 4, 1),
                        new VertexAttributeDescriptor(VertexAttribute.Normal, VertexAttributeFormat.Float32, 3, 0));
                    VertexStreamLayout layout = MeshBridge.DescribeVertexStreams(data);
                    Assert.That(layout.StreamCount, Is.EqualTo(2));
                    Assert.That(layout.Stride(0), Is.EqualTo(12 + 12 + 4));
                    Assert.That(layout.Stride(1), Is.EqualTo(4));
                    Assert.That(layout.GetElement(layout.IndexOf(VertexChannel.Normal)).Offset, Is.EqualTo(12));
                    Assert.That(layout.GetElement(layout.IndexOf(VertexChannel.TexCoord0)).Offset, Is.EqualTo(24));
                    Assert.That(layout.GetElement(layout.IndexOf(VertexChannel.Color)).Stream, Is.EqualTo(1));
                }
            }
            finally
            {
                Object.DestroyImmediate(mesh);
            }
        }
    }
}
