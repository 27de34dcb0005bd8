// Mirrors: UnityCsReference 2022.3 Runtime/Export/Camera/Camera.bindings.cs (the Camera component; the
// package's sample only adds one).
// Written for the .NET stand-in: nothing is rendered.
namespace UnityEngine
{
    /// <summary>A camera.</summary>
    public sealed partial class Camera : Behaviour
    {
    }
}
