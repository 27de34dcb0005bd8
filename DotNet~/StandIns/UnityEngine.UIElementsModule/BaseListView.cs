// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/BaseListView.cs (BaseListView).
// Written for the .NET stand-in: no header, footer, reordering or add/remove buttons.
namespace UnityEngine.UIElements
{
    /// <summary>Base class of list views.</summary>
    public abstract class BaseListView : BaseVerticalCollectionView
    {
    }
}
