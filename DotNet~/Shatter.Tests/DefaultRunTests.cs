// The default run (built-in sample, default options): every output is written and consistent.
using System;
using System.IO;
using System.Linq;
using System.Text.Json;
using NUnit.Framework;
using RealtimeDestruction.Core;
using SharpGLTF.Schema2;
using SkiaSharp;
using UnityStandIns;

namespace RealtimeDestruction.Shatter.Tests
{
    [TestFixture]
    public class DefaultRunTests
    {
        ShatterHarness m_Harness;
        ShatterOutcome m_Run;
        int m_LiveAllocationsAfterRun;

        [OneTimeSetUp]
        public void RunOnce()
        {
            m_Harness = new ShatterHarness();
            int mark = NativeLeakTracker.Mark();
            m_Run = m_Harness.Run("out");
            m_LiveAllocationsAfterRun = NativeLeakTracker.LiveCountSince(mark);
        }

        [OneTimeTearDown]
        public void CleanUp() => m_Harness.Dispose();

        [Test]
        public void Run_NoInput_SucceedsAndReportsOnStdout()
        {
            Assert.That(m_Run.ExitCode, Is.EqualTo(ShatterTool.ExitSuccess), m_Run.ToString());
            Assert.That(m_Run.Stdout, Does.Contain("fragments in"));
            Assert.That(m_Run.Stderr, Is.Empty, "no warning for the closed sample, and no progress bar off a terminal");
        }

        [Test]
        public void Run_NoInput_WritesEveryOutput()
        {
            Assert.That(Directory.Exists(m_Run.OutputDirectory), Is.True, m_Run.ToString());
            string[] names = Directory.GetFiles(m_Run.OutputDirectory).Select(Path.GetFileName).ToArray();
            Assert.That(names, Does.Contain("summary.json"));
            Assert.That(names, Does.Contain("preview.png"));
            Assert.That(names, Does.Contain("fragments.glb"));
            Assert.That(names, Does.Contain("fragments.mtl"));
            Assert.That(m_Run.FragmentFiles.Length, Is.GreaterThanOrEqualTo(2));
            Assert.That(Path.GetFileName(m_Run.FragmentFiles[0]), Is.EqualTo("fragment-000.obj"));
            Assert.That(m_Harness.EntriesExcept(), Is.EqualTo(new[] { "out" }), "the temporary folder is gone");
        }

        [Test]
        public void Run_NoInput_LeavesNoNativeAllocation()
        {
            Assert.That(m_LiveAllocationsAfterRun, Is.EqualTo(0));
        }

        [Test]
        public void FragmentObjs_Reload_ClosedWithCapGroupAndVolumesAddingUp()
        {
            double total = 0.0;
            foreach (string file in m_Run.FragmentFiles)
            {
                var mesh = ShatterHarness.LoadObj(file, out string[] names);
                try
                {
                    Assert.That(ShatterHarness.Edges(mesh).IsClosed, Is.True, file + " is closed");
                    Assert.That(mesh.Layout.HasNormals, Is.True, file + " has normals");
                    Assert.That(mesh.Layout.HasUv(0), Is.True, file + " has UVs");
                    Assert.That(names.Last(), Is.EqualTo("fragment-" + Path.GetFileNameWithoutExtension(file).Substring(9) + "/interior/interior"),
                        file + ": the cap is the last group, with material interior");
                    double volume = MeshStats.SignedVolume(mesh);
                    Assert.That(volume, Is.GreaterThan(0.0), file);
                    total += volume;
                }
                finally
                {
                    mesh.Dispose();
                }
            }
            double input = Summary().RootElement.GetProperty("input").GetProperty("volume").GetDouble();
            Assert.That(total, Is.EqualTo(input).Within(1e-4 * input));
        }

        [Test]
        public void Mtl_DefinesTheSurfaceAndInteriorMaterials()
        {
            string mtl = File.ReadAllText(Path.Combine(m_Run.OutputDirectory, "fragments.mtl"));
            Assert.That(mtl, Does.Contain("newmtl surface"));
            Assert.That(mtl, Does.Contain("newmtl interior"));
            Assert.That(File.ReadAllText(m_Run.FragmentFiles[0]), Does.Contain("mtllib fragments.mtl"));
        }

        [Test]
        public void SummaryJson_Parses_AndMatchesTheFragments()
        {
            using (JsonDocument doc = Summary())
            {
                JsonElement root = doc.RootElement;
                JsonElement input = root.GetProperty("input");
                Assert.That(input.GetProperty("path").ValueKind, Is.EqualTo(JsonValueKind.Null));
                Assert.That(input.GetProperty("triangles").GetInt32(), Is.GreaterThan(0));
                Assert.That(input.GetProperty("vertices").GetInt32(), Is.GreaterThan(0));
                Assert.That(input.GetProperty("closed").GetBoolean(), Is.True);
                Assert.That(input.GetProperty("volume").GetDouble(), Is.GreaterThan(0.0));

                JsonElement settings = root.GetProperty("settings");
                Assert.That(settings.GetProperty("generations").GetInt32(), Is.EqualTo(ShatterTool.DefaultGenerations));
                Assert.That(settings.GetProperty("seed").GetUInt32(), Is.EqualTo(1u));
                Assert.That(settings.GetProperty("split").GetString(), Is.EqualTo("four-way"));
                float[] bounds = Floats(input.GetProperty("boundsMax"));
                Assert.That(Floats(settings.GetProperty("impact"))[1], Is.EqualTo(bounds[1]), "the impact is at the top by default");

                JsonElement[] fragments = root.GetProperty("fragments").EnumerateArray().ToArray();
                Assert.That(fragments.Length, Is.EqualTo(m_Run.FragmentFiles.Length));
                Assert.That(root.GetProperty("totals").GetProperty("fragments").GetInt32(), Is.EqualTo(fragments.Length));
                for (int i = 0; i < fragments.Length; i++)
                {
                    JsonElement f = fragments[i];
                    Assert.That(f.GetProperty("file").GetString(), Is.EqualTo(Path.GetFileName(m_Run.FragmentFiles[i])));
                    Assert.That(f.GetProperty("closed").GetBoolean(), Is.True);
                    Assert.That(f.GetProperty("triangles").GetInt32(), Is.EqualTo(ObjFaceCount(m_Run.FragmentFiles[i])));
                    Assert.That(f.GetProperty("mass").GetDouble(), Is.GreaterThan(0.0));
                    Assert.That(Floats(f.GetProperty("centroid")).Length, Is.EqualTo(3));
                }
                JsonElement timings = root.GetProperty("timingsMs");
                foreach (string stage in new[] { "load", "fracture", "write" })
                    Assert.That(timings.GetProperty(stage).GetDouble(), Is.GreaterThanOrEqualTo(0.0), stage);
                Assert.That(root.GetProperty("warnings").GetArrayLength(), Is.EqualTo(0));
            }
        }

        [Test]
        public void PreviewPng_DecodesAtTheExpectedSize_WithCapColouredPixels()
        {
            using (SKBitmap bitmap = SKBitmap.Decode(Path.Combine(m_Run.OutputDirectory, "preview.png")))
            {
                Assert.That(bitmap, Is.Not.Null);
                Assert.That(bitmap.Width, Is.EqualTo(PreviewRenderer.Width));
                Assert.That(bitmap.Height, Is.EqualTo(PreviewRenderer.Height));
                var colours = new System.Collections.Generic.HashSet<uint>();
                int orange = 0;
                for (int y = 0; y < bitmap.Height; y += 3)
                {
                    for (int x = 0; x < bitmap.Width; x += 3)
                    {
                        SKColor c = bitmap.GetPixel(x, y);
                        colours.Add((uint)c);
                        if (c.Red > 150 && c.Red > c.Green + 40 && c.Green > c.Blue + 30)
                            orange++;
                    }
                }
                Assert.That(colours.Count, Is.GreaterThan(100), "not a uniform image");
                Assert.That(orange, Is.GreaterThan(50), "cap faces are drawn in the cap colour");
            }
        }

        [Test]
        public void Glb_Loads_WithANodePerFragmentAndTheInteriorMaterial()
        {
            string path = Path.Combine(m_Run.OutputDirectory, "fragments.glb");
            byte[] bytes = File.ReadAllBytes(path);
            Assert.That(System.Text.Encoding.ASCII.GetString(bytes, 0, 4), Is.EqualTo("glTF"));
            ModelRoot model = ModelRoot.Load(path);
            Assert.That(model.LogicalNodes.Count, Is.EqualTo(m_Run.FragmentFiles.Length));
            Assert.That(model.LogicalMaterials.Select(m => m.Name), Does.Contain("interior"));
            int triangles = model.LogicalMeshes.SelectMany(m => m.Primitives).Sum(p => p.GetTriangleIndices().Count());
            int objTriangles = m_Run.FragmentFiles.Sum(ObjFaceCount);
            Assert.That(triangles, Is.EqualTo(objTriangles));
        }

        JsonDocument Summary() => JsonDocument.Parse(File.ReadAllText(Path.Combine(m_Run.OutputDirectory, "summary.json")));

        static float[] Floats(JsonElement array) => array.EnumerateArray().Select(e => e.GetSingle()).ToArray();

        static int ObjFaceCount(string path) => File.ReadLines(path).Count(l => l.StartsWith("f ", StringComparison.Ordinal));
    }
}
