// Where the repository is, which source files belong to which layer, and a throw-away folder for negative tests.
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using RealtimeDestruction.PackageTool;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    /// <summary>A source file: its path relative to the package root ('/' separators) and its text.</summary>
    public sealed class SourceFile
    {
        public SourceFile(string path, string text)
        {
            Path = path;
            Text = text;
        }

        public string Path { get; }
        public string Text { get; }
    }

    /// <summary>The repository the tests run from, located by walking up from the test assembly to package.json.</summary>
    public static class RepositoryLayout
    {
        static string s_Root;

        /// <summary>The package (and repository) root. Fails the calling test if it cannot be found.</summary>
        public static string Root
        {
            get
            {
                if (s_Root != null) return s_Root;
                string found = UnityMetaFiles.FindPackageRoot(TestContext.CurrentContext.TestDirectory);
                Assert.That(found, Is.Not.Null, "no package.json above " + TestContext.CurrentContext.TestDirectory);
                s_Root = found;
                return found;
            }
        }

        /// <summary>
        /// Every .cs file under <paramref name="relativeFolder"/> of <paramref name="root"/> that Unity would import
        /// (hidden folders, '~' folders and bin/obj skipped), sorted by path.
        /// </summary>
        public static List<SourceFile> SourceFiles(string root, string relativeFolder)
        {
            var result = new List<SourceFile>();
            string full = System.IO.Path.Combine(root, relativeFolder);
            if (!Directory.Exists(full)) return result;
            Collect(root, full, result);
            result.Sort((a, b) => string.CompareOrdinal(a.Path, b.Path));
            return result;
        }

        /// <summary>The .cs files of all package folders Unity compiles: Runtime, Editor and Tests.</summary>
        public static List<SourceFile> PackageSources(string root)
        {
            return UnityMetaFiles.PackageFolders.SelectMany(f => SourceFiles(root, f)).ToList();
        }

        static void Collect(string root, string dir, List<SourceFile> result)
        {
            foreach (string file in Directory.EnumerateFiles(dir, "*.cs"))
            {
                if (UnityMetaFiles.IsHiddenName(System.IO.Path.GetFileName(file), false)) continue;
                result.Add(new SourceFile(Relative(root, file), File.ReadAllText(file)));
            }
            foreach (string sub in Directory.EnumerateDirectories(dir))
            {
                if (UnityMetaFiles.IsHiddenName(System.IO.Path.GetFileName(sub), true)) continue;
                Collect(root, sub, result);
            }
        }

        /// <summary><paramref name="fullPath"/> relative to <paramref name="root"/>, with '/' separators.</summary>
        public static string Relative(string root, string fullPath)
        {
            return System.IO.Path.GetRelativePath(root, fullPath).Replace('\\', '/');
        }
    }

    /// <summary>A fresh folder under the system temp directory, deleted on dispose. For negative tests.</summary>
    public sealed class TempDirectory : IDisposable
    {
        public TempDirectory()
        {
            Path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "rd-conventions-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(Path);
        }

        public string Path { get; }

        /// <summary>Writes <paramref name="text"/> to <paramref name="relativePath"/>, creating folders; returns the full path.</summary>
        public string Write(string relativePath, string text)
        {
            string full = System.IO.Path.Combine(Path, relativePath);
            Directory.CreateDirectory(System.IO.Path.GetDirectoryName(full));
            File.WriteAllText(full, text);
            return full;
        }

        /// <summary>Creates the folder <paramref name="relativePath"/>; returns the full path.</summary>
        public string Folder(string relativePath)
        {
            string full = System.IO.Path.Combine(Path, relativePath);
            Directory.CreateDirectory(full);
            return full;
        }

        public void Dispose()
        {
            if (Directory.Exists(Path)) Directory.Delete(Path, true);
        }
    }
}
