// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Events/EventHandler.cs (CallbackEventHandler:
// RegisterCallback<TEventType>(EventCallback<TEventType>, TrickleDown), UnregisterCallback<TEventType>).
// Written for the .NET stand-in: callbacks are kept per event type and invoked at once by SendEvent (no propagation
// to parents, no panel needed, unlike Unity, which only sends events to elements in a panel).
using System;
using System.Collections.Generic;

namespace UnityEngine.UIElements
{
    /// <summary>An object that receives events.</summary>
    public abstract class CallbackEventHandler
    {
        readonly List<KeyValuePair<Type, Delegate>> m_Callbacks = new List<KeyValuePair<Type, Delegate>>();

        public void RegisterCallback<TEventType>(EventCallback<TEventType> callback, TrickleDown useTrickleDown = TrickleDown.NoTrickleDown)
            where TEventType : EventBase<TEventType>, new()
        {
            if (callback == null)
                throw new ArgumentException("callback parameter is null");
            m_Callbacks.Add(new KeyValuePair<Type, Delegate>(typeof(TEventType), callback));
        }

        public void UnregisterCallback<TEventType>(EventCallback<TEventType> callback, TrickleDown useTrickleDown = TrickleDown.NoTrickleDown)
            where TEventType : EventBase<TEventType>, new()
        {
            m_Callbacks.RemoveAll(p => p.Key == typeof(TEventType) && p.Value.Equals(callback));
        }

        public void SendEvent(EventBase e)
        {
            if (e == null)
                return;
            foreach (KeyValuePair<Type, Delegate> pair in m_Callbacks.ToArray())
                if (pair.Key == e.GetType())
                    pair.Value.DynamicInvoke(e);
        }
    }

    /// <summary>An element that can be focused.</summary>
    public abstract class Focusable : CallbackEventHandler
    {
    }
}
