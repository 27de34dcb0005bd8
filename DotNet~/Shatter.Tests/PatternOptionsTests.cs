// --pattern and --pieces end to end: Voronoi cells of the sample and of a file, the summary, and the option errors.
using System.IO;
using System.Linq;
using System.Text.Json;
using NUnit.Framework;
using RealtimeDestruction.Core;

namespace RealtimeDestruction.Shatter.Tests
{
    [TestFixture]
    public class PatternOptionsTests
    {
        ShatterHarness m_Harness;

        [SetUp]
        public void SetUp() => m_Harness = new ShatterHarness();

        [TearDown]
        public void TearDown() => m_Harness.Dispose();

        static JsonDocument Summary(ShatterOutcome run) =>
            JsonDocument.Parse(File.ReadAllText(Path.Combine(run.OutputDirectory, "summary.json")));

        [Test]
        public void Voronoi_Pieces_WritesClosedFragments_VolumesAddUp_SummaryRecordsThePattern()
        {
            ShatterOutcome run = m_Harness.Run("out", "--pattern", "voronoi", "--pieces", "12", "--seed", "3");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            using (JsonDocument doc = Summary(run))
            {
                JsonElement root = doc.RootElement;
                JsonElement settings = root.GetProperty("settings");
                Assert.That(settings.GetProperty("pattern").GetString(), Is.EqualTo("voronoi"));
                Assert.That(settings.GetProperty("cells").GetInt32(), Is.EqualTo(12));
                JsonElement[] fragments = root.GetProperty("fragments").EnumerateArray().ToArray();
                Assert.That(fragments.Length, Is.EqualTo(run.FragmentFiles.Length));
                Assert.That(fragments.Length, Is.InRange(2, 12), "a convex sample gives one piece per non-empty cell");
                foreach (JsonElement f in fragments)
                {
                    Assert.That(f.GetProperty("closed").GetBoolean(), Is.True, f.GetProperty("file").GetString());
                    Assert.That(f.GetProperty("capTriangles").GetInt32(), Is.GreaterThan(0));
                }
                Assert.That(root.GetProperty("totals").GetProperty("volumeRelativeError").GetDouble(), Is.LessThan(1e-6));
                Assert.That(root.GetProperty("warnings").GetArrayLength(), Is.EqualTo(0));
            }
            Assert.That(File.Exists(Path.Combine(run.OutputDirectory, "preview.png")), Is.True);
            Assert.That(File.Exists(Path.Combine(run.OutputDirectory, "fragments.glb")), Is.True);
        }

        [Test]
        public void Voronoi_SameSeed_IdenticalFragments_AnyThreadCount()
        {
            ShatterOutcome a = m_Harness.Run("a", "--pattern", "voronoi", "--pieces", "9", "--seed", "5", "--threads", "1");
            ShatterOutcome b = m_Harness.Run("b", "--pattern", "voronoi", "--pieces", "9", "--seed", "5", "--threads", "2");
            Assert.That(a.ExitCode, Is.EqualTo(0), a.ToString());
            Assert.That(b.ExitCode, Is.EqualTo(0), b.ToString());
            Assert.That(b.FragmentFiles.Select(Path.GetFileName), Is.EqualTo(a.FragmentFiles.Select(Path.GetFileName)));
            for (int i = 0; i < a.FragmentFiles.Length; i++)
                Assert.That(File.ReadAllBytes(b.FragmentFiles[i]), Is.EqualTo(File.ReadAllBytes(a.FragmentFiles[i])));
        }

        [Test]
        public void Voronoi_WithoutPieces_TakesTheDefaultCells()
        {
            string input = m_Harness.Write("cube.obj", ShatterHarness.CubeObj());
            ShatterOutcome run = m_Harness.Run("out", input, "--pattern", "voronoi");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            using (JsonDocument doc = Summary(run))
                Assert.That(doc.RootElement.GetProperty("settings").GetProperty("cells").GetInt32(), Is.EqualTo(ShatterTool.DefaultPieces));
            foreach (string file in run.FragmentFiles)
            {
                var mesh = ShatterHarness.LoadObj(file, out string[] names);
                try
                {
                    Assert.That(ShatterHarness.Edges(mesh).IsClosed, Is.True, file);
                    Assert.That(names.Last(), Does.EndWith("/interior/interior"), file);
                }
                finally
                {
                    mesh.Dispose();
                }
            }
        }

        // With --material the material's impact response decides the cells: as many as its generations make pieces.
        [Test]
        public void Voronoi_WithMaterial_TheImpactDecidesTheCells()
        {
            ShatterOutcome run = m_Harness.Run("out", "--pattern", "voronoi", "--material", "glass", "--speed", "7.7");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            using (JsonDocument doc = Summary(run))
            {
                JsonElement settings = doc.RootElement.GetProperty("settings");
                int generations = settings.GetProperty("generations").GetInt32();
                Assert.That(generations, Is.GreaterThan(0));
                Assert.That(settings.GetProperty("cells").GetInt32(), Is.EqualTo(ImpactResponse.VoronoiCells(generations)));
                Assert.That(settings.GetProperty("material").GetString(), Is.EqualTo("glass"));
            }
            ShatterOutcome slow = m_Harness.Run("slow", "--pattern", "voronoi", "--material", "concrete", "--speed", "1");
            Assert.That(slow.ExitCode, Is.EqualTo(0), slow.ToString());
            Assert.That(slow.FragmentFiles.Length, Is.EqualTo(1), "too slow to break: the whole input");
            Assert.That(slow.Stderr, Does.Contain("does not break"));
        }

        [Test]
        public void Planes_IsTheDefault_AndTheSummarySaysSo()
        {
            ShatterOutcome run = m_Harness.Run("out", "--generations", "2");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            using (JsonDocument doc = Summary(run))
            {
                JsonElement settings = doc.RootElement.GetProperty("settings");
                Assert.That(settings.GetProperty("pattern").GetString(), Is.EqualTo("planes"));
                Assert.That(settings.GetProperty("cells").ValueKind, Is.EqualTo(JsonValueKind.Null));
            }
        }

        [TestCase("--pieces", "5")]
        [TestCase("--pattern", "planes", "--pieces", "5")]
        [TestCase("--pattern", "voronoi", "--generations", "3")]
        [TestCase("--pattern", "voronoi", "--pieces", "0")]
        [TestCase("--pattern", "voronoi", "--pieces", "257")]
        [TestCase("--pattern", "voronoi", "--pieces", "many")]
        [TestCase("--pattern", "cubes")]
        [TestCase("--pattern", "voronoi", "--pieces", "4", "--material", "glass", "--speed", "5")]
        public void BadPatternOptions_ExitTwo_OneLine_NothingWritten(params string[] args)
        {
            ShatterOutcome run = m_Harness.Run("out", args);
            Assert.That(run.ExitCode, Is.EqualTo(ShatterTool.ExitBadInput), run.ToString());
            Assert.That(run.Stderr.Trim().Split('\n').Length, Is.EqualTo(1), run.Stderr);
            Assert.That(Directory.Exists(run.OutputDirectory), Is.False);
        }
    }
}
