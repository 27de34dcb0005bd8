// Finds and loads the shared real test meshes (../shared/meshes), or ignores the test when they are absent.
using System;
using System.Collections.Generic;
using System.IO;
using System.Runtime.CompilerServices;
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;

namespace RealtimeDestruction.Tests.Core.Fixtures
{
    /// <summary>
    /// The real meshes of <c>../shared/meshes</c> (spot.obj, stanford-bunny.obj, ...; see that folder's README),
    /// which are not part of the package. The folder is, in order: the one named by the environment variable
    /// <see cref="EnvironmentVariable"/>; else <c>shared/meshes</c> beside the package root, the package root being
    /// the first folder holding a package.json above this source file, the test assembly, the NUnit test directory
    /// or the current directory. When it is absent, <see cref="PathOf"/> and <see cref="Load"/> end the calling test
    /// with <see cref="Assert.Ignore(string)"/> and the reason. File texts are read once and cached (thread-safe).
    /// </summary>
    public static class TestMeshes
    {
        /// <summary>Environment variable that, when set, names the folder of the meshes.</summary>
        public const string EnvironmentVariable = "REALTIME_DESTRUCTION_MESHES";

        static readonly object s_Lock = new object();
        static readonly Dictionary<string, string> s_Texts = new Dictionary<string, string>(StringComparer.Ordinal);
        static string s_Directory;
        static string s_Reason;
        static bool s_Searched;

        /// <summary>The meshes' folder, or null (with <paramref name="reason"/> saying why) when it cannot be found.</summary>
        public static string FindDirectory(out string reason)
        {
            lock (s_Lock)
            {
                if (!s_Searched)
                {
                    s_Directory = Search(out s_Reason);
                    s_Searched = true;
                }
                reason = s_Reason;
                return s_Directory;
            }
        }

        /// <summary>The full path of mesh <paramref name="name"/> (e.g. "spot.obj"); ignores the test when the folder
        /// or the file is missing.</summary>
        public static string PathOf(string name)
        {
            string directory = FindDirectory(out string reason);
            if (directory == null)
                Assert.Ignore("Real test meshes unavailable: " + reason);
            string path = Path.Combine(directory, name);
            if (!File.Exists(path))
                Assert.Ignore("Real test mesh " + name + " is not in " + directory);
            return path;
        }

        /// <summary>The text of mesh <paramref name="name"/>, read once and cached; ignores the test when missing.</summary>
        public static string ReadText(string name)
        {
            string path = PathOf(name);
            lock (s_Lock)
            {
                if (!s_Texts.TryGetValue(path, out string text))
                {
                    text = File.ReadAllText(path);
                    s_Texts.Add(path, text);
                }
                return text;
            }
        }

        /// <summary>
        /// Parses mesh <paramref name="name"/> (.obj with <see cref="ObjReader"/>, .off with <see cref="OffReader"/>)
        /// into buffers from <paramref name="allocator"/>, which the caller disposes; ignores the test when missing.
        /// </summary>
        public static MeshBuffers Load(string name, AllocatorManager.AllocatorHandle allocator)
        {
            string text = ReadText(name);
            if (name.EndsWith(".off", StringComparison.OrdinalIgnoreCase))
                return OffReader.Parse(text, allocator, name);
            return ObjReader.Parse(text, allocator, name);
        }

        static string Search(out string reason)
        {
            string fromEnvironment = Environment.GetEnvironmentVariable(EnvironmentVariable);
            if (!string.IsNullOrEmpty(fromEnvironment))
            {
                if (Directory.Exists(fromEnvironment))
                {
                    reason = null;
                    return Path.GetFullPath(fromEnvironment);
                }
                reason = EnvironmentVariable + " is set to '" + fromEnvironment + "', which is not a folder";
                return null;
            }

            var starts = new List<string>();
            AddStart(starts, SourceDirectory());
            AddStart(starts, SafeAssemblyDirectory());
            AddStart(starts, SafeTestDirectory());
            AddStart(starts, Directory.GetCurrentDirectory());
            foreach (string start in starts)
            {
                // Keep walking past a package.json whose sibling has no meshes: an embedded copy of the package
                // (Packages/<name>/) sits below the repository root that has them.
                for (string dir = start; dir != null; dir = Path.GetDirectoryName(dir))
                {
                    if (!File.Exists(Path.Combine(dir, "package.json")))
                        continue;
                    string parent = Path.GetDirectoryName(dir);
                    if (parent == null)
                        continue;
                    string candidate = Path.Combine(parent, "shared", "meshes");
                    if (Directory.Exists(candidate))
                    {
                        reason = null;
                        return candidate;
                    }
                }
            }
            reason = "no shared/meshes folder beside a package root above " + string.Join(", ", starts) +
                     ", and " + EnvironmentVariable + " is not set";
            return null;
        }

        static void AddStart(List<string> starts, string directory)
        {
            if (string.IsNullOrEmpty(directory))
                return;
            try
            {
                directory = Path.GetFullPath(directory);
            }
            catch (Exception)
            {
                return;
            }
            if (Directory.Exists(directory) && !starts.Contains(directory))
                starts.Add(directory);
        }

        // The folder of this source file when it was compiled: inside the package on a developer's machine.
        static string SourceDirectory([CallerFilePath] string path = "")
        {
            return string.IsNullOrEmpty(path) ? null : Path.GetDirectoryName(path);
        }

        static string SafeAssemblyDirectory()
        {
            try
            {
                string location = typeof(TestMeshes).Assembly.Location;
                return string.IsNullOrEmpty(location) ? null : Path.GetDirectoryName(location);
            }
            catch (Exception)
            {
                return null;
            }
        }

        static string SafeTestDirectory()
        {
            try
            {
                return TestContext.CurrentContext.TestDirectory;
            }
            catch (Exception)
            {
                return null;
            }
        }
    }
}
