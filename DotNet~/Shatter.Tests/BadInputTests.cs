// Bad input files and option values: one line on stderr, exit code 2, and no output folder.
using System.IO;
using NUnit.Framework;

namespace RealtimeDestruction.Shatter.Tests
{
    [TestFixture]
    public class BadInputTests
    {
        ShatterHarness m_Harness;

        [SetUp]
        public void SetUp() => m_Harness = new ShatterHarness();

        [TearDown]
        public void TearDown() => m_Harness.Dispose();

        // Each case: the input file's name and text (null = no file written), then the extra arguments.
        static readonly object[] s_BadFiles =
        {
            new object[] { "missing.obj", null, "not found" },
            new object[] { "empty.obj", "", "empty" },
            new object[] { "blank.off", "\n  \n", "empty" },
            new object[] { "positions-only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces" },
            new object[] { "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "nan" },
            new object[] { "out-of-range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "out of range" },
            new object[] { "zero-index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "index 0" },
            new object[] { "garbage.obj", "v 0 0 zero\n", "malformed" },
            new object[] { "out-of-range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "out of range" },
            new object[] { "no-header.off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "OFF" },
            new object[] { "no-faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "empty mesh" },
            new object[] { "mesh.stl", "solid x\n", ".obj or .off" },
        };

        [TestCaseSource(nameof(s_BadFiles))]
        public void Run_BadInputFile_ExitsWith2AndWritesNothing(string name, string text, string reason)
        {
            string path = text == null ? m_Harness.PathOf(name) : m_Harness.Write(name, text);
            ShatterOutcome run = m_Harness.Run("out", path);
            AssertRejected(run, reason, name);
        }

        [Test]
        public void Run_FolderAsInput_ExitsWith2()
        {
            Directory.CreateDirectory(m_Harness.PathOf("folder.obj"));
            ShatterOutcome run = m_Harness.Run("out", m_Harness.PathOf("folder.obj"));
            AssertRejected(run, "folder", "folder.obj");
        }

        static readonly object[] s_BadOptions =
        {
            new object[] { new[] { "--generations", "-1" }, "--generations" },
            new object[] { new[] { "--generations", "99" }, "--generations" },
            new object[] { new[] { "--generations", "two" }, "two" },
            new object[] { new[] { "--split", "five-way" }, "five-way" },
            new object[] { new[] { "--impact", "1,2" }, "--impact" },
            new object[] { new[] { "--impact", "1,nan,2" }, "--impact" },
            new object[] { new[] { "--direction", "0,0,0" }, "--direction" },
            new object[] { new[] { "--threads", "-2" }, "--threads" },
            new object[] { new[] { "--threads", "0" }, "--threads" },
            new object[] { new[] { "--threads", "1000" }, "--threads" },
            new object[] { new[] { "--seed", "-5" }, "-5" },
            new object[] { new[] { "--material", "cheese", "--speed", "5" }, "cheese" },
            new object[] { new[] { "--material", "glass" }, "--speed" },
            new object[] { new[] { "--speed", "5" }, "--material" },
            new object[] { new[] { "--material", "glass", "--speed", "-1" }, "--speed" },
            new object[] { new[] { "--material", "glass", "--speed", "3", "--generations", "2" }, "either" },
            new object[] { new[] { "--no-such-option" }, "--no-such-option" },
        };

        [TestCaseSource(nameof(s_BadOptions))]
        public void Run_BadOption_ExitsWith2AndWritesNothing(string[] args, string reason)
        {
            ShatterOutcome run = m_Harness.Run("out", args);
            AssertRejected(run, reason);
        }

        [Test]
        public void Run_OutIsAFile_ExitsWith2AndKeepsTheFile()
        {
            string file = m_Harness.Write("out", "not a folder");
            ShatterOutcome run = m_Harness.Run("out");
            Assert.That(run.ExitCode, Is.EqualTo(ShatterTool.ExitBadInput), run.ToString());
            Assert.That(File.ReadAllText(file), Is.EqualTo("not a folder"));
        }

        [Test]
        public void Run_OutIsAFolderShatterDidNotWrite_ExitsWith2AndKeepsIt()
        {
            Directory.CreateDirectory(m_Harness.PathOf("out"));
            string keep = m_Harness.Write(Path.Combine("out", "notes.txt"), "mine");
            ShatterOutcome run = m_Harness.Run("out");
            Assert.That(run.ExitCode, Is.EqualTo(ShatterTool.ExitBadInput), run.ToString());
            Assert.That(run.Stderr, Does.Contain("refusing to replace"));
            Assert.That(File.ReadAllText(keep), Is.EqualTo("mine"));
            Assert.That(m_Harness.EntriesExcept(), Is.EqualTo(new[] { "out" }));
        }

        [Test]
        public void Run_BadInput_LeavesAnEarlierOutputFolderAsItWas()
        {
            Directory.CreateDirectory(m_Harness.PathOf("out"));
            string keep = m_Harness.Write(Path.Combine("out", "summary.json"), "{ \"tool\": \"shatter\" }");
            ShatterOutcome run = m_Harness.Run("out", m_Harness.PathOf("missing.off"));
            Assert.That(run.ExitCode, Is.EqualTo(ShatterTool.ExitBadInput), run.ToString());
            Assert.That(run.Stderr, Does.Contain("not found"));
            Assert.That(File.ReadAllText(keep), Is.EqualTo("{ \"tool\": \"shatter\" }"));
            Assert.That(m_Harness.EntriesExcept(), Is.EqualTo(new[] { "out" }));
        }

        void AssertRejected(ShatterOutcome run, string reason, params string[] inputs)
        {
            Assert.That(run.ExitCode, Is.EqualTo(ShatterTool.ExitBadInput), run.ToString());
            Assert.That(run.Stdout, Is.Empty, run.ToString());
            string line = run.Stderr.TrimEnd('\n', '\r');
            Assert.That(line, Does.Not.Contain("\n"), "one line: " + run.Stderr);
            Assert.That(line, Does.StartWith("shatter: "));
            Assert.That(line, Does.Contain(reason).IgnoreCase);
            Assert.That(m_Harness.EntriesExcept(inputs), Is.Empty, "no output folder, no temporary folder");
        }
    }
}
