// Mirrors: needle-mirror/com.unity.burst Runtime/BurstCompileAttribute.cs (OptimizeFor, FloatMode, FloatPrecision,
// BurstCompileAttribute: 2 public constructors, 7 public properties). Attributes only; nothing is compiled here.
using System;

namespace Unity.Burst
{
    /// <summary>What Burst optimises a method for.</summary>
    public enum OptimizeFor
    {
        Default = 0,
        Performance = 1,
        Size = 2,
        FastCompilation = 3,
        Balanced = 4,
    }

    /// <summary>Floating-point math mode (Fast assumes no NaN/Infinity).</summary>
    public enum FloatMode
    {
        Default = 0,
        Strict = 1,
        Deterministic = 2,
        Fast = 3,
    }

    /// <summary>Floating-point precision of math functions.</summary>
    public enum FloatPrecision
    {
        Standard = 0,
        High = 1,
        Medium = 2,
        Low = 3,
    }

    /// <summary>Marks a job, static method or assembly for Burst compilation.</summary>
    [AttributeUsage(AttributeTargets.Class | AttributeTargets.Struct | AttributeTargets.Method | AttributeTargets.Assembly)]
    public class BurstCompileAttribute : Attribute
    {
        bool? m_CompileSynchronously;
        bool? m_Debug;
        bool? m_DisableSafetyChecks;
        bool? m_DisableDirectCall;

        public BurstCompileAttribute()
        {
        }

        public BurstCompileAttribute(FloatPrecision floatPrecision, FloatMode floatMode)
        {
            FloatMode = floatMode;
            FloatPrecision = floatPrecision;
        }

        public FloatMode FloatMode { get; set; }

        public FloatPrecision FloatPrecision { get; set; }

        public bool CompileSynchronously
        {
            get => m_CompileSynchronously ?? false;
            set => m_CompileSynchronously = value;
        }

        public bool Debug
        {
            get => m_Debug ?? false;
            set => m_Debug = value;
        }

        public bool DisableSafetyChecks
        {
            get => m_DisableSafetyChecks ?? false;
            set => m_DisableSafetyChecks = value;
        }

        public bool DisableDirectCall
        {
            get => m_DisableDirectCall ?? false;
            set => m_DisableDirectCall = value;
        }

        public OptimizeFor OptimizeFor { get; set; }
    }
}
