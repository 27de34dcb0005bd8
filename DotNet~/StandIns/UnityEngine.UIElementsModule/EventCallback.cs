// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Events/EventCallback.cs (EventCallback<in T>)
// and Core/Events/EventCallbackRegistry.cs (TrickleDown).
// Written for the .NET stand-in.
namespace UnityEngine.UIElements
{
    public delegate void EventCallback<in TEventType>(TEventType evt);

    /// <summary>Whether a callback runs during the trickle-down phase as well.</summary>
    public enum TrickleDown
    {
        NoTrickleDown = 0,
        TrickleDown = 1,
    }
}
