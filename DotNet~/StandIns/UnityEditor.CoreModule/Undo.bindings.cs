// Mirrors: UnityCsReference 2022.3 Editor/Mono/Undo/Undo.bindings.cs (RecordObject, RegisterCreatedObjectUndo,
// AddComponent(GameObject, Type), AddComponent<T>(GameObject), PerformUndo, IncrementCurrentGroup, GetCurrentGroup,
// SetCurrentGroupName, CollapseUndoOperations).
// Written for the .NET stand-in: an in-memory undo stack. Each recorded operation belongs to the current group and
// knows how to revert itself: RecordObject snapshots the object's fields (those declared below UnityEngine.Object,
// by reflection), RegisterCreatedObjectUndo and AddComponent destroy the object on undo, and
// SerializedObject.ApplyModifiedProperties records the values it overwrote. PerformUndo reverts the most recent
// group, newest operation first. Deviations: no redo, no limit, RecordObject does not compare (every call records),
// and group names are not shown anywhere.
using System;
using System.Collections.Generic;
using System.Reflection;
using UnityEngine;

namespace UnityEditor
{
    public partial class Undo
    {
        struct Operation
        {
            public int Group;
            public Action Revert;
        }

        static readonly List<Operation> s_Operations = new List<Operation>();
        static int s_Group;
        static string s_GroupName = "";

        /// <summary>Operations on the stack (stand-in helper).</summary>
        internal static int RecordedOperations => s_Operations.Count;

        /// <summary>The name of the current group (stand-in helper).</summary>
        internal static string CurrentGroupName => s_GroupName;

        public static void RecordObject(UnityEngine.Object objectToUndo, string name)
        {
            if (objectToUndo == null)
                return;
            object[] snapshot = Snapshot(objectToUndo, out List<FieldInfo> fields);
            Record(() =>
            {
                if (objectToUndo == null)
                    return;
                for (int i = 0; i < fields.Count; i++)
                    fields[i].SetValue(objectToUndo, snapshot[i]);
            });
        }

        public static void RegisterCreatedObjectUndo(UnityEngine.Object objectToUndo, string name)
        {
            if (objectToUndo != null)
                Record(() => UnityEngine.Object.DestroyImmediate(objectToUndo));
        }

        public static Component AddComponent(GameObject gameObject, Type type)
        {
            if (gameObject == null)
                throw new ArgumentNullException(nameof(gameObject));
            Component component = gameObject.AddComponent(type);
            if (component != null)
                Record(() => UnityEngine.Object.DestroyImmediate(component));
            return component;
        }

        public static T AddComponent<T>(GameObject gameObject) where T : Component => AddComponent(gameObject, typeof(T)) as T;

        public static void PerformUndo()
        {
            if (s_Operations.Count == 0)
                return;
            int group = s_Operations[s_Operations.Count - 1].Group;
            while (s_Operations.Count > 0 && s_Operations[s_Operations.Count - 1].Group == group)
            {
                Operation last = s_Operations[s_Operations.Count - 1];
                s_Operations.RemoveAt(s_Operations.Count - 1);
                last.Revert();
            }
            IncrementCurrentGroup();
        }

        public static void IncrementCurrentGroup()
        {
            s_Group++;
            s_GroupName = "";
        }

        public static int GetCurrentGroup() => s_Group;

        public static void SetCurrentGroupName(string name) => s_GroupName = name ?? "";

        public static void CollapseUndoOperations(int groupIndex)
        {
            for (int i = 0; i < s_Operations.Count; i++)
                if (s_Operations[i].Group > groupIndex)
                    s_Operations[i] = new Operation { Group = groupIndex, Revert = s_Operations[i].Revert };
        }

        /// <summary>Pushes <paramref name="revert"/> in the current group (also used by SerializedObject).</summary>
        internal static void Record(Action revert) =>
            s_Operations.Add(new Operation { Group = s_Group, Revert = revert });

        static object[] Snapshot(UnityEngine.Object target, out List<FieldInfo> fields)
        {
            fields = new List<FieldInfo>();
            for (Type t = target.GetType(); t != null && t != typeof(UnityEngine.Object); t = t.BaseType)
                foreach (FieldInfo field in t.GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly))
                    if (!field.IsInitOnly)
                        fields.Add(field);
            var values = new object[fields.Count];
            for (int i = 0; i < fields.Count; i++)
                values[i] = fields[i].GetValue(target);
            return values;
        }
    }
}
