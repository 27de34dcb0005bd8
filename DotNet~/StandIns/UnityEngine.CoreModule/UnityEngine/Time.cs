// Mirrors: UnityCsReference 2022.3 Runtime/Export/Time/Time.bindings.cs (Time.time, fixedDeltaTime, frameCount).
// Written for the .NET stand-in: there is no player loop, so time and frameCount stay 0; fixedDeltaTime starts at
// Unity's default 0.02 s and can be set.
namespace UnityEngine
{
    /// <summary>The clock of the player loop.</summary>
    public class Time
    {
        static float s_FixedDeltaTime = 0.02F;

        public static float time => 0F;

        public static float fixedDeltaTime
        {
            get => s_FixedDeltaTime;
            set => s_FixedDeltaTime = value;
        }

        public static int frameCount => 0;
    }
}
