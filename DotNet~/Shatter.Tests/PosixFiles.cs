// Special files for the tests of what shatter refuses to read: FIFOs made through libc, and the skip on Windows.
using System;
using System.Runtime.InteropServices;
using NUnit.Framework;

namespace RealtimeDestruction.Shatter.Tests
{
    static class PosixFiles
    {
        [DllImport("libc", SetLastError = true)]
        static extern int mkfifo(string path, uint mode);

        /// <summary>Ignores the calling test where devices and FIFOs do not exist.</summary>
        public static void RequireUnix()
        {
            if (RuntimeInformation.IsOSPlatform(OSPlatform.Windows))
                Assert.Ignore("devices and FIFOs are POSIX files");
        }

        /// <summary>Makes a FIFO at <paramref name="path"/> (mode 644); 0 on success, as mkfifo(3).</summary>
        public static int MakeFifo(string path) => mkfifo(path, Convert.ToUInt32("644", 8));
    }
}
