// The output folder: written as a temporary sibling, then moved into place, replacing only an earlier shatter output.
using System;
using System.IO;
using System.Linq;

namespace RealtimeDestruction.Shatter
{
    /// <summary>
    /// All-or-nothing output. <see cref="Begin"/> creates a hidden temporary folder beside the target; the caller
    /// writes into <see cref="TemporaryPath"/>, then <see cref="Commit"/> moves it into place. Dispose without
    /// commit deletes it, so a failed run leaves no partial output. An existing target is replaced only when it is
    /// empty or an earlier output of shatter (it holds a summary.json saying so): an unrelated folder given to
    /// --out by mistake is never deleted.
    /// </summary>
    public sealed class OutputFolder : IDisposable
    {
        public readonly string TargetPath;
        public string TemporaryPath { get; private set; }

        OutputFolder(string target, string temporary)
        {
            TargetPath = target;
            TemporaryPath = temporary;
        }

        /// <summary>Throws <see cref="UsageException"/> when <paramref name="fullPath"/> cannot receive the output:
        /// a file, a file-system root, or a folder that is neither empty nor an earlier shatter output.</summary>
        public static void CheckTarget(string fullPath, string given)
        {
            if (File.Exists(fullPath))
                throw new UsageException("--out " + given + " is a file, not a folder");
            if (string.IsNullOrEmpty(Path.GetDirectoryName(fullPath)))
                throw new UsageException("--out cannot be a file-system root");
            if (Directory.Exists(fullPath) && Directory.EnumerateFileSystemEntries(fullPath).Any() && !IsShatterOutput(fullPath))
                throw new UsageException("--out " + given + " is a folder that shatter did not write (no summary.json of " +
                                         "its own); refusing to replace it: remove it or choose another folder");
        }

        /// <summary>Creates the temporary folder beside <paramref name="fullPath"/> (creating missing parents).</summary>
        public static OutputFolder Begin(string fullPath)
        {
            string parent = Path.GetDirectoryName(fullPath);
            Directory.CreateDirectory(parent);
            string temporary = Path.Combine(parent, "." + Path.GetFileName(fullPath) + ".tmp-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(temporary);
            return new OutputFolder(fullPath, temporary);
        }

        /// <summary>Moves the temporary folder to the target. An existing target is moved aside first and deleted
        /// only once the new one is in place; if the move fails it is put back.</summary>
        public void Commit()
        {
            CheckTarget(TargetPath, TargetPath); // it may have changed while the outputs were written
            if (!Directory.Exists(TargetPath))
            {
                Directory.Move(TemporaryPath, TargetPath);
            }
            else
            {
                string old = TemporaryPath + ".old";
                Directory.Move(TargetPath, old);
                try
                {
                    Directory.Move(TemporaryPath, TargetPath);
                }
                catch
                {
                    Directory.Move(old, TargetPath);
                    throw;
                }
                Directory.Delete(old, true);
            }
            TemporaryPath = null;
        }

        public void Dispose()
        {
            if (TemporaryPath != null && Directory.Exists(TemporaryPath))
                Directory.Delete(TemporaryPath, true);
            TemporaryPath = null;
        }

        static bool IsShatterOutput(string folder)
        {
            string summary = Path.Combine(folder, ShatterRun.SummaryFileName);
            try
            {
                return File.Exists(summary) && Summary.Read(summary)?.Tool == "shatter";
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is System.Text.Json.JsonException)
            {
                return false;
            }
        }
    }
}
