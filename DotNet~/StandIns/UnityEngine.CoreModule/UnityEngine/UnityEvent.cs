// Mirrors: UnityCsReference 2022.3 Runtime/Export/UnityEvent/UnityEvent.cs (UnityEventBase.RemoveAllListeners) and
// artifacts/generated/UnityEvent/UnityEvent_1.cs (UnityAction<T0>, UnityEvent<T0>: AddListener, Invoke).
// Written for the .NET stand-in: only runtime listeners (the Inspector's persistent calls need Unity's serializer);
// UnityEventBase does not implement ISerializationCallbackReceiver here.
using System;
using System.Collections.Generic;

namespace UnityEngine.Events
{
    public delegate void UnityAction<T0>(T0 arg0);

    /// <summary>Base of the serializable events.</summary>
    [Serializable]
    public abstract class UnityEventBase
    {
        internal abstract void ClearRuntimeListeners();

        public void RemoveAllListeners() => ClearRuntimeListeners();
    }

    /// <summary>An event with one argument.</summary>
    [Serializable]
    public class UnityEvent<T0> : UnityEventBase
    {
        readonly List<UnityAction<T0>> m_Calls = new List<UnityAction<T0>>();

        public UnityEvent() {}

        public void AddListener(UnityAction<T0> call) => m_Calls.Add(call);

        /// <summary>Calls the listeners in the order they were added (a listener added during the call is not called).</summary>
        public void Invoke(T0 arg0)
        {
            foreach (UnityAction<T0> call in m_Calls.ToArray())
                call(arg0);
        }

        internal override void ClearRuntimeListeners() => m_Calls.Clear();
    }
}
