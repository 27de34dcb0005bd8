// Mirrors: UnityCsReference 2022.3 Runtime/Export/Scripting/MonoBehaviour.bindings.cs (the class and its constructor).
// Written for the .NET stand-in. Deviation: the stand-ins have no player loop, so Awake, Update, OnCollisionEnter and
// the other messages are never called; tests call pure helpers instead.
namespace UnityEngine
{
    /// <summary>Base class of script components.</summary>
    public class MonoBehaviour : Behaviour
    {
        public MonoBehaviour()
        {
        }
    }
}
