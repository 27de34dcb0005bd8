// Mirrors: UnityCsReference 2022.3 ModuleOverrides/com.unity.ui/Core/Style/StyleFloat.cs, StyleLength.cs,
// StyleColor.cs and StyleEnum.cs (constructors from a value, value, implicit conversions from a value).
// Written for the .NET stand-in; the StyleKeyword forms are left out.
using System;

namespace UnityEngine.UIElements
{
    public struct StyleFloat
    {
        public StyleFloat(float v) { value = v; }
        public float value { get; set; }
        public static implicit operator StyleFloat(float v) => new StyleFloat(v);
    }

    public struct StyleLength
    {
        public StyleLength(float v) : this(new Length(v)) {}
        public StyleLength(Length v) { value = v; }
        public Length value { get; set; }
        public static implicit operator StyleLength(float v) => new StyleLength(v);
        public static implicit operator StyleLength(Length v) => new StyleLength(v);
    }

    public struct StyleColor
    {
        public StyleColor(Color v) { value = v; }
        public Color value { get; set; }
        public static implicit operator StyleColor(Color v) => new StyleColor(v);
    }

    public struct StyleEnum<T> where T : struct, IConvertible
    {
        public StyleEnum(T v) { value = v; }
        public T value { get; set; }
        public static implicit operator StyleEnum<T>(T v) => new StyleEnum<T>(v);
    }
}
