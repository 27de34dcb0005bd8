// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/InteractionEnums.cs (SelectionType).
// Written for the .NET stand-in.
namespace UnityEngine.UIElements
{
    public enum SelectionType
    {
        None,
        Single,
        Multiple,
    }
}
