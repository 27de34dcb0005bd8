// Window > Realtime Destruction > Materials: every DestructionMaterial of the project, to create, edit, compare, assign.
using System.Collections.Generic;
using RealtimeDestruction.Core;
using UnityEditor;
using UnityEditor.UIElements;
using UnityEngine;
using UnityEngine.UIElements;

namespace RealtimeDestruction.Editor
{
    /// <summary>
    /// The material library window (UI Toolkit). Left: the list of every DestructionMaterial asset (multi-select),
    /// buttons to create one from a preset, duplicate, rename and delete (with confirmation). Right: the selected
    /// materials' fields, edited through one SerializedObject (Undo and multi-object editing), the response preview
    /// of <see cref="ResponsePreview"/> comparing them, and "Assign to selection". The work is done by
    /// <see cref="DestructionMaterialOperations"/>.
    /// </summary>
    public sealed class DestructionMaterialsWindow : EditorWindow
    {
        /// <summary>The menu path of the window.</summary>
        public const string MenuPath = "Window/Realtime Destruction/Materials";

        readonly List<DestructionMaterial> m_Materials = new List<DestructionMaterial>();
        readonly List<DestructionMaterial> m_Selected = new List<DestructionMaterial>();

        ListView m_List;
        TextField m_NameField;
        Button m_Duplicate;
        Button m_Rename;
        Button m_Delete;
        Button m_Assign;
        Label m_Status;
        VisualElement m_Inspector;
        ResponsePreview m_Preview;
        SerializedObject m_Serialized;

        [MenuItem(MenuPath)]
        public static void Open()
        {
            GetWindow<DestructionMaterialsWindow>("Destruction Materials").Show();
        }

        /// <summary>The materials selected in the list, in list order.</summary>
        public IReadOnlyList<DestructionMaterial> SelectedMaterials => m_Selected;

        void CreateGUI()
        {
            VisualElement root = rootVisualElement;
            root.Clear();

            var create = new VisualElement();
            create.style.flexDirection = FlexDirection.Row;
            create.Add(new Label("New from preset:"));
            foreach (MaterialPresetRow row in MaterialPresetTable.Rows())
            {
                MaterialPresetId id = row.Id;
                var button = new Button(() => CreateFromPreset(id)) { text = row.Name };
                button.tooltip = MaterialPresetTable.Describe(row);
                create.Add(button);
            }
            root.Add(create);

            var body = new VisualElement();
            body.style.flexDirection = FlexDirection.Row;
            body.style.flexGrow = 1f;
            root.Add(body);

            var left = new VisualElement();
            left.style.width = Length.Percent(35f);
            left.style.minWidth = 180f;
            body.Add(left);

            m_List = new ListView(m_Materials, 20f, () => new Label(), BindRow)
            {
                selectionType = SelectionType.Multiple,
            };
            m_List.style.flexGrow = 1f;
            m_List.selectionChanged += _ => OnListSelectionChanged();
            left.Add(m_List);

            var buttons = new VisualElement();
            buttons.style.flexDirection = FlexDirection.Row;
            m_Duplicate = new Button(DuplicateSelected) { text = "Duplicate" };
            m_Delete = new Button(DeleteSelected) { text = "Delete..." };
            buttons.Add(m_Duplicate);
            buttons.Add(m_Delete);
            left.Add(buttons);

            var rename = new VisualElement();
            rename.style.flexDirection = FlexDirection.Row;
            m_NameField = new TextField();
            m_NameField.style.flexGrow = 1f;
            m_Rename = new Button(RenameSelected) { text = "Rename" };
            rename.Add(m_NameField);
            rename.Add(m_Rename);
            left.Add(rename);

            var right = new ScrollView();
            right.style.flexGrow = 1f;
            body.Add(right);
            m_Inspector = new VisualElement();
            right.Add(m_Inspector);
            m_Preview = new ResponsePreview();
            right.Add(m_Preview);
            m_Assign = new Button(AssignToSelection) { text = "Assign to selection" };
            m_Assign.tooltip = "Give the selected GameObjects the material selected here, adding a Destructible where " +
                               "there is none (one Undo step). Objects without a MeshFilter are skipped.";
            right.Add(m_Assign);
            m_Status = new Label();
            right.Add(m_Status);

            Reload(null);
        }

        void OnProjectChange() => Reload(new List<DestructionMaterial>(m_Selected));

        void OnSelectionChange() => UpdateButtons();

        void BindRow(VisualElement element, int index)
        {
            var label = (Label)element;
            DestructionMaterial material = index < m_Materials.Count ? m_Materials[index] : null;
            label.text = material != null ? material.name : "(missing)";
            label.tooltip = material != null ? AssetDatabase.GetAssetPath(material) + "\n" + ResponseText.Summary(material.Properties) : "";
        }

        /// <summary>Lists the materials again and selects <paramref name="select"/> (those still there).</summary>
        void Reload(List<DestructionMaterial> select)
        {
            if (m_List == null)
                return;
            m_Materials.Clear();
            m_Materials.AddRange(DestructionMaterialOperations.FindAll());
            m_List.Rebuild();
            var indices = new List<int>();
            if (select != null)
                foreach (DestructionMaterial m in select)
                {
                    int i = m_Materials.IndexOf(m);
                    if (i >= 0)
                        indices.Add(i);
                }
            m_List.SetSelection(indices);
            OnListSelectionChanged();
        }

        void OnListSelectionChanged()
        {
            m_Selected.Clear();
            foreach (int i in m_List.selectedIndices)
                if (i >= 0 && i < m_Materials.Count && m_Materials[i] != null)
                    m_Selected.Add(m_Materials[i]);
            m_Selected.Sort((a, b) => m_Materials.IndexOf(a).CompareTo(m_Materials.IndexOf(b)));

            m_Inspector.Clear();
            m_Serialized = null;
            if (m_Selected.Count > 0)
            {
                m_Serialized = new SerializedObject(m_Selected.ToArray());
                VisualElement fields = MaterialFields.Create(m_Serialized);
                m_Inspector.Add(new Label(m_Selected.Count == 1 ? m_Selected[0].name : m_Selected.Count + " materials (editing all)"));
                m_Inspector.Add(fields);
                fields.Bind(m_Serialized);
            }
            m_NameField.SetValueWithoutNotify(m_Selected.Count == 1 ? m_Selected[0].name : "");
            m_Preview.SetMaterials(m_Selected);
            UpdateButtons();
        }

        void UpdateButtons()
        {
            if (m_Duplicate == null)
                return;
            m_Duplicate.SetEnabled(m_Selected.Count > 0);
            m_Delete.SetEnabled(m_Selected.Count > 0);
            m_Rename.SetEnabled(m_Selected.Count == 1);
            m_NameField.SetEnabled(m_Selected.Count == 1);
            int targets = DestructionMaterialOperations.GameObjectsIn(Selection.objects).Count;
            m_Assign.SetEnabled(m_Selected.Count == 1 && targets > 0);
            m_Assign.text = targets > 0 ? "Assign to selection (" + targets + ")" : "Assign to selection";
        }

        void CreateFromPreset(MaterialPresetId id)
        {
            string folder = DestructionMaterialOperations.FolderOf(m_Selected.Count > 0 ? m_Selected[0] : null);
            DestructionMaterial created = DestructionMaterialOperations.Create(id, folder);
            m_Status.text = "Created " + AssetDatabase.GetAssetPath(created) + ".";
            Reload(new List<DestructionMaterial> { created });
        }

        void DuplicateSelected()
        {
            var copies = new List<DestructionMaterial>();
            foreach (DestructionMaterial m in m_Selected)
            {
                DestructionMaterial copy = DestructionMaterialOperations.Duplicate(m);
                if (copy != null)
                    copies.Add(copy);
            }
            m_Status.text = "Duplicated " + copies.Count + (copies.Count == 1 ? " material." : " materials.");
            Reload(copies);
        }

        void RenameSelected()
        {
            if (m_Selected.Count != 1)
                return;
            DestructionMaterial material = m_Selected[0];
            string error = DestructionMaterialOperations.Rename(material, m_NameField.value);
            m_Status.text = string.IsNullOrEmpty(error) ? "Renamed to " + material.name + "." : error;
            Reload(new List<DestructionMaterial> { material });
        }

        void DeleteSelected()
        {
            if (m_Selected.Count == 0)
                return;
            string what = m_Selected.Count == 1 ? "'" + m_Selected[0].name + "'" : m_Selected.Count + " materials";
            if (!EditorUtility.DisplayDialog("Delete destruction material",
                    "Delete " + what + "? Objects using it will no longer break. This cannot be undone.", "Delete", "Cancel"))
                return;
            int deleted = 0;
            foreach (DestructionMaterial m in m_Selected.ToArray())
                if (DestructionMaterialOperations.Delete(m))
                    deleted++;
            m_Status.text = "Deleted " + deleted + (deleted == 1 ? " material." : " materials.");
            Reload(null);
        }

        void AssignToSelection()
        {
            if (m_Selected.Count != 1)
                return;
            List<GameObject> targets = DestructionMaterialOperations.GameObjectsIn(Selection.objects);
            AssignmentResult result = DestructionMaterialOperations.Assign(m_Selected[0], targets);
            m_Status.text = "Assigned " + m_Selected[0].name + " to " + result.Assigned + " object(s), added " + result.Added +
                            " Destructible(s)" + (result.Skipped > 0 ? ", skipped " + result.Skipped + " without a MeshFilter." : ".");
        }
    }
}
