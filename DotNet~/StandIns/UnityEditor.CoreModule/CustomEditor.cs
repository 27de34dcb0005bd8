// Mirrors: UnityCsReference 2022.3 Editor/Mono/Inspector/CustomEditor.cs (CustomEditor(Type),
// CustomEditor(Type, bool), isFallback).
// Written for the .NET stand-in: an attribute only.
using System;

namespace UnityEditor
{
    public class CustomEditor : Attribute
    {
        public CustomEditor(Type inspectedType) : this(inspectedType, false) {}

        public CustomEditor(Type inspectedType, bool editorForChildClasses)
        {
            m_InspectedType = inspectedType;
            m_EditorForChildClasses = editorForChildClasses;
        }

        internal Type m_InspectedType;
        internal bool m_EditorForChildClasses;

        public bool isFallback { get; set; }
    }
}
