// Mirrors: UnityCsReference 2022.3 Runtime/Export/Scripting/StackTrace.cs (UnityException and its constructors).
// Written for the .NET stand-in.
using System;

namespace UnityEngine
{
    /// <summary>An error the engine reports to scripts.</summary>
    [Serializable]
    public class UnityException : SystemException
    {
        public UnityException() : base("A Unity Runtime error occurred!") {}
        public UnityException(string message) : base(message) {}
        public UnityException(string message, Exception innerException) : base(message, innerException) {}
    }
}
