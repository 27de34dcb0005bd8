// Mirrors: UnityCsReference 2022.3 Editor/Mono/Inspector/Editor.cs (CanEditMultipleObjects; Editor : ScriptableObject:
// target, targets, serializedObject, OnInspectorGUI, CreateInspectorGUI, Repaint).
// Written for the .NET stand-in: the targets are given by the internal SetTargets (Unity's inspector does it);
// serializedObject is made from them on first use.
using System;
using UnityEngine;
using UnityEngine.UIElements;

namespace UnityEditor
{
    [AttributeUsage(AttributeTargets.Class)]
    public sealed partial class CanEditMultipleObjects : Attribute {}

    /// <summary>Base class of custom inspectors.</summary>
    public partial class Editor : ScriptableObject
    {
        UnityEngine.Object[] m_Targets = new UnityEngine.Object[0];
        SerializedObject m_SerializedObject;

        public UnityEngine.Object target
        {
            get => m_Targets.Length > 0 ? m_Targets[0] : null;
            set => throw new InvalidOperationException("You can't set the target on an editor.");
        }

        public UnityEngine.Object[] targets => m_Targets;

        public SerializedObject serializedObject
        {
            get
            {
                if (m_SerializedObject == null)
                    m_SerializedObject = new SerializedObject(m_Targets);
                return m_SerializedObject;
            }
        }

        /// <summary>Sets what the editor inspects (stand-in helper; Unity's inspector does this).</summary>
        internal void SetTargets(UnityEngine.Object[] targets)
        {
            m_Targets = targets ?? new UnityEngine.Object[0];
            m_SerializedObject = null;
        }

        public void Repaint() {}

        public virtual void OnInspectorGUI() {}

        public virtual VisualElement CreateInspectorGUI() => null;
    }
}
