// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Events/EventBase.cs (EventBase, IDisposable;
// EventBase<T> where T : EventBase<T>, new(), GetPooled()).
// Written for the .NET stand-in: no pool (GetPooled makes a new event), no propagation path; Dispose does nothing.
using System;

namespace UnityEngine.UIElements
{
    /// <summary>Base class of UI Toolkit events.</summary>
    public abstract class EventBase : IDisposable
    {
        public void Dispose()
        {
        }
    }

    /// <summary>Base class of the typed events, with their (stand-in: unpooled) factory.</summary>
    public abstract class EventBase<T> : EventBase where T : EventBase<T>, new()
    {
        public static T GetPooled() => new T();
    }
}
