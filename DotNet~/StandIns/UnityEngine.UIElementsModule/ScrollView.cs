// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Controls/ScrollView.cs (ScrollView()).
// Written for the .NET stand-in: children are added to the view itself (Unity adds them to its content container);
// nothing scrolls.
namespace UnityEngine.UIElements
{
    /// <summary>A scrollable area.</summary>
    public class ScrollView : VisualElement
    {
        public ScrollView()
        {
        }
    }
}
