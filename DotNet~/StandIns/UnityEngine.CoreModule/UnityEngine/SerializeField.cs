// Mirrors: UnityCsReference 2022.3 Runtime/Export/Serialization/Serialization.cs (SerializeField).
// Written for the .NET stand-in.
using System;

namespace UnityEngine
{
    /// <summary>Serialize this private field.</summary>
    public sealed partial class SerializeField : Attribute
    {
    }
}
