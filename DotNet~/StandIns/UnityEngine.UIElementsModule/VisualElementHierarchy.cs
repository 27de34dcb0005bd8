// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/VisualElementHierarchy.cs (parent, Add, Insert,
// Remove, Clear, childCount, this[int]).
// Written for the .NET stand-in: a plain list of children (no content container redirection).
using System;
using System.Collections.Generic;

namespace UnityEngine.UIElements
{
    public partial class VisualElement
    {
        readonly List<VisualElement> m_Children = new List<VisualElement>();

        public VisualElement parent { get; private set; }

        public void Add(VisualElement child)
        {
            if (child == null)
                throw new ArgumentException("Cannot add null child");
            Insert(childCount, child);
        }

        public void Insert(int index, VisualElement element)
        {
            if (element == null)
                throw new ArgumentException("Cannot insert null element");
            if (element == this)
                throw new ArgumentException("Cannot insert element as its own child");
            if (element.parent != null)
                element.parent.Remove(element);
            m_Children.Insert(index, element);
            element.parent = this;
        }

        public void Remove(VisualElement element)
        {
            if (element == null)
                throw new ArgumentException("Cannot remove null element");
            if (element.parent != this)
                throw new ArgumentException("This VisualElement is not my child");
            m_Children.Remove(element);
            element.parent = null;
        }

        public void Clear()
        {
            foreach (VisualElement child in m_Children)
                child.parent = null;
            m_Children.Clear();
        }

        public int childCount => m_Children.Count;

        public VisualElement this[int key] => m_Children[key];
    }
}
