// Which items of the package need a Unity .meta file, what a fresh one contains, and a check of the ones present.
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.RegularExpressions;

namespace RealtimeDestruction.PackageTool
{
    /// <summary>What is wrong with one .meta file or with the lack of one.</summary>
    public enum MetaProblemKind
    {
        /// <summary>A file or folder Unity imports has no .meta next to it.</summary>
        Missing,
        /// <summary>A .meta whose file or folder does not exist.</summary>
        Orphan,
        /// <summary>A .meta for an item Unity never imports (hidden, a trailing '~', bin/obj, outside the package).</summary>
        NotImported,
        /// <summary>Two .meta files carry the same GUID.</summary>
        DuplicateGuid,
        /// <summary>A .meta without a "fileFormatVersion: 2" line or a 32-digit lowercase hex GUID.</summary>
        Malformed,
        /// <summary>A .meta whose importer does not match its item (a folder without folderAsset, a script without MonoImporter...).</summary>
        WrongImporter,
    }

    /// <summary>One finding of <see cref="UnityMetaFiles.Check"/>. Paths are relative to the package root, with '/'.</summary>
    public sealed class MetaProblem
    {
        public MetaProblem(MetaProblemKind kind, string path, string detail)
        {
            Kind = kind;
            Path = path;
            Detail = detail;
        }

        public MetaProblemKind Kind { get; }
        public string Path { get; }
        public string Detail { get; }

        public override string ToString()
        {
            return Kind + ": " + Path + (Detail.Length > 0 ? " (" + Detail + ")" : "");
        }
    }

    /// <summary>
    /// The .meta rules of a UPM package whose root is also a Unity project root (see UNITY.md 1.4 and 2.3):
    /// <list type="bullet">
    /// <item>Unity imports, and so needs a .meta for, every file and folder under <see cref="PackageFolders"/>, the
    /// <see cref="PackageRootFiles"/> that exist, and everything inside <c>Assets/</c> (but never <c>Assets</c> itself).</item>
    /// <item>It never imports hidden items: names starting with '.', ending with '~', named "cvs", ending with ".tmp";
    /// and the .NET build's <c>bin/</c> and <c>obj/</c> folders must not get one either.</item>
    /// <item>Every GUID is 32 lowercase hex digits and unique.</item>
    /// </list>
    /// Not thread-safe with respect to the file system: run one writer at a time.
    /// </summary>
    public static class UnityMetaFiles
    {
        /// <summary>Top-level folders that make up the package.</summary>
        public static readonly string[] PackageFolders = { "Runtime", "Editor", "Tests" };

        /// <summary>Top-level files of the package that Unity imports when they exist.</summary>
        public static readonly string[] PackageRootFiles =
        {
            "package.json", "README.md", "CHANGELOG.md", "LICENSE.md", "Third Party Notices.md",
        };

        /// <summary>The host project's asset folder: its contents need metas, the folder itself must not have one.</summary>
        public const string AssetsFolder = "Assets";

        static readonly Regex s_GuidLine = new Regex(@"^guid: ([0-9a-f]{32})\s*$", RegexOptions.Multiline);
        static readonly Regex s_AnyGuidLine = new Regex(@"^guid:(.*)$", RegexOptions.Multiline);

        static readonly HashSet<string> s_TextExtensions = new HashSet<string>(StringComparer.OrdinalIgnoreCase)
        {
            ".txt", ".md", ".json", ".xml", ".html", ".htm", ".bytes", ".csv", ".yaml", ".fnt",
        };

        static readonly HashSet<string> s_TextureExtensions = new HashSet<string>(StringComparer.OrdinalIgnoreCase)
        {
            ".png", ".jpg", ".jpeg", ".tga", ".psd", ".tif", ".tiff", ".exr", ".hdr", ".bmp", ".gif",
        };

        /// <summary>True for a file or folder name Unity skips on import, or a .NET build folder.</summary>
        public static bool IsHiddenName(string name, bool isFolder)
        {
            if (name.Length == 0) return true;
            if (name[0] == '.' || name[name.Length - 1] == '~') return true;
            if (string.Equals(name, "cvs", StringComparison.OrdinalIgnoreCase)) return true;
            if (name.EndsWith(".tmp", StringComparison.OrdinalIgnoreCase)) return true;
            if (isFolder && (name == "bin" || name == "obj")) return true;
            return false;
        }

        /// <summary>A new GUID as Unity writes it: 32 lowercase hex digits.</summary>
        public static string NewGuid()
        {
            return Guid.NewGuid().ToString("N");
        }

        /// <summary>
        /// Every item under <paramref name="root"/> that needs a .meta, as a relative '/' path, sorted ordinally.
        /// Symbolic links to folders are listed but not followed.
        /// </summary>
        public static List<string> EnumerateImportedItems(string root)
        {
            var items = new List<string>();
            foreach (string file in PackageRootFiles)
            {
                if (File.Exists(Path.Combine(root, file))) items.Add(file);
            }
            foreach (string folder in PackageFolders)
            {
                string full = Path.Combine(root, folder);
                if (!Directory.Exists(full)) continue;
                items.Add(folder);
                CollectChildren(full, folder, items);
            }
            string assets = Path.Combine(root, AssetsFolder);
            if (Directory.Exists(assets)) CollectChildren(assets, AssetsFolder, items);
            items.Sort(StringComparer.Ordinal);
            return items;
        }

        static void CollectChildren(string fullDir, string relDir, List<string> items)
        {
            foreach (string entry in Directory.EnumerateFileSystemEntries(fullDir).OrderBy(p => p, StringComparer.Ordinal))
            {
                string name = Path.GetFileName(entry);
                bool isFolder = Directory.Exists(entry);
                if (!isFolder && name.EndsWith(".meta", StringComparison.Ordinal)) continue;
                if (IsHiddenName(name, isFolder)) continue;
                string rel = relDir + "/" + name;
                items.Add(rel);
                if (isFolder && !IsSymbolicLink(entry)) CollectChildren(entry, rel, items);
            }
        }

        static bool IsSymbolicLink(string path)
        {
            return (File.GetAttributes(path) & FileAttributes.ReparsePoint) != 0;
        }

        /// <summary>
        /// The importer block Unity writes for a new item of this kind (UNITY.md 2.3), without the header lines.
        /// Folders: DefaultImporter with folderAsset; .cs MonoImporter; .asmdef/.asmref their importers; text
        /// assets TextScriptImporter; images a minimal TextureImporter (Unity fills in the defaults on import);
        /// .asset/.mat NativeFormatImporter; .prefab PrefabImporter; .uss/.uxml ScriptedImporter; anything else
        /// DefaultImporter.
        /// </summary>
        public static string ImporterBlock(string name, bool isFolder)
        {
            const string tail = "  userData: \n  assetBundleName: \n  assetBundleVariant: \n";
            if (isFolder) return "folderAsset: yes\nDefaultImporter:\n  externalObjects: {}\n" + tail;
            string ext = Path.GetExtension(name).ToLowerInvariant();
            switch (ext)
            {
                case ".cs":
                    return "MonoImporter:\n  externalObjects: {}\n  serializedVersion: 2\n  defaultReferences: []\n" +
                           "  executionOrder: 0\n  icon: {instanceID: 0}\n" + tail;
                case ".asmdef":
                    return "AssemblyDefinitionImporter:\n  externalObjects: {}\n" + tail;
                case ".asmref":
                    return "AssemblyDefinitionReferenceImporter:\n  externalObjects: {}\n" + tail;
                case ".asset":
                    return "NativeFormatImporter:\n  externalObjects: {}\n  mainObjectFileID: 11400000\n" + tail;
                case ".mat":
                    return "NativeFormatImporter:\n  externalObjects: {}\n  mainObjectFileID: 2100000\n" + tail;
                case ".prefab":
                    return "PrefabImporter:\n  externalObjects: {}\n" + tail;
                case ".uss":
                    return "ScriptedImporter:\n  internalIDToNameTable: []\n  externalObjects: {}\n  serializedVersion: 2\n" +
                           tail + "  script: {fileID: 12385, guid: 0000000000000000e000000000000000, type: 0}\n" +
                           "  disableValidation: 0\n";
                case ".uxml":
                    return "ScriptedImporter:\n  internalIDToNameTable: []\n  externalObjects: {}\n  serializedVersion: 2\n" +
                           tail + "  script: {fileID: 13804, guid: 0000000000000000e000000000000000, type: 0}\n";
            }
            if (s_TextExtensions.Contains(ext)) return "TextScriptImporter:\n  externalObjects: {}\n" + tail;
            if (s_TextureExtensions.Contains(ext)) return "TextureImporter:\n  externalObjects: {}\n" + tail;
            return "DefaultImporter:\n  externalObjects: {}\n" + tail;
        }

        /// <summary>The full text of a new .meta for an item, with the given GUID.</summary>
        public static string CreateMetaText(string guid, string name, bool isFolder)
        {
            return "fileFormatVersion: 2\nguid: " + guid + "\n" + ImporterBlock(name, isFolder);
        }

        /// <summary>
        /// Writes a .meta with a fresh GUID for every imported item that lacks one. Existing metas are never touched.
        /// Returns the relative paths of the metas written.
        /// </summary>
        public static List<string> WriteMissing(string root)
        {
            var written = new List<string>();
            var used = new HashSet<string>(ReadAllGuids(root).Select(g => g.Value), StringComparer.Ordinal);
            foreach (string item in EnumerateImportedItems(root))
            {
                string full = Path.Combine(root, item);
                string meta = full + ".meta";
                if (File.Exists(meta)) continue;
                string guid;
                do { guid = NewGuid(); } while (!used.Add(guid));
                bool isFolder = Directory.Exists(full);
                File.WriteAllText(meta, CreateMetaText(guid, Path.GetFileName(item), isFolder), new UTF8Encoding(false));
                written.Add(item + ".meta");
            }
            return written;
        }

        /// <summary>The GUID of every readable .meta under the scanned areas, keyed by relative meta path.</summary>
        static List<KeyValuePair<string, string>> ReadAllGuids(string root)
        {
            var result = new List<KeyValuePair<string, string>>();
            foreach (string meta in EnumerateMetaFiles(root))
            {
                Match m = s_GuidLine.Match(File.ReadAllText(Path.Combine(root, meta)));
                if (m.Success) result.Add(new KeyValuePair<string, string>(meta, m.Groups[1].Value));
            }
            return result;
        }

        /// <summary>
        /// Every .meta file in the places this tool manages: the package root and <c>Assets/</c> at the top level,
        /// and anything below the package folders and <c>Assets/</c> (hidden folders included, so that a stray meta
        /// inside one is reported). bin/obj folders and symbolic links to folders are not entered.
        /// </summary>
        public static List<string> EnumerateMetaFiles(string root)
        {
            var metas = new List<string>();
            foreach (string file in Directory.EnumerateFiles(root, "*.meta"))
            {
                metas.Add(Path.GetFileName(file));
            }
            foreach (string folder in PackageFolders.Concat(new[] { AssetsFolder }))
            {
                string full = Path.Combine(root, folder);
                if (Directory.Exists(full)) CollectMetas(full, folder, metas);
            }
            metas.Sort(StringComparer.Ordinal);
            return metas;
        }

        static void CollectMetas(string fullDir, string relDir, List<string> metas)
        {
            foreach (string file in Directory.EnumerateFiles(fullDir, "*.meta"))
            {
                metas.Add(relDir + "/" + Path.GetFileName(file));
            }
            foreach (string dir in Directory.EnumerateDirectories(fullDir))
            {
                string name = Path.GetFileName(dir);
                if (name == "bin" || name == "obj" || IsSymbolicLink(dir)) continue;
                CollectMetas(dir, relDir + "/" + name, metas);
            }
        }

        /// <summary>
        /// Reports every missing, orphan, misplaced, malformed, duplicate or mismatched .meta under <paramref name="root"/>.
        /// An empty list means Unity will import the package with stable GUIDs.
        /// </summary>
        public static List<MetaProblem> Check(string root)
        {
            var problems = new List<MetaProblem>();
            var imported = new HashSet<string>(EnumerateImportedItems(root), StringComparer.Ordinal);

            foreach (string item in imported)
            {
                if (!File.Exists(Path.Combine(root, item) + ".meta"))
                {
                    problems.Add(new MetaProblem(MetaProblemKind.Missing, item + ".meta", "no .meta for " + item));
                }
            }

            var byGuid = new Dictionary<string, List<string>>(StringComparer.Ordinal);
            foreach (string meta in EnumerateMetaFiles(root))
            {
                string target = meta.Substring(0, meta.Length - ".meta".Length);
                string fullTarget = Path.Combine(root, target);
                bool exists = File.Exists(fullTarget) || Directory.Exists(fullTarget);
                if (!imported.Contains(target))
                {
                    if (exists)
                    {
                        problems.Add(new MetaProblem(MetaProblemKind.NotImported, meta,
                            target + " is not imported by Unity, so it must not have a .meta"));
                    }
                    else
                    {
                        problems.Add(new MetaProblem(MetaProblemKind.Orphan, meta, target + " does not exist"));
                    }
                    continue;
                }

                string text = File.ReadAllText(Path.Combine(root, meta));
                Match m = s_GuidLine.Match(text);
                if (!text.StartsWith("fileFormatVersion: 2\n", StringComparison.Ordinal) &&
                    !text.StartsWith("fileFormatVersion: 2\r\n", StringComparison.Ordinal))
                {
                    problems.Add(new MetaProblem(MetaProblemKind.Malformed, meta, "first line is not 'fileFormatVersion: 2'"));
                    continue;
                }
                if (!m.Success)
                {
                    Match any = s_AnyGuidLine.Match(text);
                    problems.Add(new MetaProblem(MetaProblemKind.Malformed, meta,
                        any.Success ? "guid '" + any.Groups[1].Value.Trim() + "' is not 32 lowercase hex digits" : "no guid line"));
                    continue;
                }
                string guid = m.Groups[1].Value;
                if (!byGuid.TryGetValue(guid, out List<string> owners))
                {
                    owners = new List<string>();
                    byGuid.Add(guid, owners);
                }
                owners.Add(meta);

                string importerProblem = ImporterMismatch(text, Path.GetFileName(target), Directory.Exists(fullTarget));
                if (importerProblem != null)
                {
                    problems.Add(new MetaProblem(MetaProblemKind.WrongImporter, meta, importerProblem));
                }
            }

            foreach (KeyValuePair<string, List<string>> pair in byGuid.OrderBy(p => p.Key, StringComparer.Ordinal))
            {
                if (pair.Value.Count < 2) continue;
                foreach (string meta in pair.Value)
                {
                    problems.Add(new MetaProblem(MetaProblemKind.DuplicateGuid, meta,
                        "guid " + pair.Key + " is shared by " + string.Join(", ", pair.Value)));
                }
            }
            return problems;
        }

        /// <summary>
        /// Null when the importer in <paramref name="metaText"/> fits the item; otherwise what is wrong.
        /// Only the kinds whose importer is certain are checked (folders, scripts, assembly definitions, text assets);
        /// other items may legitimately carry other importers.
        /// </summary>
        public static string ImporterMismatch(string metaText, string name, bool isFolder)
        {
            bool folderFlag = Regex.IsMatch(metaText, @"^folderAsset: yes\s*$", RegexOptions.Multiline);
            if (isFolder)
            {
                return folderFlag ? null : "a folder's .meta needs 'folderAsset: yes'";
            }
            if (folderFlag) return "'folderAsset: yes' on a file";
            string ext = Path.GetExtension(name).ToLowerInvariant();
            string expected = null;
            if (ext == ".cs") expected = "MonoImporter";
            else if (ext == ".asmdef") expected = "AssemblyDefinitionImporter";
            else if (ext == ".asmref") expected = "AssemblyDefinitionReferenceImporter";
            else if (s_TextExtensions.Contains(ext)) expected = "TextScriptImporter";
            if (expected == null) return null;
            return Regex.IsMatch(metaText, "^" + expected + ":\\s*$", RegexOptions.Multiline)
                ? null
                : "expected " + expected + " for a " + ext + " file";
        }

        /// <summary>The nearest folder at or above <paramref name="start"/> that holds a package.json, or null.</summary>
        public static string FindPackageRoot(string start)
        {
            var dir = new DirectoryInfo(start);
            while (dir != null)
            {
                if (File.Exists(Path.Combine(dir.FullName, "package.json"))) return dir.FullName;
                dir = dir.Parent;
            }
            return null;
        }
    }
}
