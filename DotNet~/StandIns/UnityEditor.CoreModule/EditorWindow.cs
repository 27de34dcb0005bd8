// Mirrors: UnityCsReference 2022.3 Editor/Mono/EditorWindow.cs (EditorWindow : ScriptableObject; rootVisualElement;
// GetWindow<T>(), GetWindow<T>(string title), GetWindow<T>(string title, bool focus); Show(); Close()).
// Written for the .NET stand-in: one window per type is kept in memory; GetWindow makes it on first use and returns
// it after that. Deviation: no message is sent (Unity calls CreateGUI, OnEnable, OnGUI ...); the title is stored
// as a string (Unity sets titleContent, a GUIContent).
using System;
using System.Collections.Generic;
using UnityEngine;
using UnityEngine.UIElements;

namespace UnityEditor
{
    /// <summary>Base class of editor windows.</summary>
    public class EditorWindow : ScriptableObject
    {
        static readonly Dictionary<Type, EditorWindow> s_Open = new Dictionary<Type, EditorWindow>();

        VisualElement m_Root;

        public VisualElement rootVisualElement => m_Root ?? (m_Root = new VisualElement());

        /// <summary>The title GetWindow gave (stand-in; Unity keeps titleContent).</summary>
        internal string Title { get; private set; }

        public static T GetWindow<T>() where T : EditorWindow => GetWindow<T>(null, true);

        public static T GetWindow<T>(string title) where T : EditorWindow => GetWindow<T>(title, true);

        public static T GetWindow<T>(string title, bool focus) where T : EditorWindow
        {
            if (!s_Open.TryGetValue(typeof(T), out EditorWindow window) || window == null)
            {
                window = CreateInstance<T>();
                s_Open[typeof(T)] = window;
            }
            if (title != null)
                window.Title = title;
            return (T)window;
        }

        public void Show() {}

        public void Close()
        {
            s_Open.Remove(GetType());
            DestroyImmediate(this);
        }
    }
}
