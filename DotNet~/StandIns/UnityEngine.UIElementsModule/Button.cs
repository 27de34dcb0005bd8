// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/Button.cs (Button(), Button(Action),
// clicked).
// Written for the .NET stand-in: the internal Click() raises clicked, as a press would.
using System;

namespace UnityEngine.UIElements
{
    /// <summary>A push button.</summary>
    public class Button : TextElement
    {
        public Button() : this(null) {}

        public Button(Action clickEvent)
        {
            if (clickEvent != null)
                clicked += clickEvent;
        }

        public event Action clicked;

        /// <summary>Raises <see cref="clicked"/> (stand-in helper for tests).</summary>
        internal void Click() => clicked?.Invoke();
    }
}
