// Mirrors: UnityCsReference 2022.3 Runtime/Export/Math/Mathf.cs (Min, Max, Clamp, Clamp01, Round, Deg2Rad, Rad2Deg, PI).
// Written for the .NET stand-in; only the members the package uses.
using System;

namespace UnityEngine
{
    /// <summary>Float helpers.</summary>
    public partial struct Mathf
    {
        public const float PI = (float)Math.PI;
        public const float Deg2Rad = PI * 2F / 360F;
        public const float Rad2Deg = 1F / Deg2Rad;

        public static float Min(float a, float b) => a < b ? a : b;
        public static int Min(int a, int b) => a < b ? a : b;
        public static float Max(float a, float b) => a > b ? a : b;
        public static int Max(int a, int b) => a > b ? a : b;

        /// <summary>Rounds to the nearest integer, halves to even (System.Math.Round), as Unity's.</summary>
        public static float Round(float f) => (float)Math.Round(f);

        /// <summary>NaN is returned unchanged, as Unity's.</summary>
        public static float Clamp(float value, float min, float max)
        {
            if (value < min) value = min;
            else if (value > max) value = max;
            return value;
        }

        public static int Clamp(int value, int min, int max)
        {
            if (value < min) value = min;
            else if (value > max) value = max;
            return value;
        }

        public static float Clamp01(float value)
        {
            if (value < 0F) return 0F;
            if (value > 1F) return 1F;
            return value;
        }
    }
}
