// Mirrors: UnityCsReference 2022.3 Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs
// (CreateAsset, CopyAsset, RenameAsset, DeleteAsset, GenerateUniqueAssetPath, GetAssetPath(Object),
// LoadAssetAtPath(string, Type), LoadAssetAtPath<T>, GUIDToAssetPath(string), AssetPathToGUID(string), CreateFolder,
// IsValidFolder, SaveAssets).
// Written for the .NET stand-in: an in-memory table of path -> (object, GUID); no files are written. Paths are
// project-relative with '/' ("Assets/Glass.asset"); an asset's name is its file name without extension.
// CopyAsset makes a new object of the same type with the same serialized field values (fields declared below
// UnityEngine.Object). CreateAsset replaces an asset already at the path, as Unity does. Error messages are the
// stand-in's own wording.
using System;
using System.Collections.Generic;
using System.Reflection;
using UnityEngine;

namespace UnityEditor
{
    public sealed partial class AssetDatabase
    {
        sealed class Entry
        {
            public UnityEngine.Object Asset;
            public string Guid;
        }

        static readonly Dictionary<string, Entry> s_Assets = new Dictionary<string, Entry>(StringComparer.OrdinalIgnoreCase);

        static readonly HashSet<string> s_Folders = new HashSet<string>(StringComparer.OrdinalIgnoreCase) { "Assets" };

        /// <summary>Forgets every asset and folder (stand-in helper for tests).</summary>
        internal static void ResetForTests()
        {
            s_Assets.Clear();
            s_Folders.Clear();
            s_Folders.Add("Assets");
        }

        /// <summary>Makes folder <paramref name="newFolderName"/> in <paramref name="parentFolder"/> and returns its
        /// GUID; "" when the parent is not a folder or the name is empty. (Unity numbers a name that is taken; the
        /// stand-in returns "" instead.)</summary>
        public static string CreateFolder(string parentFolder, string newFolderName)
        {
            if (!IsValidFolder(parentFolder) || string.IsNullOrEmpty(newFolderName) || newFolderName.IndexOf('/') >= 0)
                return "";
            string path = parentFolder + "/" + newFolderName;
            if (!s_Folders.Add(path))
                return "";
            return System.Guid.NewGuid().ToString("N");
        }

        public static void CreateAsset(UnityEngine.Object asset, string path)
        {
            if (asset == null)
                throw new ArgumentNullException(nameof(asset));
            if (!IsAssetPath(path))
                throw new UnityException("Couldn't create asset file: '" + path + "' is not under Assets/ or has no extension");
            // As in Unity, an asset already at the path is deleted first.
            if (s_Assets.ContainsKey(path))
                DeleteAsset(path);
            asset.name = FileName(path);
            s_Assets[path] = new Entry { Asset = asset, Guid = System.Guid.NewGuid().ToString("N") };
        }

        public static bool CopyAsset(string path, string newPath)
        {
            if (!s_Assets.TryGetValue(path ?? "", out Entry source) || !IsAssetPath(newPath) || s_Assets.ContainsKey(newPath))
                return false;
            UnityEngine.Object copy = Clone(source.Asset);
            copy.name = FileName(newPath);
            s_Assets[newPath] = new Entry { Asset = copy, Guid = System.Guid.NewGuid().ToString("N") };
            return true;
        }

        public static string RenameAsset(string pathName, string newName)
        {
            if (!s_Assets.TryGetValue(pathName ?? "", out Entry entry))
                return "Asset '" + pathName + "' does not exist";
            if (string.IsNullOrEmpty(newName) || newName.IndexOfAny(new[] { '/', '\\', ':', '*', '?', '"', '<', '>', '|' }) >= 0)
                return "Invalid file name '" + newName + "'";
            string newPath = Folder(pathName) + "/" + newName + Extension(pathName);
            if (string.Equals(newPath, pathName, StringComparison.Ordinal))
                return "";
            if (s_Assets.ContainsKey(newPath) && !string.Equals(newPath, pathName, StringComparison.OrdinalIgnoreCase))
                return "Trying to rename asset to '" + newPath + "', but an asset already exists there";
            s_Assets.Remove(pathName);
            s_Assets[newPath] = entry;
            entry.Asset.name = newName;
            return "";
        }

        public static bool DeleteAsset(string path)
        {
            if (path != null && path != "Assets" && s_Folders.Remove(path))
            {
                // A folder goes with everything in it.
                s_Folders.RemoveWhere(f => f.StartsWith(path + "/", StringComparison.OrdinalIgnoreCase));
                var inside = new List<string>();
                foreach (string assetPath in s_Assets.Keys)
                    if (assetPath.StartsWith(path + "/", StringComparison.OrdinalIgnoreCase))
                        inside.Add(assetPath);
                foreach (string assetPath in inside)
                    DeleteAsset(assetPath);
                return true;
            }
            if (!s_Assets.TryGetValue(path ?? "", out Entry entry))
                return false;
            s_Assets.Remove(path);
            UnityEngine.Object.DestroyImmediate(entry.Asset);
            return true;
        }

        public static string GenerateUniqueAssetPath(string path)
        {
            if (!IsAssetPath(path))
                return "";
            if (!s_Assets.ContainsKey(path))
                return path;
            string stem = Folder(path) + "/" + FileName(path);
            for (int n = 1; ; n++)
            {
                string candidate = stem + " " + n + Extension(path);
                if (!s_Assets.ContainsKey(candidate))
                    return candidate;
            }
        }

        public static string GetAssetPath(UnityEngine.Object assetObject)
        {
            if (assetObject == null)
                return "";
            foreach (KeyValuePair<string, Entry> pair in s_Assets)
                if (ReferenceEquals(pair.Value.Asset, assetObject))
                    return pair.Key;
            return "";
        }

        public static UnityEngine.Object LoadAssetAtPath(string assetPath, Type type)
        {
            if (assetPath != null && s_Assets.TryGetValue(assetPath, out Entry entry) && entry.Asset != null &&
                (type == null || type.IsInstanceOfType(entry.Asset)))
                return entry.Asset;
            return null;
        }

        public static T LoadAssetAtPath<T>(string assetPath) where T : UnityEngine.Object =>
            (T)LoadAssetAtPath(assetPath, typeof(T));

        public static string GUIDToAssetPath(string guid)
        {
            foreach (KeyValuePair<string, Entry> pair in s_Assets)
                if (pair.Value.Guid == guid)
                    return pair.Key;
            return "";
        }

        public static string AssetPathToGUID(string path) =>
            path != null && s_Assets.TryGetValue(path, out Entry entry) ? entry.Guid : "";

        /// <summary>Stand-in: "Assets", the folders made by CreateFolder, and every folder that holds an asset.</summary>
        public static bool IsValidFolder(string path)
        {
            if (string.IsNullOrEmpty(path) || path.EndsWith("/", StringComparison.Ordinal))
                return false;
            if (s_Folders.Contains(path))
                return true;
            foreach (string assetPath in s_Assets.Keys)
                if (assetPath.StartsWith(path + "/", StringComparison.OrdinalIgnoreCase))
                    return true;
            return false;
        }

        public static void SaveAssets() {}

        internal static IEnumerable<KeyValuePair<string, string>> AllPathsAndGuids()
        {
            foreach (KeyValuePair<string, Entry> pair in s_Assets)
                yield return new KeyValuePair<string, string>(pair.Key, pair.Value.Guid);
        }

        internal static UnityEngine.Object AssetAt(string path) => s_Assets.TryGetValue(path, out Entry e) ? e.Asset : null;

        static bool IsAssetPath(string path) =>
            path != null && path.StartsWith("Assets/", StringComparison.Ordinal) && Extension(path).Length > 1 &&
            FileName(path).Length > 0;

        static string Folder(string path) => path.Substring(0, Math.Max(0, path.LastIndexOf('/')));

        static string Extension(string path)
        {
            int slash = path.LastIndexOf('/');
            int dot = path.LastIndexOf('.');
            return dot > slash ? path.Substring(dot) : "";
        }

        static string FileName(string path)
        {
            int slash = path.LastIndexOf('/');
            string file = path.Substring(slash + 1);
            int dot = file.LastIndexOf('.');
            return dot >= 0 ? file.Substring(0, dot) : file;
        }

        static UnityEngine.Object Clone(UnityEngine.Object source)
        {
            Type type = source.GetType();
            var copy = (UnityEngine.Object)Activator.CreateInstance(type, true);
            for (Type t = type; t != null && t != typeof(UnityEngine.Object) && t != typeof(ScriptableObject); t = t.BaseType)
                foreach (FieldInfo field in t.GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly))
                    field.SetValue(copy, field.GetValue(source));
            return copy;
        }
    }
}
