// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Style/Length.cs (LengthUnit; Length(float),
// Length(float, LengthUnit), Percent, value, unit).
// Written for the .NET stand-in; the auto/none keywords are left out.
namespace UnityEngine.UIElements
{
    public enum LengthUnit
    {
        Pixel,
        Percent,
    }

    /// <summary>A length in pixels or percent.</summary>
    public struct Length
    {
        public Length(float value) : this(value, LengthUnit.Pixel) {}

        public Length(float value, LengthUnit unit)
        {
            this.value = value;
            this.unit = unit;
        }

        public static Length Percent(float value) => new Length(value, LengthUnit.Percent);

        public float value { get; set; }
        public LengthUnit unit { get; set; }
    }
}
