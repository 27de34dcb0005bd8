// The Materials window's operations on DestructionMaterial assets and scene objects, with Undo, testable on their own.
using System;
using System.Collections.Generic;
using RealtimeDestruction.Core;
using UnityEditor;
using UnityEngine;
using Object = UnityEngine.Object;

namespace RealtimeDestruction.Editor
{
    /// <summary>
    /// Finds, creates, duplicates, renames and deletes <see cref="DestructionMaterial"/> assets, and assigns one to
    /// GameObjects. The window calls only these; they do not ask the user anything (the window confirms a delete
    /// before it calls <see cref="Delete"/>). Asset paths are project-relative with '/' ("Assets/Glass.asset"); new
    /// names are made valid and unique in their folder by <see cref="AssetNaming"/> ("Glass", "Glass 1" ...).
    /// Main thread only, like the AssetDatabase.
    /// </summary>
    public static class DestructionMaterialOperations
    {
        /// <summary>Where new materials go when no folder is given.</summary>
        public const string DefaultFolder = "Assets";
        /// <summary>File extension of the material assets.</summary>
        public const string Extension = ".asset";
        /// <summary>Name of the Undo step of <see cref="Assign"/>.</summary>
        public const string AssignUndoName = "Assign Destruction Material";
        /// <summary>Serialized name of <see cref="Destructible.Material"/>.</summary>
        public const string MaterialPropertyPath = "m_Material";

        /// <summary>Every DestructionMaterial asset of the project (packages included), sorted by name then path.</summary>
        public static List<DestructionMaterial> FindAll()
        {
            var result = new List<DestructionMaterial>();
            var seen = new HashSet<DestructionMaterial>();
            foreach (string guid in AssetDatabase.FindAssets("t:" + nameof(DestructionMaterial)))
            {
                var material = AssetDatabase.LoadAssetAtPath<DestructionMaterial>(AssetDatabase.GUIDToAssetPath(guid));
                if (material != null && seen.Add(material))
                    result.Add(material);
            }
            result.Sort((a, b) =>
            {
                int byName = string.Compare(a.name, b.name, StringComparison.OrdinalIgnoreCase);
                return byName != 0 ? byName : string.CompareOrdinal(AssetDatabase.GetAssetPath(a), AssetDatabase.GetAssetPath(b));
            });
            return result;
        }

        /// <summary>The folder of <paramref name="asset"/> ("Assets/Materials"), or <see cref="DefaultFolder"/> when it
        /// is not an asset or lives outside Assets/ (a package's presets are read-only).</summary>
        public static string FolderOf(Object asset)
        {
            string path = asset != null ? AssetDatabase.GetAssetPath(asset) : "";
            int slash = path.LastIndexOf('/');
            string folder = slash > 0 ? path.Substring(0, slash) : "";
            return IsWritableFolder(folder) ? folder : DefaultFolder;
        }

        /// <summary>
        /// A new material with the settings of <paramref name="preset"/>, saved as "&lt;Preset name&gt;.asset" (numbered
        /// if taken) in <paramref name="folder"/> (<see cref="DefaultFolder"/> when null or not a folder under Assets).
        /// </summary>
        public static DestructionMaterial Create(MaterialPresetId preset, string folder)
        {
            DestructionMaterial material = DestructionMaterial.CreatePreset(preset);
            string path = UniquePath(IsWritableFolder(folder) ? folder : DefaultFolder, MaterialPresetNames.NameOf(preset));
            AssetDatabase.CreateAsset(material, path);
            AssetDatabase.SaveAssets();
            return material;
        }

        /// <summary>A copy of <paramref name="source"/> beside it ("Glass" gives "Glass 1"), or in
        /// <see cref="DefaultFolder"/> when the source is not a writable asset; null when the source is not an asset
        /// or the copy fails.</summary>
        public static DestructionMaterial Duplicate(DestructionMaterial source)
        {
            string sourcePath = source != null ? AssetDatabase.GetAssetPath(source) : "";
            if (string.IsNullOrEmpty(sourcePath))
                return null;
            string path = UniquePath(FolderOf(source), source.name);
            if (!AssetDatabase.CopyAsset(sourcePath, path))
                return null;
            AssetDatabase.SaveAssets();
            return AssetDatabase.LoadAssetAtPath<DestructionMaterial>(path);
        }

        /// <summary>
        /// Renames the asset of <paramref name="material"/> to <paramref name="newName"/> made valid
        /// (<see cref="AssetNaming.Sanitize"/>). Returns "" on success (also when the name does not change), or why
        /// not: not an asset, or another asset of the folder already has that name (names are not renumbered here:
        /// the user asked for this one).
        /// </summary>
        public static string Rename(DestructionMaterial material, string newName)
        {
            string path = material != null ? AssetDatabase.GetAssetPath(material) : "";
            if (string.IsNullOrEmpty(path))
                return "The material is not an asset.";
            string name = AssetNaming.Sanitize(newName);
            if (name == material.name)
                return "";
            int slash = path.LastIndexOf('/');
            string folder = path.Substring(0, Math.Max(0, slash));
            foreach (string taken in NamesIn(folder))
                if (string.Equals(taken, name, StringComparison.OrdinalIgnoreCase) &&
                    !string.Equals(taken, material.name, StringComparison.OrdinalIgnoreCase))
                    return "An asset named '" + name + "' already exists in " + folder + ".";
            string error = AssetDatabase.RenameAsset(path, name);
            if (string.IsNullOrEmpty(error))
                AssetDatabase.SaveAssets();
            return error ?? "";
        }

        /// <summary>Deletes the asset of <paramref name="material"/> (no confirmation: ask first). False when it is
        /// not an asset or cannot be deleted.</summary>
        public static bool Delete(DestructionMaterial material)
        {
            string path = material != null ? AssetDatabase.GetAssetPath(material) : "";
            return !string.IsNullOrEmpty(path) && AssetDatabase.DeleteAsset(path);
        }

        /// <summary>
        /// Gives every GameObject of <paramref name="targets"/> that has a MeshFilter <paramref name="material"/>
        /// (null clears it), adding a Destructible where there is none, as one Undo step named
        /// <see cref="AssignUndoName"/>. The material is written through a SerializedObject, so prefab instances get an
        /// override. Objects without a MeshFilter, and nulls, are skipped.
        /// </summary>
        public static AssignmentResult Assign(DestructionMaterial material, IEnumerable<GameObject> targets)
        {
            var result = new AssignmentResult();
            Undo.IncrementCurrentGroup();
            result.UndoGroup = Undo.GetCurrentGroup();
            Undo.SetCurrentGroupName(AssignUndoName);
            if (targets != null)
            {
                foreach (GameObject target in targets)
                {
                    if (target == null || target.GetComponent<MeshFilter>() == null)
                    {
                        result.Skipped++;
                        continue;
                    }
                    Destructible destructible = target.GetComponent<Destructible>();
                    if (destructible == null)
                    {
                        destructible = Undo.AddComponent<Destructible>(target);
                        if (destructible == null)
                        {
                            result.Skipped++;
                            continue;
                        }
                        result.Added++;
                    }
                    var serialized = new SerializedObject(destructible);
                    serialized.FindProperty(MaterialPropertyPath).objectReferenceValue = material;
                    serialized.ApplyModifiedProperties();
                    result.Assigned++;
                }
            }
            Undo.CollapseUndoOperations(result.UndoGroup);
            return result;
        }

        /// <summary>The GameObjects among <paramref name="selection"/> (Selection.objects), in order, without nulls.</summary>
        public static List<GameObject> GameObjectsIn(Object[] selection)
        {
            var result = new List<GameObject>();
            if (selection != null)
                foreach (Object o in selection)
                    if (o is GameObject go && go != null)
                        result.Add(go);
            return result;
        }

        /// <summary>"&lt;folder&gt;/&lt;name&gt;.asset" with the name made valid and unique among the folder's assets
        /// (<see cref="AssetNaming.MakeUnique"/>), checked once more with AssetDatabase.GenerateUniqueAssetPath.</summary>
        public static string UniquePath(string folder, string name)
        {
            string unique = AssetNaming.MakeUnique(name, NamesIn(folder));
            return AssetDatabase.GenerateUniqueAssetPath(folder + "/" + unique + Extension);
        }

        /// <summary>The file names (without extension) of the assets directly in <paramref name="folder"/>.</summary>
        static List<string> NamesIn(string folder)
        {
            var names = new List<string>();
            if (!AssetDatabase.IsValidFolder(folder))
                return names;
            foreach (string guid in AssetDatabase.FindAssets("t:Object", new[] { folder }))
            {
                string path = AssetDatabase.GUIDToAssetPath(guid);
                int slash = path.LastIndexOf('/');
                if (slash < 0 || !string.Equals(path.Substring(0, slash), folder, StringComparison.OrdinalIgnoreCase))
                    continue;
                string file = path.Substring(slash + 1);
                int dot = file.LastIndexOf('.');
                names.Add(dot > 0 ? file.Substring(0, dot) : file);
            }
            return names;
        }

        static bool IsWritableFolder(string folder) =>
            !string.IsNullOrEmpty(folder) && (folder == "Assets" || folder.StartsWith("Assets/", StringComparison.Ordinal)) &&
            AssetDatabase.IsValidFolder(folder);
    }
}
