// The planar-region merge takes only flat regions whose every attribute is affine: a face whose last attribute float
// bends at an interior vertex, or whose interior vertex stands off its plane by more than the flatness tolerance, keeps
// that vertex through a fracture.
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Collections;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Core.Fracture
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class PlanarMergeAttributeTests
    {
        // The bump given to the top face's centre vertex in the last float of its layout (UV0's v).
        const float k_Bump = 0.25f;

        // A 2 x 2 x 2 box laid out as BoxShape (normals, tangents, UV0), whose +Y face is a fan of four triangles
        // around a centre vertex raised by `lift`; the centre's UV is the face's affine UV except v, raised by `bump`
        // (with both 0 the face is flat with affine attributes).
        static MeshBuffers BoxWithBentTop(float lift, float bump)
        {
            var mesh = new MeshBuffers(VertexLayout.Create(true, true, false, 1, 2), 25, 42, 1, Allocator.Persistent);
            float3 half = new float3(1f);
            for (int face = 0; face < 6; face++)
            {
                BoxShape.FaceFrame(face, out float3 n, out float3 t);
                float3 b = math.cross(n, t);
                float3 p0 = half * (n - t - b), p1 = half * (n + t - b), p2 = half * (n + t + b), p3 = half * (n - t + b);
                if (face != 2)
                {
                    int q0 = Add(ref mesh, p0, n, t, new float2(0, 0)), q1 = Add(ref mesh, p1, n, t, new float2(1, 0));
                    int q2 = Add(ref mesh, p2, n, t, new float2(1, 1)), q3 = Add(ref mesh, p3, n, t, new float2(0, 1));
                    Triangle(ref mesh, q0, q1, q2);
                    Triangle(ref mesh, q0, q2, q3);
                    continue;
                }
                int a = Add(ref mesh, p0, n, t, new float2(0, 0)), c1 = Add(ref mesh, p1, n, t, new float2(1, 0));
                int c2 = Add(ref mesh, p2, n, t, new float2(1, 1)), c3 = Add(ref mesh, p3, n, t, new float2(0, 1));
                int centre = Add(ref mesh, half * n + new float3(0f, lift, 0f), n, t, new float2(0.5f, 0.5f + bump));
                Triangle(ref mesh, a, c1, centre);
                Triangle(ref mesh, c1, c2, centre);
                Triangle(ref mesh, c2, c3, centre);
                Triangle(ref mesh, c3, a, centre);
            }
            mesh.CloseSubMesh();
            return mesh;
        }

        // A vertex with normal n, tangent (t, +1) and the given UV (BoxShape's attributes: v runs along cross(n, t)).
        static unsafe int Add(ref MeshBuffers mesh, float3 p, float3 n, float3 t, float2 uv)
        {
            float* a = stackalloc float[9];
            a[0] = n.x; a[1] = n.y; a[2] = n.z;
            a[3] = t.x; a[4] = t.y; a[5] = t.z; a[6] = 1f;
            a[7] = uv.x; a[8] = uv.y;
            return mesh.AddVertex(p, a);
        }

        static void Triangle(ref MeshBuffers mesh, int a, int b, int c)
        {
            mesh.Indices.Add(a);
            mesh.Indices.Add(b);
            mesh.Indices.Add(c);
        }

        // Only the layout's last float bends: a check that skips it takes the face.
        [Test]
        public void AFaceBentInItsLastAttributeFloat_KeepsItsCentreVertex([Values(1, 3, 5)] int generations)
        {
            CentreVertexIsKept(0f, k_Bump, generations);
        }

        // The centre stands 8e-5 off the plane of the face's corners: inside the slab the quick test allows (twice 1e-5
        // of the face's box size plus its largest coordinate, 1e-4 here), above the exact plane test's tolerance (1e-5
        // of the largest L1 distance from the first boundary point plus that point's largest coordinate, 5e-5 here):
        // not flat, so not merged. (Pieces of a few more generations hold small parts of the face, whose own extent
        // takes the centre within the tolerance: they may merge it, rightly.)
        [Test]
        public void AFaceLiftedAboveTheFlatnessTolerance_KeepsItsCentreVertex([Values(1, 2, 3)] int generations)
        {
            CentreVertexIsKept(k_Lift, 0f, generations);
        }

        const float k_Lift = 8e-5f;

        static void CentreVertexIsKept(float lift, float bump, int generations)
        {
            var mesh = BoxWithBentTop(lift, bump);
            var piece = new MeshBuffers(mesh.Layout, 64, 64, 4, Allocator.Persistent);
            try
            {
                Assert.That(mesh.Layout.UvOffset(0) + 2, Is.EqualTo(mesh.Layout.Stride), "UV0's v is the last float");
                MeshAssert.IsClosedAndOriented(mesh, 0f, "the bent box");
                float3 centre = new float3(0f, 1f + lift, 0f);
                for (uint seed = 1; seed <= 4; seed++)
                {
                    var settings = FractureInvariantTests.SettingsFor(mesh, generations, seed);
                    // Off the top face's centre, so no plane is pulled through it.
                    settings.ImpactPoint = new float3(0.6f, -1f, 0.3f);
                    var result = RealtimeDestruction.Core.Fracture.Run(mesh, settings, Allocator.Persistent);
                    try
                    {
                        string context = "generations " + generations + ", seed " + seed;
                        FractureInvariantTests.CheckPieces(mesh, settings, result, context);
                        int found = 0;
                        for (int i = 0; i < result.Count; i++)
                        {
                            result.Meshes.CopyTo(i, ref piece);
                            int stride = piece.Layout.Stride, uv = piece.Layout.UvOffset(0);
                            for (int v = 0; v < piece.VertexCount; v++)
                            {
                                if (!math.all(piece.Positions[v] == centre))
                                    continue;
                                found++;
                                Assert.That(piece.Attributes[v * stride + uv], Is.EqualTo(0.5f), context + ": the centre's u");
                                Assert.That(piece.Attributes[v * stride + uv + 1], Is.EqualTo(0.5f + bump), context + ": the centre's v");
                            }
                        }
                        Assert.That(found, Is.EqualTo(1), context + ": the top face's centre vertex is kept, in one piece");
                    }
                    finally
                    {
                        result.Dispose();
                    }
                }
            }
            finally
            {
                piece.Dispose();
                mesh.Dispose();
            }
        }
    }
}
