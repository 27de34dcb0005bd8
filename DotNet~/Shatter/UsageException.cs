// Bad input or a bad option value: reported as one line on stderr with exit code 2.
using System;

namespace RealtimeDestruction.Shatter
{
    /// <summary>
    /// Thrown for anything the user can fix: a missing, unreadable, empty or malformed input file, or an option
    /// value out of range. <see cref="ShatterTool.Run"/> prints its message as one line and returns
    /// <see cref="ShatterTool.ExitBadInput"/>; nothing is written to the output folder.
    /// </summary>
    public sealed class UsageException : Exception
    {
        public UsageException(string message) : base(message) { }

        public UsageException(string message, Exception inner) : base(message, inner) { }
    }
}
