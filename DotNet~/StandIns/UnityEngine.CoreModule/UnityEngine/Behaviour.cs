// Mirrors: UnityCsReference 2022.3 Runtime/Export/Scripting/Behaviour.bindings.cs (the class; the package uses none
// of its members).
// Written for the .NET stand-in.
namespace UnityEngine
{
    /// <summary>A component that can be enabled or disabled.</summary>
    public class Behaviour : Component
    {
    }
}
