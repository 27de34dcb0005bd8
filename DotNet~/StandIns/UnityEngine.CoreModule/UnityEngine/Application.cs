// Mirrors: UnityCsReference 2022.3 Runtime/Export/Application/Application.bindings.cs (Application.isPlaying).
// Written for the .NET stand-in: false, as in the Editor outside Play Mode (the stand-ins have no player loop).
namespace UnityEngine
{
    /// <summary>The running application.</summary>
    public class Application
    {
        public static bool isPlaying => false;
    }
}
