// INPUT that is not a regular file (a device, a FIFO, a folder, a dangling link) or too large: refused before it is
// opened, with exit 2 and one line; a link to a regular file is read through.
using System;
using System.IO;
using System.Threading.Tasks;
using NUnit.Framework;

namespace RealtimeDestruction.Shatter.Tests
{
    [TestFixture]
    public class InputFileTests
    {
        ShatterHarness m_Harness;

        [SetUp]
        public void SetUp() => m_Harness = new ShatterHarness();

        [TearDown]
        public void TearDown() => m_Harness.Dispose();

        // Runs on another thread so that a run blocked in open() fails the test instead of hanging it.
        ShatterOutcome RunBounded(params string[] args)
        {
            Task<ShatterOutcome> run = Task.Run(() => m_Harness.Run("out", args));
            Assert.That(run.Wait(TimeSpan.FromMinutes(2)), Is.True, "the run returns instead of blocking or reading on");
            return run.Result;
        }

        void AssertRefused(ShatterOutcome run, string reason, params string[] inputs)
        {
            Assert.That(run.ExitCode, Is.EqualTo(ShatterTool.ExitBadInput), run.ToString());
            Assert.That(run.Stderr.TrimEnd('\n'), Does.Not.Contain("\n"), "one line");
            Assert.That(run.Stderr, Does.Contain(reason));
            Assert.That(m_Harness.EntriesExcept(inputs), Is.Empty, "nothing written");
        }

        [TestCase("z.obj", "/dev/zero")]
        [TestCase("r.off", "/dev/urandom")]
        [TestCase("n.glb", "/dev/null")]
        public void Run_LinkToADevice_IsRefusedWithoutReadingIt(string name, string device)
        {
            PosixFiles.RequireUnix();
            File.CreateSymbolicLink(m_Harness.PathOf(name), device);
            AssertRefused(RunBounded(m_Harness.PathOf(name)), "not a regular file", name);
        }

        [Test]
        public void Run_Fifo_IsRefusedWithoutOpeningIt()
        {
            PosixFiles.RequireUnix();
            Assert.That(PosixFiles.MakeFifo(m_Harness.PathOf("f.obj")), Is.EqualTo(0), "mkfifo");
            AssertRefused(RunBounded(m_Harness.PathOf("f.obj")), "not a regular file", "f.obj");
        }

        [Test]
        public void Run_FolderNamedLikeAMesh_IsRefused()
        {
            Directory.CreateDirectory(m_Harness.PathOf("d.obj"));
            AssertRefused(RunBounded(m_Harness.PathOf("d.obj")), "is a folder", "d.obj");
        }

        [TestCase("/nonexistent-shatter-target.obj")]
        [TestCase("loop.obj")]
        public void Run_DanglingOrLoopingLink_IsRefused(string target)
        {
            File.CreateSymbolicLink(m_Harness.PathOf("loop.obj"), target == "loop.obj" ? m_Harness.PathOf("loop.obj") : target);
            AssertRefused(RunBounded(m_Harness.PathOf("loop.obj")), "symbolic link to nothing", "loop.obj");
        }

        [Test]
        public void Run_LinkToARegularFile_IsReadThrough()
        {
            string cube = m_Harness.Write("cube.obj", ShatterHarness.CubeObj());
            File.CreateSymbolicLink(m_Harness.PathOf("link.obj"), cube);
            ShatterOutcome run = RunBounded(m_Harness.PathOf("link.obj"), "-g", "1");
            Assert.That(run.ExitCode, Is.EqualTo(ShatterTool.ExitSuccess), run.ToString());
            Assert.That(run.FragmentFiles, Has.Length.EqualTo(2));
        }

        // A sparse file: its size is above the limit without its bytes being written.
        [Test]
        public void Run_FileLargerThanTheLimit_IsRefusedBeforeReading()
        {
            string path = m_Harness.PathOf("huge.obj");
            using (var stream = new FileStream(path, FileMode.CreateNew))
                stream.SetLength(InputFile.MaxBytes + 1);
            AssertRefused(RunBounded(path), "more than the supported " + InputFile.MaxBytes, "huge.obj");
        }

        [Test]
        public void Run_OutIsADanglingLink_SaysSo()
        {
            File.CreateSymbolicLink(m_Harness.PathOf("out"), m_Harness.PathOf("nowhere"));
            string cube = m_Harness.Write("cube.obj", ShatterHarness.CubeObj());
            ShatterOutcome run = m_Harness.Run("out", cube);
            Assert.That(run.ExitCode, Is.EqualTo(ShatterTool.ExitBadInput), run.ToString());
            Assert.That(run.Stderr, Does.Contain("symbolic link to nothing"));
            Assert.That(run.Stderr, Does.Not.Contain("is a file"));
            Assert.That(new FileInfo(m_Harness.PathOf("out")).LinkTarget, Is.EqualTo(m_Harness.PathOf("nowhere")), "the link is left as it was");
            Assert.That(m_Harness.EntriesExcept("cube.obj", "out"), Is.Empty, "nothing written");
        }
    }
}
