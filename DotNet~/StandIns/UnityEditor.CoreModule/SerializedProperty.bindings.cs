// Mirrors: UnityCsReference 2022.3 Editor/Mono/SerializedProperty.bindings.cs (serializedObject, propertyPath,
// name, FindPropertyRelative, hasMultipleDifferentValues, objectReferenceValue, floatValue, intValue, boolValue).
// Written for the .NET stand-in: reads and writes go through the owning SerializedObject (see there).
using System;
using UnityEngine;

namespace UnityEditor
{
    /// <summary>One serialized field of a SerializedObject.</summary>
    public class SerializedProperty
    {
        readonly SerializedObject m_Owner;

        internal SerializedProperty(SerializedObject owner, string path)
        {
            m_Owner = owner;
            propertyPath = path;
        }

        public SerializedObject serializedObject => m_Owner;

        public string propertyPath { get; }

        public string name
        {
            get
            {
                int dot = propertyPath.LastIndexOf('.');
                return dot < 0 ? propertyPath : propertyPath.Substring(dot + 1);
            }
        }

        public SerializedProperty FindPropertyRelative(string relativePropertyPath)
        {
            string path = propertyPath + "." + relativePropertyPath;
            if (m_Owner.targetObject == null || SerializedObject.FieldPath(m_Owner.targetObject.GetType(), path) == null)
                return null;
            return new SerializedProperty(m_Owner, path);
        }

        public bool hasMultipleDifferentValues
        {
            get
            {
                object first = m_Owner.GetValue(0, propertyPath);
                for (int i = 1; i < m_Owner.TargetCount; i++)
                    if (!Equals(first, m_Owner.GetValue(i, propertyPath)))
                        return true;
                return false;
            }
        }

        public UnityEngine.Object objectReferenceValue
        {
            get => m_Owner.GetValue(0, propertyPath) as UnityEngine.Object;
            set => m_Owner.SetValue(propertyPath, value);
        }

        public float floatValue
        {
            get => Convert.ToSingle(m_Owner.GetValue(0, propertyPath));
            set => m_Owner.SetValue(propertyPath, value);
        }

        public int intValue
        {
            get => Convert.ToInt32(m_Owner.GetValue(0, propertyPath));
            set => m_Owner.SetValue(propertyPath, value);
        }

        public bool boolValue
        {
            get => Convert.ToBoolean(m_Owner.GetValue(0, propertyPath));
            set => m_Owner.SetValue(propertyPath, value);
        }
    }
}
