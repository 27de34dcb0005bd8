// Edit Mode round trips between Unity meshes built with the classic Mesh API and MeshBuffers. Unity only.
using System.Collections.Generic;
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;
using UnityEngine;
using UnityEngine.Rendering;

namespace RealtimeDestruction.Tests.Editor
{
    public class MeshBridgeEditModeTests
    {
        readonly List<Object> m_Created = new List<Object>();

        [TearDown]
        public void TearDown()
        {
            foreach (Object o in m_Created)
                if (o != null)
                    Object.DestroyImmediate(o);
            m_Created.Clear();
        }

        Mesh Track(Mesh mesh)
        {
            m_Created.Add(mesh);
            return mesh;
        }

        /// <summary>A unit quad pair in two submeshes, with colours and two UV channels, built the classic way.</summary>
        Mesh ClassicMesh()
        {
            var mesh = Track(new Mesh { name = "classic" });
            mesh.SetVertices(new List<Vector3> { new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(1, 1, 0), new Vector3(0, 1, 0), new Vector3(2, 0, 0), new Vector3(2, 1, 0) });
            mesh.SetNormals(new List<Vector3> { Vector3.back, Vector3.back, Vector3.back, Vector3.back, Vector3.back, Vector3.back });
            mesh.SetColors(new List<Color32> { new Color32(255, 0, 0, 255), new Color32(0, 255, 0, 255), new Color32(0, 0, 255, 255), new Color32(255, 255, 255, 128), new Color32(10, 20, 30, 40), new Color32(50, 60, 70, 80) });
            mesh.SetUVs(0, new List<Vector2> { new Vector2(0, 0), new Vector2(1, 0), new Vector2(1, 1), new Vector2(0, 1), new Vector2(2, 0), new Vector2(2, 1) });
            mesh.SetUVs(1, new List<Vector3> { Vector3.zero, Vector3.one, Vector3.up, Vector3.right, Vector3.forward, Vector3.one * 0.5f });
            mesh.subMeshCount = 2;
            mesh.SetTriangles(new[] { 0, 2, 1, 0, 3, 2 }, 0);
            mesh.SetTriangles(new[] { 1, 2, 5, 1, 5, 4 }, 1);
            return mesh;
        }

        [Test]
        public void Read_ClassicMesh_KeepsEveryAttributeAndSubmesh()
        {
            Mesh mesh = ClassicMesh();
            MeshBuffers buffers = MeshBridge.Read(mesh, Allocator.Temp);
            try
            {
                VertexLayout l = buffers.Layout;
                Assert.That(l.HasNormals && l.HasColors && !l.HasTangents, Is.True);
                Assert.That(l.UvDimension(0), Is.EqualTo(2));
                Assert.That(l.UvDimension(1), Is.EqualTo(3));
                Assert.That(buffers.VertexCount, Is.EqualTo(6));
                Assert.That(buffers.SubMeshCount, Is.EqualTo(2));
                Assert.That(buffers.SubMeshes[1].IndexStart, Is.EqualTo(6));
                Assert.That(buffers.Indices[8], Is.EqualTo(5));
                Assert.That(buffers.Attributes[3 * l.Stride + l.ColorOffset + 3], Is.EqualTo(128f / 255f).Within(1e-6f), "Color32 alpha");
                Assert.That(buffers.Attributes[5 * l.Stride + l.UvOffset(1) + 2], Is.EqualTo(0.5f));
                Vector3[] vertices = mesh.vertices;
                for (int v = 0; v < vertices.Length; v++)
                    Assert.That(buffers.Positions[v].Equals((float3)vertices[v]), Is.True);
            }
            finally
            {
                buffers.Dispose();
            }
        }

        [Test]
        public void WriteThenClassicRead_MatchesTheSource()
        {
            MeshBuffers source = BoxShape.CreateWithAlternatingSubMeshes(new float3(1f, 0.5f, 2f), Allocator.Temp);
            try
            {
                Mesh mesh = Track(new Mesh());
                MeshBridge.Write(source, mesh);
                Assert.That(mesh.indexFormat, Is.EqualTo(IndexFormat.UInt16));
                Assert.That(mesh.subMeshCount, Is.EqualTo(source.SubMeshCount));
                Vector3[] vertices = mesh.vertices;
                Vector3[] normals = mesh.normals;
                Vector2[] uvs = mesh.uv;
                VertexLayout l = source.Layout;
                for (int v = 0; v < source.VertexCount; v++)
                {
                    Assert.That(((float3)vertices[v]).Equals(source.Positions[v]), Is.True, "position " + v);
                    Assert.That(normals[v].y, Is.EqualTo(source.Attributes[v * l.Stride + l.NormalOffset + 1]));
                    Assert.That(uvs[v].x, Is.EqualTo(source.Attributes[v * l.Stride + l.UvOffset(0)]));
                }
                int[] first = mesh.GetTriangles(0);
                Assert.That(first, Has.Length.EqualTo(source.SubMeshes[0].IndexCount));
                Assert.That(mesh.bounds.size.z, Is.EqualTo(2f).Within(1e-6f));
                Assert.That(mesh.GetSubMesh(1).bounds.size.x, Is.GreaterThan(0f), "submesh bounds set");
            }
            finally
            {
                source.Dispose();
            }
        }

        [Test]
        public void BuiltinCube_ReadsAsAClosedUnitCube()
        {
            var cube = Resources.GetBuiltinResource<Mesh>("Cube.fbx");
            MeshBuffers buffers = MeshBridge.Read(cube, Allocator.Temp);
            try
            {
                Assert.That(buffers.IndexCount, Is.EqualTo(36));
                MassProperties mass = MassPropertiesCalculator.Compute(buffers, 1f, 1e-5f, Allocator.Temp);
                Assert.That(mass.IsFallback, Is.False, "closed after welding its seams");
                Assert.That(mass.Volume, Is.EqualTo(1f).Within(1e-4f));
            }
            finally
            {
                buffers.Dispose();
            }
        }

        [Test]
        public void Read_NotReadableMesh_ThrowsWithTheImportSetting()
        {
            Mesh mesh = ClassicMesh();
            mesh.UploadMeshData(true);
            var e = Assert.Throws<System.InvalidOperationException>(() => MeshBridge.Read(mesh, Allocator.Temp));
            Assert.That(e.Message, Does.Contain("classic"));
            Assert.That(e.Message, Does.Contain("Read/Write"));
        }
    }
}
