// Mirrors: UnityCsReference 2022.3 Runtime/Export/Scripting/GameObject.bindings.cs (constructor from a name,
// AddComponent, GetComponent, TryGetComponent, transform, layer, tag, isStatic, SetActive, activeSelf,
// CreatePrimitive) and Runtime/Export/BaseClass.cs (PrimitiveType).
// Written for the .NET stand-in: an in-memory graph of GameObjects, their components and their Transform hierarchy.
// AddComponent honours [RequireComponent] (adds what is missing) and [DisallowMultipleComponent] (logs an error and
// returns null, as Unity does). Deviations: no messages are sent (Awake, OnEnable ...), tags are not checked against
// the tag manager, and CreatePrimitive throws NotSupportedException (it needs the engine's built-in meshes).
using System;
using System.Collections.Generic;

namespace UnityEngine
{
    /// <summary>The kinds of primitive GameObject.CreatePrimitive makes.</summary>
    public enum PrimitiveType
    {
        Sphere = 0,
        Capsule = 1,
        Cylinder = 2,
        Cube = 3,
        Plane = 4,
        Quad = 5,
    }

    /// <summary>An object in a scene: a Transform plus components.</summary>
    public sealed partial class GameObject : Object
    {
        readonly List<Component> m_Components = new List<Component>();
        readonly Transform m_Transform;
        bool m_ActiveSelf = true;
        string m_Tag = "Untagged";
        int m_Layer;

        public GameObject(string name)
        {
            this.name = name;
            m_Transform = (Transform)AttachNew(typeof(Transform));
        }

        public static GameObject CreatePrimitive(PrimitiveType type) =>
            throw new NotSupportedException("GameObject.CreatePrimitive needs the engine's built-in meshes; it is not available in the .NET stand-ins.");

        public Transform transform => m_Transform;

        public GameObject gameObject => this;

        public int layer
        {
            get => m_Layer;
            set
            {
                if (value < 0 || value > 31)
                    throw new ArgumentException("A game object can only be in one layer. The layer needs to be in the range [0...31]");
                m_Layer = value;
            }
        }

        public string tag
        {
            get => m_Tag;
            set => m_Tag = value ?? throw new ArgumentNullException(nameof(value));
        }

        public bool isStatic { get; set; }

        public void SetActive(bool value) => m_ActiveSelf = value;

        public bool activeSelf => m_ActiveSelf;

        public Component AddComponent(Type componentType)
        {
            if (componentType == null || !typeof(Component).IsAssignableFrom(componentType) || componentType.IsAbstract)
                throw new ArgumentException("AddComponent needs a concrete Component type", nameof(componentType));
            if (componentType == typeof(Transform))
                return null; // every GameObject already has exactly one
            if (Attribute.IsDefined(componentType, typeof(DisallowMultipleComponent), true) && FindComponent(componentType) != null)
            {
                Debug.LogError("Can't add component '" + componentType.Name + "' to " + name +
                               " because such a component is already added to the game object!");
                return null;
            }
            foreach (RequireComponent require in (RequireComponent[])Attribute.GetCustomAttributes(componentType, typeof(RequireComponent), true))
            {
                foreach (Type required in new[] { require.m_Type0, require.m_Type1, require.m_Type2 })
                    if (required != null && FindComponent(required) == null)
                        AddComponent(required);
            }
            return AttachNew(componentType);
        }

        public T AddComponent<T>() where T : Component => AddComponent(typeof(T)) as T;

        public T GetComponent<T>()
        {
            foreach (Component c in m_Components)
                if (c is T match)
                    return match;
            return default;
        }

        public bool TryGetComponent<T>(out T component)
        {
            component = GetComponent<T>();
            return component != null;
        }

        Component AttachNew(Type type)
        {
            var component = (Component)Activator.CreateInstance(type, true);
            component.m_GameObject = this;
            m_Components.Add(component);
            return component;
        }

        Component FindComponent(Type type)
        {
            foreach (Component c in m_Components)
                if (type.IsInstanceOfType(c))
                    return c;
            return null;
        }

        internal void RemoveComponent(Component component)
        {
            if (component is Transform && !IsDestroyed)
                throw new InvalidOperationException("Can't destroy Transform component of '" + name + "'.");
            m_Components.Remove(component);
        }

        internal override void DestroyNow()
        {
            if (IsDestroyed)
                return;
            base.DestroyNow();
            foreach (Transform child in m_Transform.ChildrenCopy())
                child.gameObject.DestroyNow();
            m_Transform.DetachFromParent();
            foreach (Component c in m_Components.ToArray())
                c.DestroyNow();
        }
    }
}
