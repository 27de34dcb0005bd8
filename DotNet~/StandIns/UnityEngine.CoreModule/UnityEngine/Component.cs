// Mirrors: UnityCsReference 2022.3 Runtime/Export/Scripting/Component.bindings.cs (transform, gameObject,
// GetComponent<T>, TryGetComponent<T>; a component's name is its GameObject's).
// Written for the .NET stand-in: components live in the in-memory GameObject graph of GameObject.cs.
namespace UnityEngine
{
    /// <summary>Base class of everything attached to a GameObject.</summary>
    public partial class Component : Object
    {
        internal GameObject m_GameObject;

        public Transform transform => m_GameObject.transform;

        public GameObject gameObject => m_GameObject;

        public T GetComponent<T>() => m_GameObject.GetComponent<T>();

        public bool TryGetComponent<T>(out T component) => m_GameObject.TryGetComponent(out component);

        internal override string GetName() => m_GameObject != null ? m_GameObject.name : base.GetName();

        internal override void SetName(string value)
        {
            if (m_GameObject != null) m_GameObject.name = value;
            else base.SetName(value);
        }

        internal override void DestroyNow()
        {
            if (IsDestroyed)
                return;
            m_GameObject?.RemoveComponent(this);
            base.DestroyNow();
        }
    }
}
