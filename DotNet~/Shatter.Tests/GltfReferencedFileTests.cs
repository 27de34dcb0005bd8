// The files a .gltf refers to (external buffers and images) get INPUT's checks: a device, a FIFO, a folder or a file
// beyond the size limit is refused before it is opened or read, with exit 2, one line naming it, and nothing written.
using System;
using System.IO;
using System.Linq;
using System.Threading.Tasks;
using NUnit.Framework;

namespace RealtimeDestruction.Shatter.Tests
{
    [TestFixture]
    public class GltfReferencedFileTests
    {
        ShatterHarness m_Harness;

        [SetUp]
        public void SetUp() => m_Harness = new ShatterHarness();

        [TearDown]
        public void TearDown() => m_Harness.Dispose();

        // The input's files: the .gltf and the buffer and image beside it.
        string[] m_Inputs;

        // A textured box as a .gltf with its buffer and image beside it; returns the one whose name ends with ext.
        string SaveBox(string ext, out string gltf)
        {
            gltf = GltfScenes.Save(GltfScenes.TexturedBox(), m_Harness.PathOf("box.gltf"));
            m_Inputs = GltfScenes.Satellites(gltf).Select(Path.GetFileName).Append("box.gltf").ToArray();
            return GltfScenes.Satellites(gltf).First(f => f.EndsWith(ext, StringComparison.Ordinal));
        }

        // Runs on another thread so that a run blocked in open() fails the test instead of hanging it.
        ShatterOutcome RunBounded(params string[] args)
        {
            Task<ShatterOutcome> run = Task.Run(() => m_Harness.Run("out", args));
            Assert.That(run.Wait(TimeSpan.FromMinutes(2)), Is.True, "the run returns instead of blocking or reading on");
            return run.Result;
        }

        void AssertRefused(ShatterOutcome run, string gltf, string referenced, string reason)
        {
            Assert.That(run.ExitCode, Is.EqualTo(ShatterTool.ExitBadInput), run.ToString());
            string line = run.Stderr.TrimEnd('\n', '\r');
            Assert.That(line, Does.Not.Contain("\n"), "one line: " + run.Stderr);
            Assert.That(line, Does.Contain("box.gltf: the file it refers to, " + Path.GetFileName(referenced)));
            Assert.That(line, Does.Contain(reason));
            Assert.That(m_Harness.EntriesExcept(m_Inputs), Is.Empty, "nothing written");
        }

        [TestCase(".bin", "/dev/zero")]
        [TestCase(".png", "/dev/urandom")]
        public void Run_ReferencedFileIsALinkToADevice_IsRefusedWithoutReadingIt(string ext, string device)
        {
            PosixFiles.RequireUnix();
            string referenced = SaveBox(ext, out string gltf);
            File.Delete(referenced);
            File.CreateSymbolicLink(referenced, device);
            AssertRefused(RunBounded(gltf), gltf, referenced, "not a regular file");
        }

        [Test]
        public void Run_ReferencedBufferIsAFifo_IsRefusedWithoutOpeningIt()
        {
            PosixFiles.RequireUnix();
            string referenced = SaveBox(".bin", out string gltf);
            File.Delete(referenced);
            Assert.That(PosixFiles.MakeFifo(referenced), Is.EqualTo(0), "mkfifo");
            AssertRefused(RunBounded(gltf), gltf, referenced, "not a regular file");
        }

        [Test]
        public void Run_ReferencedImageIsAFolder_IsRefused()
        {
            string referenced = SaveBox(".png", out string gltf);
            File.Delete(referenced);
            Directory.CreateDirectory(referenced);
            AssertRefused(RunBounded(gltf), gltf, referenced, "is a folder");
        }

        // A sparse file: its size is above the limit without its bytes being written.
        [Test]
        public void Run_ReferencedBufferLargerThanTheLimit_IsRefusedBeforeReading()
        {
            string referenced = SaveBox(".bin", out string gltf);
            using (var stream = new FileStream(referenced, FileMode.Truncate))
                stream.SetLength(InputFile.MaxBytes + 1);
            AssertRefused(RunBounded(gltf), gltf, referenced, "more than the supported " + InputFile.MaxBytes);
        }

        [Test]
        public void Run_ReferencedFilesRegular_AreRead()
        {
            SaveBox(".bin", out string gltf);
            ShatterOutcome run = RunBounded(gltf, "-g", "1");
            Assert.That(run.ExitCode, Is.EqualTo(ShatterTool.ExitSuccess), run.ToString());
            Assert.That(run.FragmentFiles, Has.Length.EqualTo(2));
        }
    }
}
