// The serializable event a Destructible raises after it breaks.
using System;
using UnityEngine.Events;

namespace RealtimeDestruction
{
    /// <summary>Invoked after an object has broken, with the <see cref="FractureReport"/>.</summary>
    [Serializable]
    public sealed class FractureEvent : UnityEvent<FractureReport>
    {
    }
}
