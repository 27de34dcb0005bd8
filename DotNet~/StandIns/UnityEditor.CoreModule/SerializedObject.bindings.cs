// Mirrors: UnityCsReference 2022.3 Editor/Mono/SerializedObject.bindings.cs (SerializedObject(Object),
// SerializedObject(Object[]), targetObject, targetObjects, isEditingMultipleObjects, FindProperty, Update,
// ApplyModifiedProperties).
// Written for the .NET stand-in: properties are the targets' fields, found by reflection along the property path
// ("m_Settings.m_Properties.Strength"); changes are kept until ApplyModifiedProperties writes them into every
// target (through nested structs), recording the overwritten values with Undo (as Unity does). Deviation: prefab
// overrides do not exist.
using System;
using System.Collections.Generic;
using System.Reflection;
using UnityEngine;

namespace UnityEditor
{
    /// <summary>An editable view of the serialized fields of one or more objects of one type.</summary>
    public class SerializedObject : IDisposable
    {
        readonly UnityEngine.Object[] m_Targets;
        readonly Dictionary<string, object> m_Pending = new Dictionary<string, object>();

        public SerializedObject(UnityEngine.Object obj) : this(new[] { obj }) {}

        public SerializedObject(UnityEngine.Object[] objs)
        {
            if (objs == null)
                throw new ArgumentNullException(nameof(objs));
            m_Targets = (UnityEngine.Object[])objs.Clone();
        }

        public UnityEngine.Object targetObject => m_Targets.Length > 0 ? m_Targets[0] : null;

        public UnityEngine.Object[] targetObjects => (UnityEngine.Object[])m_Targets.Clone();

        public bool isEditingMultipleObjects => m_Targets.Length > 1;

        /// <summary>The property at <paramref name="propertyPath"/>, or null when no field is there.</summary>
        public SerializedProperty FindProperty(string propertyPath)
        {
            if (targetObject == null || FieldPath(targetObject.GetType(), propertyPath) == null)
                return null;
            return new SerializedProperty(this, propertyPath);
        }

        /// <summary>Drops pending changes, so properties read the objects again.</summary>
        public void Update() => m_Pending.Clear();

        public bool ApplyModifiedProperties()
        {
            bool changed = false;
            foreach (KeyValuePair<string, object> change in m_Pending)
                foreach (UnityEngine.Object target in m_Targets)
                    if (target != null && !Equals(Read(target, change.Key), change.Value))
                    {
                        UnityEngine.Object undoTarget = target;
                        string path = change.Key;
                        object previous = Read(target, path);
                        Undo.Record(() =>
                        {
                            if (undoTarget != null)
                                Write(undoTarget, path, previous);
                        });
                        Write(target, change.Key, change.Value);
                        changed = true;
                    }
            m_Pending.Clear();
            return changed;
        }

        public void Dispose() {}

        internal object GetValue(int targetIndex, string path) =>
            m_Pending.TryGetValue(path, out object value) ? value : Read(m_Targets[targetIndex], path);

        internal void SetValue(string path, object value) => m_Pending[path] = value;

        internal int TargetCount => m_Targets.Length;

        internal static List<FieldInfo> FieldPath(Type type, string path)
        {
            if (string.IsNullOrEmpty(path))
                return null;
            var fields = new List<FieldInfo>();
            foreach (string name in path.Split('.'))
            {
                FieldInfo field = Find(type, name);
                if (field == null)
                    return null;
                fields.Add(field);
                type = field.FieldType;
            }
            return fields;
        }

        static FieldInfo Find(Type type, string name)
        {
            for (Type t = type; t != null; t = t.BaseType)
            {
                FieldInfo field = t.GetField(name, BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly);
                if (field != null)
                    return field;
            }
            return null;
        }

        static object Read(object target, string path)
        {
            object value = target;
            foreach (FieldInfo field in FieldPath(target.GetType(), path))
                value = field.GetValue(value);
            return value;
        }

        static void Write(object target, string path, object value)
        {
            List<FieldInfo> fields = FieldPath(target.GetType(), path);
            // Read the chain of boxed values, set the last field, then write each box back into its parent.
            var chain = new object[fields.Count];
            chain[0] = target;
            for (int i = 1; i < fields.Count; i++)
                chain[i] = fields[i - 1].GetValue(chain[i - 1]);
            fields[fields.Count - 1].SetValue(chain[fields.Count - 1], value);
            for (int i = fields.Count - 1; i > 0; i--)
                fields[i - 1].SetValue(chain[i - 1], chain[i]);
        }
    }
}
