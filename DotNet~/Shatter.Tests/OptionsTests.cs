// Inputs and options of shatter: OBJ and OFF files, seeds, materials, threads, split modes, replacing the output.
using System;
using System.IO;
using System.Linq;
using System.Text.Json;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Tests.Core.Fixtures;
using Unity.Jobs.LowLevel.Unsafe;

namespace RealtimeDestruction.Shatter.Tests
{
    [TestFixture]
    public class OptionsTests
    {
        ShatterHarness m_Harness;

        [SetUp]
        public void SetUp() => m_Harness = new ShatterHarness();

        [TearDown]
        public void TearDown() => m_Harness.Dispose();

        [Test]
        public void Run_SameSeed_WritesIdenticalFragments_AnotherSeedOthers()
        {
            ShatterOutcome a = m_Harness.Run("a", "--seed", "7", "--generations", "2");
            ShatterOutcome b = m_Harness.Run("b", "--seed", "7", "--generations", "2");
            ShatterOutcome c = m_Harness.Run("c", "--seed", "8", "--generations", "2");
            Assert.That(a.ExitCode, Is.EqualTo(0), a.ToString());
            Assert.That(b.ExitCode, Is.EqualTo(0), b.ToString());
            Assert.That(c.ExitCode, Is.EqualTo(0), c.ToString());
            string[] filesA = a.FragmentFiles, filesB = b.FragmentFiles;
            Assert.That(filesB.Select(Path.GetFileName), Is.EqualTo(filesA.Select(Path.GetFileName)));
            for (int i = 0; i < filesA.Length; i++)
                Assert.That(File.ReadAllBytes(filesB[i]), Is.EqualTo(File.ReadAllBytes(filesA[i])), Path.GetFileName(filesA[i]));
            Assert.That(File.ReadAllBytes(c.FragmentFiles[0]), Is.Not.EqualTo(File.ReadAllBytes(filesA[0])), "the seed matters");
        }

        // --threads N is N threads in total: 1 is the main thread alone, the most is every worker and the main thread;
        // the fragments are the same bytes for any N.
        [Test]
        public void Run_Threads_CountTheMainThread_SameFragmentsForAnyCount()
        {
            int most = ShatterTool.MaxThreads;
            ShatterOutcome one = m_Harness.Run("one", "--seed", "3", "--generations", "3", "--threads", "1");
            ShatterOutcome all = m_Harness.Run("all", "--seed", "3", "--generations", "3", "--threads", most.ToString());
            Assert.That(one.ExitCode, Is.EqualTo(0), one.ToString());
            Assert.That(all.ExitCode, Is.EqualTo(0), all.ToString());
            using (JsonDocument a = Summary(one))
                Assert.That(a.RootElement.GetProperty("settings").GetProperty("threads").GetInt32(), Is.EqualTo(1));
            using (JsonDocument b = Summary(all))
                Assert.That(b.RootElement.GetProperty("settings").GetProperty("threads").GetInt32(), Is.EqualTo(most));
            Assert.That(all.FragmentFiles.Select(Path.GetFileName), Is.EqualTo(one.FragmentFiles.Select(Path.GetFileName)));
            for (int i = 0; i < one.FragmentFiles.Length; i++)
                Assert.That(File.ReadAllBytes(all.FragmentFiles[i]), Is.EqualTo(File.ReadAllBytes(one.FragmentFiles[i])), Path.GetFileName(one.FragmentFiles[i]));
            ShatterOutcome beyond = m_Harness.Run("beyond", "--threads", (most + 1).ToString());
            Assert.That(beyond.ExitCode, Is.EqualTo(ShatterTool.ExitBadInput), beyond.ToString());
            Assert.That(beyond.Stderr, Does.Contain("--threads"));
        }

        [Test]
        public void Run_ObjWithGroups_KeepsTheGroupsAndAddsTheInterior()
        {
            string input = m_Harness.Write("cube.obj", ShatterHarness.CubeObj());
            ShatterOutcome run = m_Harness.Run("out", input, "--generations", "2", "--split", "three-way", "--impact", "0.1,0.5,0.05");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            double total = 0.0;
            foreach (string file in run.FragmentFiles)
            {
                var mesh = ShatterHarness.LoadObj(file, out string[] names);
                try
                {
                    Assert.That(ShatterHarness.Edges(mesh).IsClosed, Is.True, file);
                    Assert.That(names.Last(), Does.EndWith("/interior/interior"), file);
                    Assert.That(names.Take(names.Length - 1).All(n => n.EndsWith("/front/front") || n.EndsWith("/back/back")),
                        Is.True, file + ": " + string.Join(", ", names));
                    total += MeshStats.SignedVolume(mesh);
                }
                finally
                {
                    mesh.Dispose();
                }
            }
            Assert.That(total, Is.EqualTo(1.0).Within(1e-4));
            using (JsonDocument summary = Summary(run))
            {
                Assert.That(summary.RootElement.GetProperty("settings").GetProperty("split").GetString(), Is.EqualTo("three-way"));
                Assert.That(summary.RootElement.GetProperty("input").GetProperty("subMeshes").GetInt32(), Is.EqualTo(2));
            }
        }

        [Test]
        public void Run_OffPositionsOnlyOnTheMainThread_GetsNormalsAndUvs()
        {
            string input = m_Harness.Write("cube.off", ShatterHarness.CubeOff);
            int workers = JobsUtility.JobWorkerCount;
            ShatterOutcome run = m_Harness.Run("out", input, "--generations", "1", "--threads", "1");
            Assert.That(JobsUtility.JobWorkerCount, Is.EqualTo(workers), "--threads holds for the run only");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            Assert.That(run.FragmentFiles.Length, Is.GreaterThanOrEqualTo(2));
            var mesh = ShatterHarness.LoadObj(run.FragmentFiles[0], out _);
            try
            {
                Assert.That(mesh.Layout.HasNormals, Is.True);
                Assert.That(mesh.Layout.HasUv(0), Is.True);
                Assert.That(ShatterHarness.Edges(mesh).IsClosed, Is.True);
            }
            finally
            {
                mesh.Dispose();
            }
            using (JsonDocument summary = Summary(run))
            {
                var generated = summary.RootElement.GetProperty("input").GetProperty("generatedAttributes")
                    .EnumerateArray().Select(e => e.GetString()).ToArray();
                Assert.That(generated, Is.EqualTo(new[] { "normals", "uv" }));
                Assert.That(summary.RootElement.GetProperty("input").GetProperty("path").GetString(), Is.EqualTo(input));
                Assert.That(summary.RootElement.GetProperty("settings").GetProperty("threads").GetInt32(), Is.EqualTo(1), "the main thread alone");
            }
        }

        [Test]
        public void Run_OpenInput_WarnsAndStillWritesEverything()
        {
            string input = m_Harness.Write("open.obj", ShatterHarness.CubeObj(withHole: true));
            ShatterOutcome run = m_Harness.Run("out", input, "--generations", "1");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            Assert.That(run.Stderr, Does.Contain("warning: the input is open"));
            using (JsonDocument summary = Summary(run))
            {
                JsonElement root = summary.RootElement;
                Assert.That(root.GetProperty("input").GetProperty("closed").GetBoolean(), Is.False);
                Assert.That(root.GetProperty("warnings").EnumerateArray().Any(w => w.GetString().Contains("open")), Is.True);
            }
            Assert.That(File.Exists(Path.Combine(run.OutputDirectory, "preview.png")), Is.True);
        }

        [Test]
        public void Run_MaterialAndSpeed_UsesTheImpactResponse()
        {
            ShatterOutcome run = m_Harness.Run("out", "--material", "Glass", "--speed", "6");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            // The sample is a solid of about 0.52 m^3: heavy enough that the speed alone decides.
            int expected = ImpactResponse.Evaluate(MaterialPresets.Glass, new ImpactInfo(6f, 1e9f)).Generations;
            using (JsonDocument summary = Summary(run))
            {
                JsonElement settings = summary.RootElement.GetProperty("settings");
                Assert.That(settings.GetProperty("material").GetString(), Is.EqualTo("glass"));
                Assert.That(settings.GetProperty("speed").GetSingle(), Is.EqualTo(6f));
                Assert.That(settings.GetProperty("generations").GetInt32(), Is.EqualTo(expected));
                Assert.That(settings.GetProperty("density").GetSingle(), Is.EqualTo(MaterialPresets.Glass.Density));
            }
        }

        [Test]
        public void Run_MaterialTooSlowToBreak_WritesTheWholeInputAsOneFragment()
        {
            ShatterOutcome run = m_Harness.Run("out", "--material", "concrete", "--speed", "1");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            Assert.That(run.Stderr, Does.Contain("does not break"));
            Assert.That(run.FragmentFiles.Length, Is.EqualTo(1));
        }

        [Test]
        public void Run_EarlierOutputFolder_IsReplacedAsAWhole()
        {
            ShatterOutcome first = m_Harness.Run("out", "--generations", "3");
            Assert.That(first.ExitCode, Is.EqualTo(0), first.ToString());
            int before = first.FragmentFiles.Length;
            ShatterOutcome run = m_Harness.Run("out", "--generations", "1");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            Assert.That(run.FragmentFiles.Length, Is.LessThan(before), "the earlier run's extra fragments are gone");
            using (JsonDocument summary = Summary(run))
                Assert.That(summary.RootElement.GetProperty("fragments").GetArrayLength(), Is.EqualTo(run.FragmentFiles.Length));
            Assert.That(m_Harness.EntriesExcept(), Is.EqualTo(new[] { "out" }), "no temporary or old folder is left");
        }

        [Test]
        public void Run_Help_PrintsUsageAndSucceeds()
        {
            var stdout = new StringWriter();
            var stderr = new StringWriter();
            int code = ShatterTool.Run(new[] { "--help" }, stdout, stderr);
            Assert.That(code, Is.EqualTo(0), stderr.ToString());
            Assert.That(stdout.ToString(), Does.Contain("--generations"));
            Assert.That(stdout.ToString(), Does.Contain("--material"));
        }

        [Test]
        public void Run_RealMeshWithUvs_FragmentsAreClosed()
        {
            string path = TestMeshes.PathOf("spot.obj");
            ShatterOutcome run = m_Harness.Run("out", path, "--generations", "2");
            Assert.That(run.ExitCode, Is.EqualTo(0), run.ToString());
            using (JsonDocument summary = Summary(run))
            {
                JsonElement root = summary.RootElement;
                Assert.That(root.GetProperty("input").GetProperty("closed").GetBoolean(), Is.True);
                foreach (JsonElement f in root.GetProperty("fragments").EnumerateArray())
                    Assert.That(f.GetProperty("closed").GetBoolean(), Is.True, f.GetProperty("file").GetString());
                double input = root.GetProperty("input").GetProperty("volume").GetDouble();
                double total = root.GetProperty("totals").GetProperty("volume").GetDouble();
                Assert.That(total, Is.EqualTo(input).Within(1e-4 * Math.Abs(input)));
            }
        }

        static JsonDocument Summary(ShatterOutcome run) =>
            JsonDocument.Parse(File.ReadAllText(Path.Combine(run.OutputDirectory, "summary.json")));
    }
}
