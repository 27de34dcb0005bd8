// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Events/ChangeEvent.cs (ChangeEvent<T>:
// previousValue, newValue, GetPooled(previousValue, newValue)).
// Written for the .NET stand-in.
namespace UnityEngine.UIElements
{
    /// <summary>Sent when the value of a control changes.</summary>
    public class ChangeEvent<T> : EventBase<ChangeEvent<T>>
    {
        public T previousValue { get; protected set; }
        public T newValue { get; protected set; }

        public static ChangeEvent<T> GetPooled(T previousValue, T newValue)
        {
            ChangeEvent<T> e = GetPooled();
            e.previousValue = previousValue;
            e.newValue = newValue;
            return e;
        }
    }
}
