// Inspector of DestructionMaterial: grouped fields with units and the response preview of the inspected materials.
using System.Collections.Generic;
using UnityEditor;
using UnityEngine.UIElements;

namespace RealtimeDestruction.Editor
{
    /// <summary>
    /// Shows a DestructionMaterial's fields in groups with their units (<see cref="MaterialFields"/>) and, below,
    /// the <see cref="ResponsePreview"/> of every inspected material side by side.
    /// </summary>
    [CustomEditor(typeof(DestructionMaterial))]
    [CanEditMultipleObjects]
    public sealed class DestructionMaterialEditor : UnityEditor.Editor
    {
        public override VisualElement CreateInspectorGUI()
        {
            var root = new VisualElement();
            // The inspector binds these to serializedObject itself.
            root.Add(MaterialFields.Create(serializedObject));
            var preview = new ResponsePreview();
            var materials = new List<DestructionMaterial>();
            foreach (UnityEngine.Object t in targets)
                if (t is DestructionMaterial m)
                    materials.Add(m);
            preview.SetMaterials(materials);
            root.Add(preview);
            var open = new Button(DestructionMaterialsWindow.Open) { text = "Open the Materials window" };
            root.Add(open);
            return root;
        }
    }
}
