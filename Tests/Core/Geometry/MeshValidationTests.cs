// MeshValidation's contract at each boundary: the first error found, and every usable mesh (empty submeshes, the
// last index, either valid interior submesh) accepted as CutStatus.Valid.
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Geometry
{
    public class MeshValidationTests
    {
        // A box whose faces alternate between two submeshes of 18 indices each.
        static MeshBuffers TwoSubMeshBox() => BoxShape.CreateWithAlternatingSubMeshes(new float3(1f), Allocator.Persistent);

        static CutStatus ValidateWith(System.Action<MeshBuffers> change, int interiorSubMesh = -1)
        {
            var mesh = TwoSubMeshBox();
            try
            {
                change(mesh);
                return MeshValidation.Validate(mesh, interiorSubMesh);
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void UsableMeshes_AreAccepted()
        {
            Assert.That(ValidateWith(m => { }), Is.EqualTo(CutStatus.Valid));
            Assert.That(ValidateWith(m => { }, 0), Is.EqualTo(CutStatus.Valid), "an existing interior submesh");
            Assert.That(ValidateWith(m => { }, 1), Is.EqualTo(CutStatus.Valid), "the last submesh as interior");
            Assert.That(ValidateWith(m => m.Indices[7] = m.VertexCount - 1), Is.EqualTo(CutStatus.Valid), "the last vertex");
            Assert.That(ValidateWith(m => m.Indices[7] = 0), Is.EqualTo(CutStatus.Valid), "the first vertex");
            Assert.That(ValidateWith(m => m.SubMeshes.Add(new SubMeshRange(m.IndexCount, 0))), Is.EqualTo(CutStatus.Valid),
                "an empty submesh at the end");
            Assert.That(ValidateWith(m =>
            {
                var first = m.SubMeshes[0];
                m.SubMeshes.Add(m.SubMeshes[1]);
                m.SubMeshes[1] = new SubMeshRange(first.IndexCount, 0);
            }), Is.EqualTo(CutStatus.Valid), "an empty submesh between two others");
        }

        [Test]
        public void Uncreated_IsInvalidArguments()
        {
            Assert.That(MeshValidation.Validate(default(MeshBuffers), -1), Is.EqualTo(CutStatus.InvalidArguments));
        }

        [Test]
        public void InteriorSubMeshOutOfRange_IsInvalidSubMeshes([Values(-2, 2, 3)] int interiorSubMesh)
        {
            Assert.That(ValidateWith(m => { }, interiorSubMesh), Is.EqualTo(CutStatus.InvalidSubMeshes));
        }

        [Test]
        public void IndicesOutsideTheVertices_AreOutOfRange([Values(-1, int.MinValue, 24, int.MaxValue)] int index)
        {
            Assert.That(ValidateWith(m => m.Indices[m.IndexCount - 1] = index), Is.EqualTo(CutStatus.IndexOutOfRange));
        }

        [Test]
        public void NonFiniteCoordinate_OnAnyAxis_IsRejected([Values(0, 1, 2)] int axis)
        {
            Assert.That(ValidateWith(m =>
            {
                float3 p = m.Positions[m.VertexCount - 1];
                p[axis] = float.NegativeInfinity;
                m.Positions[m.VertexCount - 1] = p;
            }), Is.EqualTo(CutStatus.NonFinitePosition));
        }

        [Test]
        public void SubMeshesThatDoNotTileTheIndices_AreRejected()
        {
            Assert.That(ValidateWith(m => m.SubMeshes.Clear()), Is.EqualTo(CutStatus.InvalidSubMeshes), "no submesh");
            Assert.That(ValidateWith(m => m.SubMeshes[1] = new SubMeshRange(21, 15)), Is.EqualTo(CutStatus.InvalidSubMeshes),
                "a gap between the submeshes");
            Assert.That(ValidateWith(m => m.SubMeshes[1] = new SubMeshRange(15, 21)), Is.EqualTo(CutStatus.InvalidSubMeshes),
                "overlapping submeshes");
            Assert.That(ValidateWith(m => m.SubMeshes[1] = new SubMeshRange(18, 15)), Is.EqualTo(CutStatus.InvalidSubMeshes),
                "submeshes ending before the indices");
            Assert.That(ValidateWith(m => m.SubMeshes[0] = new SubMeshRange(0, 17)), Is.EqualTo(CutStatus.InvalidSubMeshes),
                "a submesh of a partial triangle");
            Assert.That(ValidateWith(m => m.SubMeshes.Add(new SubMeshRange(36, -3))), Is.EqualTo(CutStatus.InvalidSubMeshes),
                "a negative count");
            Assert.That(ValidateWith(m => m.SubMeshes.Add(new SubMeshRange(36, 3))), Is.EqualTo(CutStatus.InvalidSubMeshes),
                "a submesh beyond the indices");
        }

        [Test]
        public void ErrorsAreReportedInTheirDocumentedOrder()
        {
            // A mesh wrong in every way reports the first check: whole triangles before attributes, attributes before
            // positions, positions before indices, indices before submeshes.
            Assert.That(ValidateWith(m =>
            {
                m.Indices.Add(0);
                m.Attributes.Add(0f);
                m.Positions[0] = new float3(float.NaN);
                m.Indices[0] = -1;
            }), Is.EqualTo(CutStatus.IndexCountNotMultipleOfThree));
            Assert.That(ValidateWith(m =>
            {
                m.Attributes.Add(0f);
                m.Positions[0] = new float3(float.NaN);
            }), Is.EqualTo(CutStatus.AttributeCountMismatch));
            Assert.That(ValidateWith(m =>
            {
                m.Positions[0] = new float3(float.NaN);
                m.Indices[0] = -1;
            }), Is.EqualTo(CutStatus.NonFinitePosition));
            Assert.That(ValidateWith(m =>
            {
                m.Indices[0] = -1;
                m.SubMeshes.Clear();
            }), Is.EqualTo(CutStatus.IndexOutOfRange));
        }
    }
}
