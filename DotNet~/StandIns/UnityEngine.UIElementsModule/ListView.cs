// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/ListView.cs (ListView(),
// ListView(IList itemsSource, float itemHeight = ItemHeightUnset, Func<VisualElement> makeItem = null,
// Action<VisualElement, int> bindItem = null)).
// Written for the .NET stand-in.
using System;
using System.Collections;

namespace UnityEngine.UIElements
{
    /// <summary>A list of items made and bound by callbacks.</summary>
    public class ListView : BaseListView
    {
        internal const float ItemHeightUnset = -1;

        public ListView()
        {
        }

        public ListView(IList itemsSource, float itemHeight = ItemHeightUnset, Func<VisualElement> makeItem = null,
            Action<VisualElement, int> bindItem = null)
        {
            this.itemsSource = itemsSource;
            if (itemHeight >= 0f)
                fixedItemHeight = itemHeight;
            this.makeItem = makeItem;
            this.bindItem = bindItem;
        }
    }
}
