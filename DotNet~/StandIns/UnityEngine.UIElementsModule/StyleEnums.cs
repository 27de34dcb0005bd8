// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/StyleEnums.cs (FlexDirection, whose values are
// External/Yoga/csharp/Facebook.Yoga/YogaFlexDirection.cs's).
// Written for the .NET stand-in.
namespace UnityEngine.UIElements
{
    public enum FlexDirection
    {
        Column = 0,
        ColumnReverse = 1,
        Row = 2,
        RowReverse = 3,
    }
}
