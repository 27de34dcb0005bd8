// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/BaseVerticalCollectionView.cs
// (itemsSource, makeItem, bindItem, selectionType, selectionChanged, selectedIndex, selectedIndices, selectedItems,
// fixedItemHeight, SetSelection(IEnumerable<int>), SetSelectionWithoutNotify, ClearSelection, RefreshItems, Rebuild).
// Written for the .NET stand-in: Rebuild and RefreshItems make and bind one element per item (no virtualisation);
// selection follows the selection type (None keeps nothing, Single the last index) and is cleared of indices
// outside itemsSource.
using System;
using System.Collections;
using System.Collections.Generic;
using System.Linq;

namespace UnityEngine.UIElements
{
    /// <summary>A vertical, selectable list of items, made and bound by callbacks.</summary>
    public abstract class BaseVerticalCollectionView : BindableElement
    {
        readonly List<int> m_Selection = new List<int>();

        public IList itemsSource { get; set; }

        public Func<VisualElement> makeItem { get; set; }

        public Action<VisualElement, int> bindItem { get; set; }

        public SelectionType selectionType { get; set; } = SelectionType.Single;

        public event Action<IEnumerable<object>> selectionChanged;

        public float fixedItemHeight { get; set; } = 22f;

        public int selectedIndex => m_Selection.Count == 0 ? -1 : m_Selection[0];

        public IEnumerable<int> selectedIndices => m_Selection;

        public IEnumerable<object> selectedItems =>
            itemsSource == null ? Enumerable.Empty<object>() : m_Selection.Select(i => itemsSource[i]);

        public void SetSelection(IEnumerable<int> indices)
        {
            SetSelectionWithoutNotify(indices);
            selectionChanged?.Invoke(selectedItems);
        }

        public void SetSelectionWithoutNotify(IEnumerable<int> indices)
        {
            m_Selection.Clear();
            if (selectionType == SelectionType.None || indices == null)
                return;
            int count = itemsSource != null ? itemsSource.Count : 0;
            foreach (int i in indices)
            {
                if (i < 0 || i >= count || m_Selection.Contains(i))
                    continue;
                if (selectionType == SelectionType.Single)
                    m_Selection.Clear();
                m_Selection.Add(i);
            }
        }

        public void ClearSelection()
        {
            if (m_Selection.Count == 0)
                return;
            m_Selection.Clear();
            selectionChanged?.Invoke(selectedItems);
        }

        public void RefreshItems() => Rebuild();

        public void Rebuild()
        {
            Clear();
            int count = itemsSource != null ? itemsSource.Count : 0;
            m_Selection.RemoveAll(i => i >= count);
            if (makeItem == null)
                return;
            for (int i = 0; i < count; i++)
            {
                VisualElement item = makeItem();
                bindItem?.Invoke(item, i);
                Add(item);
            }
        }
    }
}
