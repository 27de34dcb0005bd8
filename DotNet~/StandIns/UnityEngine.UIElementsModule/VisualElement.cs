// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/VisualElement.cs (VisualElement(), name,
// contentRect, enabledSelf, SetEnabled, MarkDirtyRepaint, generateVisualContent, AddToClassList, ClassListContains).
// Written for the .NET stand-in: no layout (contentRect stays empty unless a test sets it through the internal
// setter) and no rendering (MarkDirtyRepaint only counts).
using System;
using System.Collections.Generic;

namespace UnityEngine.UIElements
{
    /// <summary>Base class of every UI Toolkit element.</summary>
    public partial class VisualElement : Focusable
    {
        readonly List<string> m_ClassList = new List<string>();

        public VisualElement()
        {
        }

        public string name { get; set; }

        public Rect contentRect { get; internal set; }

        public bool enabledSelf { get; private set; } = true;

        public void SetEnabled(bool value) => enabledSelf = value;

        /// <summary>How many times MarkDirtyRepaint was called (stand-in helper).</summary>
        internal int RepaintRequests { get; private set; }

        public void MarkDirtyRepaint() => RepaintRequests++;

        public Action<MeshGenerationContext> generateVisualContent { get; set; }

        public void AddToClassList(string className)
        {
            if (!string.IsNullOrEmpty(className) && !m_ClassList.Contains(className))
                m_ClassList.Add(className);
        }

        public bool ClassListContains(string cls) => m_ClassList.Contains(cls);
    }
}
