// The input file's checks before it is opened: a regular file (links resolved), of bounded size; and its bounded read.
using System;
using System.IO;
using System.Text;

namespace RealtimeDestruction.Shatter
{
    /// <summary>
    /// What shatter accepts as INPUT before opening it: a regular file, or a symbolic link (chain) to one, of 1 to
    /// <see cref="MaxBytes"/> bytes. A folder, a missing file, a dangling or looping link, and anything of size zero
    /// (an empty file, or a device, FIFO or socket, whose size the file system reports as zero) are refused with
    /// <see cref="UsageException"/> without being opened, so reading can neither block (a FIFO) nor run on without
    /// end (<c>/dev/zero</c>). <see cref="ReadText"/> never reads more than the size the check saw.
    /// </summary>
    public static class InputFile
    {
        /// <summary>Largest input accepted, in bytes (512 MiB): an OBJ or OFF is read whole as text.</summary>
        public const long MaxBytes = 512L * 1024 * 1024;

        /// <summary>Checks <paramref name="path"/> as above and returns its size in bytes.</summary>
        public static long Check(string path)
        {
            string shown = Escape.Text(path);
            string resolved = path;
            try
            {
                if (IsDanglingLink(path))
                    throw new UsageException("INPUT " + shown + " is a symbolic link to nothing (dangling or looping)");
                var info = new FileInfo(path);
                if (info.LinkTarget != null)
                    resolved = info.ResolveLinkTarget(true).FullName;
                if (Directory.Exists(resolved))
                    throw new UsageException("INPUT " + shown + " is a folder, not a mesh file");
                if (!File.Exists(resolved))
                    throw new UsageException("INPUT not found: " + shown);
                long length = new FileInfo(resolved).Length;
                if (length == 0)
                    throw new UsageException("INPUT " + shown + " is empty or not a regular file (a device, FIFO or " +
                                             "socket); shatter reads only regular files");
                if (length > MaxBytes)
                    throw new UsageException("INPUT " + shown + " has " + length + " bytes, more than the supported " +
                                             MaxBytes + " (512 MiB)");
                return length;
            }
            catch (UnauthorizedAccessException) { throw new UsageException("INPUT cannot be read (permission denied): " + shown); }
            catch (UsageException) { throw; }
            catch (IOException e) { throw new UsageException("INPUT cannot be read: " + shown + ": " + e.Message); }
        }

        /// <summary>
        /// Reads a file another file refers to (a glTF's external buffer or image, <paramref name="shown"/> as the
        /// reference names it) with the same checks as INPUT: a regular file (links resolved) of 1 to
        /// <see cref="MaxBytes"/> bytes, refused with a <see cref="UsageException"/> naming <paramref name="owner"/>
        /// and the reference before it is opened, and read no further than the size the check saw. A missing file is a
        /// <see cref="FileNotFoundException"/> carrying the reference.
        /// </summary>
        public static byte[] ReadReferenced(string path, string owner, string shown)
        {
            string what = Escape.Text(owner) + ": the file it refers to, " + Escape.Text(shown) + ",";
            string resolved = path;
            if (IsDanglingLink(path))
                throw new UsageException(what + " is a symbolic link to nothing (dangling or looping)");
            var info = new FileInfo(path);
            if (info.LinkTarget != null)
                resolved = info.ResolveLinkTarget(true).FullName;
            if (Directory.Exists(resolved))
                throw new UsageException(what + " is a folder");
            if (!File.Exists(resolved))
                throw new FileNotFoundException("missing", shown);
            long length = new FileInfo(resolved).Length;
            if (length == 0)
                throw new UsageException(what + " is empty or not a regular file (a device, FIFO or socket); shatter " +
                                         "reads only regular files");
            if (length > MaxBytes)
                throw new UsageException(what + " has " + length + " bytes, more than the supported " + MaxBytes + " (512 MiB)");
            return ReadBytes(resolved, length);
        }

        /// <summary>True when <paramref name="path"/> is a symbolic link whose chain ends nowhere or loops
        /// (<see cref="File.Exists"/> is true for such a link itself).</summary>
        public static bool IsDanglingLink(string path)
        {
            var info = new FileInfo(path);
            if (info.LinkTarget == null)
                return false;
            try
            {
                FileSystemInfo target = info.ResolveLinkTarget(true);
                if (target == null)
                    return true;
                if (target.LinkTarget != null)
                    return true; // the chain is longer than the system follows
                return !File.Exists(target.FullName) && !Directory.Exists(target.FullName);
            }
            catch (IOException)
            {
                return true; // a loop
            }
        }

        /// <summary>Checks <paramref name="path"/> (<see cref="Check"/>) and reads it as text (UTF-8 unless a byte
        /// order mark says otherwise), at most the size the check saw.</summary>
        public static string ReadText(string path)
        {
            long length = Check(path);
            byte[] bytes = ReadBytes(path, length);
            using (var reader = new StreamReader(new MemoryStream(bytes), Encoding.UTF8, true))
                return reader.ReadToEnd();
        }

        // At most length bytes of the file (fewer when it shrank since it was checked).
        static byte[] ReadBytes(string path, long length)
        {
            var bytes = new byte[length];
            int read = 0;
            using (var stream = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.Read))
            {
                while (read < bytes.Length)
                {
                    int n = stream.Read(bytes, read, bytes.Length - read);
                    if (n == 0)
                        break;
                    read += n;
                }
            }
            if (read < bytes.Length)
                Array.Resize(ref bytes, read);
            return bytes;
        }
    }
}
