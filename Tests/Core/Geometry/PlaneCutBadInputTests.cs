// Bad input gets an error status before any work, and both outputs stay empty.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    public class PlaneCutBadInputTests
    {
        static readonly CutPlane k_Plane = new CutPlane(new float3(0f, 1f, 0f), 0f);

        static MeshBuffers Cube() => BoxShape.Create(new float3(1f), Allocator.Persistent);

        static void ExpectError(MeshBuffers mesh, CutPlane plane, CutOptions options, CutStatus expected)
        {
            using (var o = CutOutcome.Run(mesh, plane, options))
            {
                Assert.That(o.Result.Status, Is.EqualTo(expected));
                Assert.That(o.Result.IsError, Is.True);
                Assert.That(o.Positive.IndexCount + o.Positive.VertexCount, Is.EqualTo(0), "positive output left empty");
                Assert.That(o.Negative.IndexCount + o.Negative.VertexCount, Is.EqualTo(0), "negative output left empty");
                Assert.That(CutStatusText.Describe(expected), Is.Not.Empty);
            }
        }

        [Test]
        public void NaNPosition_IsRejected()
        {
            var mesh = Cube();
            mesh.Positions[3] = new float3(float.NaN, 0f, 0f);
            ExpectError(mesh, k_Plane, CutOptions.Default, CutStatus.NonFinitePosition);
            mesh.Dispose();
        }

        [Test]
        public void InfinitePosition_IsRejected()
        {
            var mesh = Cube();
            mesh.Positions[0] = new float3(0f, float.PositiveInfinity, 0f);
            ExpectError(mesh, k_Plane, CutOptions.Default, CutStatus.NonFinitePosition);
            mesh.Dispose();
        }

        [Test]
        public void IndexOutOfRange_IsRejected([Values(-1, 24, 1000)] int index)
        {
            var mesh = Cube();
            mesh.Indices[5] = index;
            ExpectError(mesh, k_Plane, CutOptions.Default, CutStatus.IndexOutOfRange);
            mesh.Dispose();
        }

        [Test]
        public void PartialTriangle_IsRejected()
        {
            var mesh = Cube();
            mesh.Indices.Add(0);
            mesh.SubMeshes[0] = new SubMeshRange(0, mesh.Indices.Length);
            ExpectError(mesh, k_Plane, CutOptions.Default, CutStatus.IndexCountNotMultipleOfThree);
            mesh.Dispose();
        }

        [Test]
        public void SubMeshesNotTilingTheIndices_AreRejected()
        {
            var mesh = Cube();
            mesh.SubMeshes[0] = new SubMeshRange(3, mesh.Indices.Length - 3);
            ExpectError(mesh, k_Plane, CutOptions.Default, CutStatus.InvalidSubMeshes);
            mesh.Dispose();
        }

        [Test]
        public void EmptyMesh_IsRejected()
        {
            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, 4, 4, 1, Allocator.Persistent);
            mesh.CloseSubMesh();
            ExpectError(mesh, k_Plane, CutOptions.Default, CutStatus.EmptyMesh);
            mesh.Dispose();
        }

        [Test]
        public void AttributeStreamOfTheWrongLength_IsRejected()
        {
            var mesh = Cube();
            mesh.Attributes.Add(0f);
            ExpectError(mesh, k_Plane, CutOptions.Default, CutStatus.AttributeCountMismatch);
            mesh.Dispose();
        }

        [Test]
        public void ZeroOrNonFinitePlane_IsRejected()
        {
            var mesh = Cube();
            ExpectError(mesh, new CutPlane(float3.zero, 0f), CutOptions.Default, CutStatus.InvalidPlane);
            ExpectError(mesh, new CutPlane(new float3(float.NaN, 1f, 0f), 0f), CutOptions.Default, CutStatus.InvalidPlane);
            ExpectError(mesh, new CutPlane(new float3(0f, 1f, 0f), float.PositiveInfinity), CutOptions.Default, CutStatus.InvalidPlane);
            mesh.Dispose();
        }

        [Test]
        public void BadOptions_AreRejected()
        {
            var mesh = Cube();
            var options = CutOptions.Default;
            options.CapMetresPerUv = 0f;
            ExpectError(mesh, k_Plane, options, CutStatus.InvalidArguments);
            options = CutOptions.Default;
            options.InteriorSubMesh = 5;
            ExpectError(mesh, k_Plane, options, CutStatus.InvalidSubMeshes);
            mesh.Dispose();
        }

        [Test]
        public void InputIsNeverModified()
        {
            var mesh = Cube();
            var before = mesh.Positions.ToArray(Allocator.Persistent);
            var indices = mesh.Indices.ToArray(Allocator.Persistent);
            using (CutOutcome.Run(mesh, new CutPlane(math.normalize(new float3(1f, 1f, 0.3f)), 0.1f), CutOptions.Default)) { }
            for (int i = 0; i < before.Length; i++)
                Assert.That(mesh.Positions[i], Is.EqualTo(before[i]));
            for (int i = 0; i < indices.Length; i++)
                Assert.That(mesh.Indices[i], Is.EqualTo(indices[i]));
            before.Dispose();
            indices.Dispose();
            mesh.Dispose();
        }

        [Test]
        public void DegenerateTriangles_AreSkippedAndCounted()
        {
            var mesh = Cube();
            // Append a triangle with a repeated index: skipped and counted, the rest cut as usual.
            int a = mesh.Indices[0], b = mesh.Indices[1];
            mesh.Indices.Add(a); mesh.Indices.Add(a); mesh.Indices.Add(b);
            mesh.SubMeshes[0] = new SubMeshRange(0, mesh.Indices.Length);
            using (var o = CutOutcome.Run(mesh, new CutPlane(new float3(0f, 1f, 0f), 0.2f), CutOptions.Default))
            {
                Assert.That(o.Result.Status, Is.EqualTo(CutStatus.Cut));
                Assert.That(o.Result.DegenerateTriangleCount, Is.EqualTo(1));
            }
            mesh.Dispose();
        }
    }
}
