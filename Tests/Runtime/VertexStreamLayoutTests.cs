// Raw vertex buffers to MeshBuffers and back: interleaved and multi-stream layouts, half and normalized formats.
using System;
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Tests.Runtime
{
    public unsafe class VertexStreamLayoutTests
    {
        // Four vertices with every attribute kind: normal, tangent, colour, a 2D and a 3D UV channel.
        static MeshBuffers MakeMesh(VertexLayout layout)
        {
            var mesh = new MeshBuffers(layout, 4, 6, 1, Allocator.Temp);
            float* a = stackalloc float[math.max(1, layout.Stride)];
            for (int v = 0; v < 4; v++)
            {
                var attributes = new VertexAttributeValues(v);
                attributes.Write(layout, a);
                mesh.AddVertex(new float3(v * 0.25f - 0.5f, 1f + v, -v * 0.125f), a);
            }
            mesh.Indices.Add(0);
            mesh.Indices.Add(1);
            mesh.Indices.Add(2);
            mesh.CloseSubMesh();
            return mesh;
        }

        /// <summary>Deterministic, in-range attribute values for vertex v.</summary>
        struct VertexAttributeValues
        {
            public float3 Normal;
            public float4 Tangent;
            public float4 Color;
            public float4 Uv0;
            public float4 Uv1;

            public VertexAttributeValues(int v)
            {
                Normal = math.normalize(new float3(0.3f + v, -0.2f, 0.9f - 0.1f * v));
                Tangent = new float4(math.normalize(new float3(0.9f, 0.1f * v, -0.4f)), v % 2 == 0 ? 1f : -1f);
                Color = new float4(0.1f * v, 0.5f, 1f - 0.2f * v, 0.75f);
                Uv0 = new float4(0.125f * v, 1f - 0.25f * v, 0f, 0f);
                Uv1 = new float4(-0.5f + v, 0.25f, 0.75f * v, 0f);
            }

            public void Write(in VertexLayout layout, float* a)
            {
                if (layout.HasNormals) { a[layout.NormalOffset] = Normal.x; a[layout.NormalOffset + 1] = Normal.y; a[layout.NormalOffset + 2] = Normal.z; }
                if (layout.HasTangents) for (int k = 0; k < 4; k++) a[layout.TangentOffset + k] = Tangent[k];
                if (layout.HasColors) for (int k = 0; k < 4; k++) a[layout.ColorOffset + k] = Color[k];
                for (int k = 0; k < layout.UvDimension(0); k++) a[layout.UvOffset(0) + k] = Uv0[k];
                for (int k = 0; k < layout.UvDimension(1); k++) a[layout.UvOffset(1) + k] = Uv1[k];
            }
        }

        static VertexLayout FullLayout()
        {
            var uv = new UvDimensions();
            uv[0] = 2;
            uv[1] = 3;
            return VertexLayout.Create(true, true, true, uv);
        }

        /// <summary>Packs <paramref name="mesh"/> with <paramref name="layout"/> into new byte buffers, unpacks it into
        /// new MeshBuffers and returns them (the caller disposes).</summary>
        static MeshBuffers RoundTrip(in VertexStreamLayout layout, in MeshBuffers mesh)
        {
            int streamCount = layout.StreamCount;
            var buffers = new NativeArray<byte>[streamCount];
            byte** streams = stackalloc byte*[VertexStreamLayout.MaxStreams];
            try
            {
                for (int s = 0; s < streamCount; s++)
                {
                    buffers[s] = new NativeArray<byte>(math.max(1, layout.Stride(s) * mesh.VertexCount), Allocator.Temp);
                    streams[s] = (byte*)buffers[s].GetUnsafePtr();
                }
                VertexStreamCodec.Pack(layout, mesh, streams);
                var result = new MeshBuffers(layout.ToVertexLayout(), mesh.VertexCount, 0, 0, Allocator.Temp);
                VertexStreamCodec.Unpack(layout, streams, mesh.VertexCount, ref result);
                return result;
            }
            finally
            {
                foreach (NativeArray<byte> b in buffers)
                    if (b.IsCreated)
                        b.Dispose();
            }
        }

        static void AssertSameVertices(in MeshBuffers expected, in MeshBuffers actual, float tolerance, string what)
        {
            Assert.That(actual.Layout == expected.Layout, Is.True, what + ": layout");
            Assert.That(actual.VertexCount, Is.EqualTo(expected.VertexCount), what + ": vertex count");
            for (int v = 0; v < expected.VertexCount; v++)
                for (int k = 0; k < 3; k++)
                    Assert.That(actual.Positions[v][k], Is.EqualTo(expected.Positions[v][k]).Within(tolerance), what + ": position " + v);
            Assert.That(actual.Attributes.Length, Is.EqualTo(expected.Attributes.Length), what + ": attribute count");
            for (int i = 0; i < expected.Attributes.Length; i++)
                Assert.That(actual.Attributes[i], Is.EqualTo(expected.Attributes[i]).Within(tolerance), what + ": attribute float " + i);
        }

        [Test]
        public void ForMeshBuffers_Interleaved_RoundTripsExactly()
        {
            MeshBuffers mesh = MakeMesh(FullLayout());
            try
            {
                VertexStreamLayout layout = VertexStreamLayout.ForMeshBuffers(mesh.Layout, false);
                Assert.That(layout.StreamCount, Is.EqualTo(1));
                // position 3 + normal 3 + tangent 4 + colour 4 + uv0 2 + uv1 3 floats.
                Assert.That(layout.Stride(0), Is.EqualTo(19 * 4));
                Assert.That(layout.GetElement(layout.IndexOf(VertexChannel.Color)).Offset, Is.EqualTo(10 * 4));
                MeshBuffers back = RoundTrip(layout, mesh);
                try
                {
                    AssertSameVertices(mesh, back, 0f, "interleaved Float32");
                }
                finally
                {
                    back.Dispose();
                }
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void MultiStream_OneAttributePerStream_RoundTripsExactly()
        {
            MeshBuffers mesh = MakeMesh(FullLayout());
            try
            {
                var layout = new VertexStreamLayout();
                layout.Add(VertexChannel.Position, VertexElementFormat.Float32, 3, 0);
                layout.Add(VertexChannel.Normal, VertexElementFormat.Float32, 3, 1);
                layout.Add(VertexChannel.Tangent, VertexElementFormat.Float32, 4, 2);
                layout.Add(VertexChannel.Color, VertexElementFormat.Float32, 4, 3);
                layout.Add(VertexChannel.TexCoord0, VertexElementFormat.Float32, 2, 4);
                layout.Add(VertexChannel.TexCoord1, VertexElementFormat.Float32, 3, 5);
                Assert.That(layout.StreamCount, Is.EqualTo(6));
                Assert.That(layout.Stride(0), Is.EqualTo(12));
                Assert.That(layout.Stride(4), Is.EqualTo(8));
                for (int i = 0; i < layout.ElementCount; i++)
                    Assert.That(layout.GetElement(i).Offset, Is.EqualTo(0), "each element starts its own stream");
                MeshBuffers back = RoundTrip(layout, mesh);
                try
                {
                    AssertSameVertices(mesh, back, 0f, "multi-stream Float32");
                }
                finally
                {
                    back.Dispose();
                }
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void CompactInterleaved_HalfAndNormalizedFormats_RoundTripWithinQuantisation()
        {
            var uv = new UvDimensions();
            uv[0] = 2;
            uv[1] = 2;
            MeshBuffers mesh = MakeMesh(VertexLayout.Create(true, true, true, uv));
            try
            {
                var layout = new VertexStreamLayout();
                layout.Add(VertexChannel.Position, VertexElementFormat.Float32, 3, 0);
                layout.Add(VertexChannel.Normal, VertexElementFormat.SNorm8, 4, 0);
                layout.Add(VertexChannel.Tangent, VertexElementFormat.SNorm16, 4, 0);
                layout.Add(VertexChannel.Color, VertexElementFormat.UNorm8, 4, 0);
                layout.Add(VertexChannel.TexCoord0, VertexElementFormat.Float16, 2, 0);
                layout.Add(VertexChannel.TexCoord1, VertexElementFormat.UNorm16, 2, 0);
                // 12 + 4 + 8 + 4 + 4 + 4 bytes, packed in the order added.
                Assert.That(layout.Stride(0), Is.EqualTo(36));
                Assert.That(layout.GetElement(layout.IndexOf(VertexChannel.TexCoord0)).Offset, Is.EqualTo(28));

                // UV1 must be in [0, 1] for UNorm16: clamp the source first, as a real asset would be.
                int o = mesh.Layout.UvOffset(1);
                for (int v = 0; v < mesh.VertexCount; v++)
                {
                    mesh.Attributes[v * mesh.Layout.Stride + o] = math.saturate(mesh.Attributes[v * mesh.Layout.Stride + o]);
                    mesh.Attributes[v * mesh.Layout.Stride + o + 1] = math.saturate(mesh.Attributes[v * mesh.Layout.Stride + o + 1]);
                }

                MeshBuffers back = RoundTrip(layout, mesh);
                try
                {
                    Assert.That(back.Layout == mesh.Layout, Is.True, "layout");
                    VertexLayout l = mesh.Layout;
                    for (int v = 0; v < mesh.VertexCount; v++)
                    {
                        int b = v * l.Stride;
                        for (int k = 0; k < 3; k++)
                        {
                            Assert.That(back.Positions[v][k], Is.EqualTo(mesh.Positions[v][k]), "Float32 position is exact");
                            Assert.That(back.Attributes[b + l.NormalOffset + k], Is.EqualTo(mesh.Attributes[b + l.NormalOffset + k]).Within(0.5f / 127f + 1e-6f), "SNorm8 normal");
                        }
                        for (int k = 0; k < 4; k++)
                        {
                            Assert.That(back.Attributes[b + l.TangentOffset + k], Is.EqualTo(mesh.Attributes[b + l.TangentOffset + k]).Within(0.5f / 32767f + 1e-6f), "SNorm16 tangent");
                            Assert.That(back.Attributes[b + l.ColorOffset + k], Is.EqualTo(mesh.Attributes[b + l.ColorOffset + k]).Within(0.5f / 255f + 1e-6f), "UNorm8 colour");
                        }
                        for (int k = 0; k < 2; k++)
                        {
                            float source = mesh.Attributes[b + l.UvOffset(0) + k];
                            Assert.That(back.Attributes[b + l.UvOffset(0) + k], Is.EqualTo(source).Within(math.abs(source) * (1f / 2048f) + 1e-7f), "Float16 UV0");
                            Assert.That(back.Attributes[b + l.UvOffset(1) + k], Is.EqualTo(mesh.Attributes[b + l.UvOffset(1) + k]).Within(0.5f / 65535f + 1e-6f), "UNorm16 UV1");
                        }
                    }
                }
                finally
                {
                    back.Dispose();
                }
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void MultiStream_PositionsAloneThenInterleavedRest_MatchesTheBridgeLayout()
        {
            MeshBuffers mesh = MakeMesh(FullLayout());
            try
            {
                VertexStreamLayout layout = VertexStreamLayout.ForMeshBuffers(mesh.Layout, true);
                Assert.That(layout.StreamCount, Is.EqualTo(2));
                Assert.That(layout.Stride(0), Is.EqualTo(12));
                Assert.That(layout.Stride(1), Is.EqualTo(16 * 4));
                MeshBuffers back = RoundTrip(layout, mesh);
                try
                {
                    AssertSameVertices(mesh, back, 0f, "positions + interleaved rest");
                }
                finally
                {
                    back.Dispose();
                }
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void Unpack_KnownBytes_DecodesEveryFormat()
        {
            // One vertex, one stream: position Float16 x 4, normal SNorm16 x 2 (padded to 3 with 0), colour UNorm8 x 4,
            // UV0 UNorm16 x 2, UV1 SNorm8 x 4.
            var layout = new VertexStreamLayout();
            layout.Add(VertexChannel.Position, VertexElementFormat.Float16, 4, 0);
            layout.Add(VertexChannel.Normal, VertexElementFormat.SNorm16, 2, 0);
            layout.Add(VertexChannel.Color, VertexElementFormat.UNorm8, 4, 0);
            layout.Add(VertexChannel.TexCoord0, VertexElementFormat.UNorm16, 2, 0);
            layout.Add(VertexChannel.TexCoord1, VertexElementFormat.SNorm8, 4, 0);
            Assert.That(layout.Stride(0), Is.EqualTo(8 + 4 + 4 + 4 + 4));
            byte* bytes = stackalloc byte[24];
            ushort[] halves = { 0x3C00, 0xC000, 0x7BFF, 0x3C00 }; // 1, -2, 65504, (w) 1
            for (int i = 0; i < 4; i++) { bytes[2 * i] = (byte)halves[i]; bytes[2 * i + 1] = (byte)(halves[i] >> 8); }
            bytes[8] = 0x00; bytes[9] = 0xC0;   // SNorm16 -16384
            bytes[10] = 0x01; bytes[11] = 0x80; // SNorm16 -32767
            bytes[12] = 0xFF; bytes[13] = 0x00; bytes[14] = 0x80; bytes[15] = 0x33; // UNorm8
            bytes[16] = 0xFF; bytes[17] = 0xFF; bytes[18] = 0x00; bytes[19] = 0x80; // UNorm16 65535, 32768
            bytes[20] = 0x7F; bytes[21] = 0x81; bytes[22] = 0x80; bytes[23] = 0x00; // SNorm8 127, -127, -128, 0
            byte** streams = stackalloc byte*[VertexStreamLayout.MaxStreams];
            streams[0] = bytes;

            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, 1, 0, 0, Allocator.Temp);
            try
            {
                VertexStreamCodec.Unpack(layout, streams, 1, ref mesh);
                VertexLayout l = mesh.Layout;
                Assert.That(l.HasNormals && l.HasColors && !l.HasTangents, Is.True, "attributes present");
                Assert.That(l.UvDimension(0), Is.EqualTo(2));
                Assert.That(l.UvDimension(1), Is.EqualTo(4));
                Assert.That(mesh.Positions[0].x, Is.EqualTo(1f));
                Assert.That(mesh.Positions[0].y, Is.EqualTo(-2f));
                Assert.That(mesh.Positions[0].z, Is.EqualTo(65504f));
                Assert.That(mesh.Attributes[l.NormalOffset], Is.EqualTo(-16384f / 32767f).Within(1e-7f));
                Assert.That(mesh.Attributes[l.NormalOffset + 1], Is.EqualTo(-1f));
                Assert.That(mesh.Attributes[l.NormalOffset + 2], Is.EqualTo(0f), "missing normal z decodes as 0");
                Assert.That(mesh.Attributes[l.ColorOffset], Is.EqualTo(1f));
                Assert.That(mesh.Attributes[l.ColorOffset + 1], Is.EqualTo(0f));
                Assert.That(mesh.Attributes[l.ColorOffset + 2], Is.EqualTo(128f / 255f).Within(1e-7f));
                Assert.That(mesh.Attributes[l.ColorOffset + 3], Is.EqualTo(0x33 / 255f).Within(1e-7f));
                Assert.That(mesh.Attributes[l.UvOffset(0)], Is.EqualTo(1f));
                Assert.That(mesh.Attributes[l.UvOffset(0) + 1], Is.EqualTo(32768f / 65535f).Within(1e-7f));
                Assert.That(mesh.Attributes[l.UvOffset(1)], Is.EqualTo(1f));
                Assert.That(mesh.Attributes[l.UvOffset(1) + 1], Is.EqualTo(-1f));
                Assert.That(mesh.Attributes[l.UvOffset(1) + 2], Is.EqualTo(-1f), "-128 clamps to -1");
                Assert.That(mesh.Attributes[l.UvOffset(1) + 3], Is.EqualTo(0f));
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void Unpack_ShortColourAndOneComponentUv_ArePadded()
        {
            var layout = new VertexStreamLayout();
            layout.Add(VertexChannel.Position, VertexElementFormat.Float32, 3, 0);
            layout.Add(VertexChannel.Color, VertexElementFormat.Float32, 3, 1);
            layout.Add(VertexChannel.TexCoord2, VertexElementFormat.Float32, 1, 1);
            float* stream0 = stackalloc float[3] { 1f, 2f, 3f };
            float* stream1 = stackalloc float[4] { 0.25f, 0.5f, 0.75f, 0.125f };
            byte** streams = stackalloc byte*[VertexStreamLayout.MaxStreams];
            streams[0] = (byte*)stream0;
            streams[1] = (byte*)stream1;
            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, 1, 0, 0, Allocator.Temp);
            try
            {
                VertexStreamCodec.Unpack(layout, streams, 1, ref mesh);
                VertexLayout l = mesh.Layout;
                Assert.That(mesh.Attributes[l.ColorOffset + 3], Is.EqualTo(1f), "a colour without alpha is opaque");
                Assert.That(l.UvDimension(2), Is.EqualTo(2), "a 1-component UV becomes 2 components");
                Assert.That(mesh.Attributes[l.UvOffset(2)], Is.EqualTo(0.125f));
                Assert.That(mesh.Attributes[l.UvOffset(2) + 1], Is.EqualTo(0f));
            }
            finally
            {
                mesh.Dispose();
            }
        }

        // A tangent stored without its w (3 components) decodes with w = +1, the bitangent sign Unity assumes; w = 0 would
        // be no tangent frame at all.
        [Test]
        public void Unpack_ThreeComponentTangent_GetsWPlusOne()
        {
            var layout = new VertexStreamLayout();
            layout.Add(VertexChannel.Position, VertexElementFormat.Float32, 3, 0);
            layout.Add(VertexChannel.Tangent, VertexElementFormat.Float32, 3, 1);
            float* stream0 = stackalloc float[6] { 1f, 2f, 3f, 4f, 5f, 6f };
            float* stream1 = stackalloc float[6] { 1f, 0f, 0f, 0f, 0f, -1f };
            byte** streams = stackalloc byte*[VertexStreamLayout.MaxStreams];
            streams[0] = (byte*)stream0;
            streams[1] = (byte*)stream1;
            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, 2, 0, 0, Allocator.Temp);
            try
            {
                VertexStreamCodec.Unpack(layout, streams, 2, ref mesh);
                VertexLayout l = mesh.Layout;
                Assert.That(l.HasTangents, Is.True);
                for (int v = 0; v < 2; v++)
                {
                    for (int k = 0; k < 3; k++)
                        Assert.That(mesh.Attributes[v * l.Stride + l.TangentOffset + k], Is.EqualTo(stream1[3 * v + k]), "vertex " + v + " tangent " + k);
                    Assert.That(mesh.Attributes[v * l.Stride + l.TangentOffset + 3], Is.EqualTo(1f), "vertex " + v + " tangent w");
                }
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void Pack_AttributeTheMeshLacks_WritesDefaultsAndZeroPadding()
        {
            MeshBuffers mesh = MakeMesh(VertexLayout.PositionsOnly);
            try
            {
                var layout = new VertexStreamLayout();
                layout.Add(VertexChannel.Position, VertexElementFormat.Float32, 3, 0);
                layout.Add(VertexChannel.Normal, VertexElementFormat.Float32, 3, 0);
                layout.Add(VertexChannel.Color, VertexElementFormat.UNorm8, 4, 0);
                layout.SetStride(0, 32); // 28 bytes of elements, 4 of padding
                byte* bytes = stackalloc byte[32 * 4];
                for (int i = 0; i < 128; i++) bytes[i] = 0xAB;
                byte** streams = stackalloc byte*[VertexStreamLayout.MaxStreams];
                streams[0] = bytes;
                VertexStreamCodec.Pack(layout, mesh, streams);
                float* normal = (float*)(bytes + 32 + 12);
                Assert.That(normal[0], Is.EqualTo(0f));
                Assert.That(normal[2], Is.EqualTo(1f), "default normal (0, 0, 1)");
                Assert.That(bytes[32 + 24], Is.EqualTo(255), "default colour white");
                Assert.That(bytes[32 + 28], Is.EqualTo(0), "padding is zeroed");
                Assert.That(((float*)(bytes + 64))[1], Is.EqualTo(mesh.Positions[2].y), "vertex 2 at 2 x stride");
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void Add_InvalidElements_AreRefused()
        {
            var layout = new VertexStreamLayout();
            layout.Add(VertexChannel.Position, VertexElementFormat.Float32, 3, 0);
            Assert.Throws<ArgumentException>(() => layout.Add(VertexChannel.Normal, VertexElementFormat.Float16, 3, 0), "6 bytes is not a multiple of 4");
            Assert.Throws<ArgumentException>(() => layout.Add(VertexChannel.Color, VertexElementFormat.UNorm8, 2, 0), "2 bytes");
            Assert.Throws<ArgumentException>(() => layout.Add(VertexChannel.Position, VertexElementFormat.Float32, 3, 1), "duplicate channel");
            Assert.Throws<ArgumentOutOfRangeException>(() => layout.Add(new VertexStreamElement(VertexChannel.Normal, VertexElementFormat.Float32, 5, 0, 12)), "5 components");
            Assert.Throws<ArgumentException>(() => layout.SetStride(0, 8), "stride shorter than the position");
            Assert.That(layout.ElementCount, Is.EqualTo(1), "refused elements are not added");
        }

        [Test]
        public void Unpack_WithoutPosition_IsRefused()
        {
            var layout = new VertexStreamLayout();
            layout.Add(VertexChannel.Normal, VertexElementFormat.Float32, 3, 0);
            var mesh = new MeshBuffers(VertexLayout.PositionsOnly, 1, 0, 0, Allocator.Temp);
            try
            {
                Assert.Throws<ArgumentException>(() =>
                {
                    byte** streams = stackalloc byte*[VertexStreamLayout.MaxStreams];
                    VertexStreamCodec.Unpack(layout, streams, 0, ref mesh);
                });
            }
            finally
            {
                mesh.Dispose();
            }
        }

        [Test]
        public void Half_KnownValues_ConvertBothWays()
        {
            Assert.That(VertexFormatCodec.FloatToHalf(1f), Is.EqualTo((ushort)0x3C00));
            Assert.That(VertexFormatCodec.FloatToHalf(-2f), Is.EqualTo((ushort)0xC000));
            Assert.That(VertexFormatCodec.FloatToHalf(65504f), Is.EqualTo((ushort)0x7BFF), "largest finite half");
            Assert.That(VertexFormatCodec.FloatToHalf(65519f), Is.EqualTo((ushort)0x7BFF), "rounds down below 65520");
            Assert.That(VertexFormatCodec.FloatToHalf(65520f), Is.EqualTo((ushort)0x7C00), "65520 rounds to infinity");
            Assert.That(VertexFormatCodec.FloatToHalf(1f + 1f / 2048f), Is.EqualTo((ushort)0x3C00), "a tie rounds to even");
            Assert.That(VertexFormatCodec.FloatToHalf(1f + 3f / 2048f), Is.EqualTo((ushort)0x3C02), "a tie rounds to even (up)");
            Assert.That(VertexFormatCodec.FloatToHalf(1e-8f), Is.EqualTo((ushort)0), "below 2^-25 flushes to zero");
            Assert.That(VertexFormatCodec.FloatToHalf(6e-8f), Is.EqualTo((ushort)1), "smallest subnormal 2^-24");
            Assert.That(VertexFormatCodec.FloatToHalf(-0f), Is.EqualTo((ushort)0x8000), "negative zero keeps its sign");
            Assert.That(VertexFormatCodec.FloatToHalf(float.NegativeInfinity), Is.EqualTo((ushort)0xFC00));
            Assert.That(float.IsNaN(VertexFormatCodec.HalfToFloat(VertexFormatCodec.FloatToHalf(float.NaN))), Is.True, "NaN stays NaN");
            Assert.That(VertexFormatCodec.HalfToFloat(0x0001), Is.EqualTo(1f / 16777216f));
            Assert.That(VertexFormatCodec.HalfToFloat(0x03FF), Is.EqualTo(1023f / 16777216f), "largest subnormal");
            Assert.That(VertexFormatCodec.HalfToFloat(0x7C00), Is.EqualTo(float.PositiveInfinity));
        }

        [Test]
        public void Half_EveryNonNaNBitPattern_RoundTrips()
        {
            int mismatches = 0;
            for (int h = 0; h <= 0xFFFF; h++)
            {
                bool nan = (h & 0x7C00) == 0x7C00 && (h & 0x03FF) != 0;
                if (nan)
                    continue;
                if (VertexFormatCodec.FloatToHalf(VertexFormatCodec.HalfToFloat((ushort)h)) != h)
                    mismatches++;
            }
            Assert.That(mismatches, Is.EqualTo(0));
        }

        [Test]
        public void Normalized_Encoding_ClampsAndRoundsHalvesAwayFromZero()
        {
            byte* p = stackalloc byte[2];
            VertexFormatCodec.EncodeComponent(2f, VertexElementFormat.UNorm8, p);
            Assert.That(p[0], Is.EqualTo(255), "clamped to 1");
            VertexFormatCodec.EncodeComponent(-0.5f, VertexElementFormat.UNorm8, p);
            Assert.That(p[0], Is.EqualTo(0), "clamped to 0");
            VertexFormatCodec.EncodeComponent(0.5f / 255f, VertexElementFormat.UNorm8, p);
            Assert.That(p[0], Is.EqualTo(1), "half a step rounds up");
            VertexFormatCodec.EncodeComponent(-0.5f / 127f, VertexElementFormat.SNorm8, p);
            Assert.That((sbyte)p[0], Is.EqualTo(-1), "half a step rounds away from zero");
            VertexFormatCodec.EncodeComponent(-3f, VertexElementFormat.SNorm16, p);
            Assert.That((short)(p[0] | p[1] << 8), Is.EqualTo(-32767), "clamped to -1, the symmetric code");
            VertexFormatCodec.EncodeComponent(float.NaN, VertexElementFormat.UNorm16, p);
            Assert.That(p[0] | p[1] << 8, Is.EqualTo(0), "NaN becomes 0");
        }

        [Test]
        public void ToVertexLayout_MapsChannelsToTheMeshBuffersLayout()
        {
            var layout = new VertexStreamLayout();
            layout.Add(VertexChannel.Position, VertexElementFormat.Float32, 3, 0);
            layout.Add(VertexChannel.Tangent, VertexElementFormat.Float16, 4, 0);
            layout.Add(VertexChannel.TexCoord3, VertexElementFormat.Float32, 3, 1);
            VertexLayout floats = layout.ToVertexLayout();
            var uv = new UvDimensions();
            uv[3] = 3;
            Assert.That(floats == VertexLayout.Create(false, true, false, uv), Is.True);
        }
    }
}
