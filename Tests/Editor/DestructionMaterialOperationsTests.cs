// Edit Mode tests of the Materials window's operations: the real AssetDatabase and Undo in Unity, the in-memory
// stand-ins in DotNet~/RealtimeDestruction.Editor.Tests.
using System.Collections.Generic;
using NUnit.Framework;
using RealtimeDestruction.Core;
using RealtimeDestruction.Editor;
using UnityEditor;
using UnityEngine;

namespace RealtimeDestruction.Tests.Editor
{
    public class DestructionMaterialOperationsTests
    {
        const string k_Parent = "Assets";
        const string k_FolderName = "RealtimeDestructionOperationsTests";
        const string k_Folder = k_Parent + "/" + k_FolderName;

        readonly List<Object> m_SceneObjects = new List<Object>();

        [SetUp]
        public void SetUp()
        {
            if (AssetDatabase.IsValidFolder(k_Folder))
                AssetDatabase.DeleteAsset(k_Folder);
            AssetDatabase.CreateFolder(k_Parent, k_FolderName);
        }

        [TearDown]
        public void TearDown()
        {
            foreach (Object o in m_SceneObjects)
                if (o != null)
                    Object.DestroyImmediate(o);
            m_SceneObjects.Clear();
            AssetDatabase.DeleteAsset(k_Folder);
        }

        GameObject NewObject(string name, bool withMeshFilter)
        {
            var go = new GameObject(name);
            if (withMeshFilter)
                go.AddComponent<MeshFilter>();
            m_SceneObjects.Add(go);
            return go;
        }

        [Test]
        public void Create_FromPreset_SavesAnAssetNamedAfterItWithItsSettings()
        {
            DestructionMaterial glass = DestructionMaterialOperations.Create(MaterialPresetId.Glass, k_Folder);
            Assert.That(AssetDatabase.GetAssetPath(glass), Is.EqualTo(k_Folder + "/Glass.asset"));
            Assert.That(glass.Properties.Density, Is.EqualTo(MaterialPresets.Glass.Density));
            Assert.That(AssetDatabase.LoadAssetAtPath<DestructionMaterial>(k_Folder + "/Glass.asset"), Is.EqualTo(glass));
            Assert.That(DestructionMaterialOperations.FindAll(), Does.Contain(glass));
        }

        [Test]
        public void Create_SamePresetTwice_NumbersTheSecond()
        {
            DestructionMaterialOperations.Create(MaterialPresetId.Concrete, k_Folder);
            DestructionMaterial second = DestructionMaterialOperations.Create(MaterialPresetId.Concrete, k_Folder);
            DestructionMaterial third = DestructionMaterialOperations.Create(MaterialPresetId.Concrete, k_Folder);
            Assert.That(AssetDatabase.GetAssetPath(second), Is.EqualTo(k_Folder + "/Concrete 1.asset"));
            Assert.That(AssetDatabase.GetAssetPath(third), Is.EqualTo(k_Folder + "/Concrete 2.asset"));
        }

        [Test]
        public void FolderOf_NullIsAssets_AnAssetIsItsOwnFolder()
        {
            Assert.That(DestructionMaterialOperations.FolderOf(null), Is.EqualTo(DestructionMaterialOperations.DefaultFolder));
            DestructionMaterial wood = DestructionMaterialOperations.Create(MaterialPresetId.Wood, k_Folder);
            Assert.That(DestructionMaterialOperations.FolderOf(wood), Is.EqualTo(k_Folder));
        }

        [Test]
        public void Duplicate_CopiesTheSettingsBesideTheSource()
        {
            DestructionMaterial ice = DestructionMaterialOperations.Create(MaterialPresetId.Ice, k_Folder);
            DestructionMaterialSettings settings = ice.Settings;
            settings.MaxFragments = 77;
            ice.Settings = settings;
            EditorUtility.SetDirty(ice);
            AssetDatabase.SaveAssets();

            DestructionMaterial copy = DestructionMaterialOperations.Duplicate(ice);
            Assert.That(copy, Is.Not.Null);
            Assert.That(copy, Is.Not.EqualTo(ice));
            Assert.That(AssetDatabase.GetAssetPath(copy), Is.EqualTo(k_Folder + "/Ice 1.asset"));
            Assert.That(copy.Settings.MaxFragments, Is.EqualTo(77));
            Assert.That(copy.Properties.Strength, Is.EqualTo(ice.Properties.Strength));
        }

        [Test]
        public void Duplicate_NotAnAsset_ReturnsNull()
        {
            DestructionMaterial loose = DestructionMaterial.CreatePreset(MaterialPresetId.Glass);
            m_SceneObjects.Add(loose);
            Assert.That(DestructionMaterialOperations.Duplicate(loose), Is.Null);
        }

        [Test]
        public void Rename_ChangesTheFileName_AndSanitizes()
        {
            DestructionMaterial brick = DestructionMaterialOperations.Create(MaterialPresetId.Brick, k_Folder);
            Assert.That(DestructionMaterialOperations.Rename(brick, "Red: brick?"), Is.EqualTo(""));
            Assert.That(AssetDatabase.GetAssetPath(brick), Is.EqualTo(k_Folder + "/Red brick.asset"));
            Assert.That(brick.name, Is.EqualTo("Red brick"));
        }

        [Test]
        public void Rename_ToATakenName_ReportsItAndKeepsTheOldName()
        {
            DestructionMaterialOperations.Create(MaterialPresetId.Glass, k_Folder);
            DestructionMaterial stone = DestructionMaterialOperations.Create(MaterialPresetId.Stone, k_Folder);
            string error = DestructionMaterialOperations.Rename(stone, "glass");
            Assert.That(error, Does.Contain("already exists"));
            Assert.That(AssetDatabase.GetAssetPath(stone), Is.EqualTo(k_Folder + "/Stone.asset"));
        }

        [Test]
        public void Delete_RemovesTheAsset()
        {
            DestructionMaterial ceramic = DestructionMaterialOperations.Create(MaterialPresetId.Ceramic, k_Folder);
            Assert.That(DestructionMaterialOperations.Delete(ceramic), Is.True);
            Assert.That(AssetDatabase.LoadAssetAtPath<DestructionMaterial>(k_Folder + "/Ceramic.asset") == null, Is.True);
            Assert.That(AssetDatabase.FindAssets("t:DestructionMaterial", new[] { k_Folder }), Is.Empty);
        }

        [Test]
        public void Assign_AddsDestructibleWhereMissing_AndOneUndoRemovesIt()
        {
            DestructionMaterial glass = DestructionMaterialOperations.Create(MaterialPresetId.Glass, k_Folder);
            GameObject a = NewObject("A", true);
            GameObject b = NewObject("B", true);
            GameObject noMesh = NewObject("No mesh", false);

            AssignmentResult result = DestructionMaterialOperations.Assign(glass, new[] { a, b, noMesh, null });
            Assert.That(result.Assigned, Is.EqualTo(2));
            Assert.That(result.Added, Is.EqualTo(2));
            Assert.That(result.Skipped, Is.EqualTo(2));
            Assert.That(a.GetComponent<Destructible>().Material, Is.EqualTo(glass));
            Assert.That(b.GetComponent<Destructible>().Material, Is.EqualTo(glass));
            Assert.That(noMesh.GetComponent<Destructible>(), Is.Null);

            Undo.PerformUndo();
            Assert.That(a.GetComponent<Destructible>() == null, Is.True, "undo removes the added component");
            Assert.That(b.GetComponent<Destructible>() == null, Is.True, "the whole assignment is one undo step");
        }

        [Test]
        public void Assign_ExistingDestructible_UndoRestoresThePreviousMaterial()
        {
            DestructionMaterial glass = DestructionMaterialOperations.Create(MaterialPresetId.Glass, k_Folder);
            DestructionMaterial wood = DestructionMaterialOperations.Create(MaterialPresetId.Wood, k_Folder);
            GameObject go = NewObject("Table", true);
            var destructible = go.AddComponent<Destructible>();
            destructible.Material = wood;

            AssignmentResult result = DestructionMaterialOperations.Assign(glass, new[] { go });
            Assert.That(result.Added, Is.EqualTo(0));
            Assert.That(destructible.Material, Is.EqualTo(glass));

            Undo.PerformUndo();
            Assert.That(destructible.Material, Is.EqualTo(wood));
        }
    }
}
