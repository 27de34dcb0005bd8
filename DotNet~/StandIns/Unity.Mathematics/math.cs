// Mirrors Unity.Mathematics src/Unity.Mathematics/math.cs (members used by the package only).
// Each function keeps the real numeric definition (same operations in the same order), so results
// are bit-identical to the C# path of the real library.
using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>Static math functions and constants (stand-in for Unity.Mathematics.math).</summary>
    public static partial class math
    {
        /// <summary>Extrinsic rotation order of Euler angles.</summary>
        public enum RotationOrder : byte
        {
            XYZ,
            XZY,
            YXZ,
            YZX,
            ZXY,
            ZYX,
            Default = ZXY
        };

        /// <summary>Single precision pi: (float)3.14159265358979323846.</summary>
        public const float PI = (float)3.14159265358979323846;

        /// <summary>Smallest positive e for which 1.0f + e != 1.0f.</summary>
        public const float EPSILON = 1.1920928955078125e-7f;

        /// <summary>Smallest positive normal float.</summary>
        public const float FLT_MIN_NORMAL = 1.175494351e-38F;

        /// <summary>Positive infinity.</summary>
        public const float INFINITY = Single.PositiveInfinity;

        // ---- bit reinterpretation -------------------------------------------------------------

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int asint(float x) { return BitConverter.SingleToInt32Bits(x); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint asuint(float x) { return unchecked((uint)BitConverter.SingleToInt32Bits(x)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static uint3 asuint(float3 x) { return new uint3(asuint(x.x), asuint(x.y), asuint(x.z)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float asfloat(uint x) { return BitConverter.Int32BitsToSingle(unchecked((int)x)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 asfloat(uint3 x) { return new float3(asfloat(x.x), asfloat(x.y), asfloat(x.z)); }

        // ---- classification -------------------------------------------------------------------

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool isfinite(float x) { return abs(x) < float.PositiveInfinity; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 isfinite(float3 x) { return abs(x) < float.PositiveInfinity; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool isnan(float x) { return (asuint(x) & 0x7FFFFFFF) > 0x7F800000; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool3 isnan(float3 x) { return new bool3(isnan(x.x), isnan(x.y), isnan(x.z)); }

        // ---- min / max / clamp ----------------------------------------------------------------

        // int overloads: math.cs "min(int x, int y)", "max(int x, int y)", "clamp(int ...)", "abs(int x)".
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int min(int x, int y) { return x < y ? x : y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int max(int x, int y) { return x > y ? x : y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int clamp(int valueToClamp, int lowerBound, int upperBound) { return max(lowerBound, min(upperBound, valueToClamp)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int abs(int x) { return max(-x, x); }
        // double overloads: math.cs "min(double x, double y)", "max(double x, double y)", "abs(double x)", "clamp(double ...)".
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double min(double x, double y) { return double.IsNaN(y) || x < y ? x : y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double max(double x, double y) { return double.IsNaN(y) || x > y ? x : y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double clamp(double valueToClamp, double lowerBound, double upperBound) { return max(lowerBound, min(upperBound, valueToClamp)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static double abs(double x) { return System.BitConverter.Int64BitsToDouble(System.BitConverter.DoubleToInt64Bits(x) & 0x7FFFFFFFFFFFFFFF); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float min(float x, float y) { return float.IsNaN(y) || x < y ? x : y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 min(float2 x, float2 y) { return new float2(min(x.x, y.x), min(x.y, y.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 min(float3 x, float3 y) { return new float3(min(x.x, y.x), min(x.y, y.y), min(x.z, y.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 min(float4 x, float4 y) { return new float4(min(x.x, y.x), min(x.y, y.y), min(x.z, y.z), min(x.w, y.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float max(float x, float y) { return float.IsNaN(y) || x > y ? x : y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 max(float2 x, float2 y) { return new float2(max(x.x, y.x), max(x.y, y.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 max(float3 x, float3 y) { return new float3(max(x.x, y.x), max(x.y, y.y), max(x.z, y.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 max(float4 x, float4 y) { return new float4(max(x.x, y.x), max(x.y, y.y), max(x.z, y.z), max(x.w, y.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float clamp(float valueToClamp, float lowerBound, float upperBound) { return max(lowerBound, min(upperBound, valueToClamp)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 clamp(float2 valueToClamp, float2 lowerBound, float2 upperBound) { return max(lowerBound, min(upperBound, valueToClamp)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 clamp(float3 valueToClamp, float3 lowerBound, float3 upperBound) { return max(lowerBound, min(upperBound, valueToClamp)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 clamp(float4 valueToClamp, float4 lowerBound, float4 upperBound) { return max(lowerBound, min(upperBound, valueToClamp)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float saturate(float x) { return clamp(x, 0.0f, 1.0f); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 saturate(float2 x) { return clamp(x, new float2(0.0f), new float2(1.0f)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 saturate(float3 x) { return clamp(x, new float3(0.0f), new float3(1.0f)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 saturate(float4 x) { return clamp(x, new float4(0.0f), new float4(1.0f)); }

        // ---- abs / sign -----------------------------------------------------------------------

        // abs clears the sign bit (asfloat(asuint(x) & 0x7FFFFFFF)).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float abs(float x) { return asfloat(asuint(x) & 0x7FFFFFFFu); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 abs(float2 x) { return new float2(abs(x.x), abs(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 abs(float3 x) { return new float3(abs(x.x), abs(x.y), abs(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 abs(float4 x) { return new float4(abs(x.x), abs(x.y), abs(x.z), abs(x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float sign(float x) { return (x > 0.0f ? 1.0f : 0.0f) - (x < 0.0f ? 1.0f : 0.0f); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 sign(float2 x) { return new float2(sign(x.x), sign(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 sign(float3 x) { return new float3(sign(x.x), sign(x.y), sign(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 sign(float4 x) { return new float4(sign(x.x), sign(x.y), sign(x.z), sign(x.w)); }

        // ---- interpolation --------------------------------------------------------------------

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float lerp(float start, float end, float t) { return start + t * (end - start); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 lerp(float2 start, float2 end, float t) { return start + t * (end - start); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 lerp(float3 start, float3 end, float t) { return start + t * (end - start); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 lerp(float4 start, float4 end, float t) { return start + t * (end - start); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float unlerp(float start, float end, float x) { return (x - start) / (end - start); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 unlerp(float2 start, float2 end, float2 x) { return (x - start) / (end - start); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 unlerp(float3 start, float3 end, float3 x) { return (x - start) / (end - start); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 unlerp(float4 start, float4 end, float4 x) { return (x - start) / (end - start); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float mad(float mulA, float mulB, float addC) { return mulA * mulB + addC; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 mad(float2 mulA, float2 mulB, float2 addC) { return mulA * mulB + addC; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 mad(float3 mulA, float3 mulB, float3 addC) { return mulA * mulB + addC; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 mad(float4 mulA, float4 mulB, float4 addC) { return mulA * mulB + addC; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float square(float x) { return x * x; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 square(float2 x) { return x * x; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 square(float3 x) { return x * x; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 square(float4 x) { return x * x; }

        // ---- select ---------------------------------------------------------------------------

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float select(float falseValue, float trueValue, bool test) { return test ? trueValue : falseValue; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 select(float2 falseValue, float2 trueValue, bool test) { return test ? trueValue : falseValue; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 select(float3 falseValue, float3 trueValue, bool test) { return test ? trueValue : falseValue; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 select(float4 falseValue, float4 trueValue, bool test) { return test ? trueValue : falseValue; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 select(float3 falseValue, float3 trueValue, bool3 test)
        {
            return new float3(test.x ? trueValue.x : falseValue.x, test.y ? trueValue.y : falseValue.y, test.z ? trueValue.z : falseValue.z);
        }

        // ---- rounding -------------------------------------------------------------------------

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float floor(float x) { return (float)Math.Floor((float)x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 floor(float2 x) { return new float2(floor(x.x), floor(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 floor(float3 x) { return new float3(floor(x.x), floor(x.y), floor(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 floor(float4 x) { return new float4(floor(x.x), floor(x.y), floor(x.z), floor(x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float ceil(float x) { return (float)Math.Ceiling((float)x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 ceil(float2 x) { return new float2(ceil(x.x), ceil(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 ceil(float3 x) { return new float3(ceil(x.x), ceil(x.y), ceil(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 ceil(float4 x) { return new float4(ceil(x.x), ceil(x.y), ceil(x.z), ceil(x.w)); }

        // Math.Round(double): round half to even, as the real one.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float round(float x) { return (float)Math.Round((float)x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 round(float2 x) { return new float2(round(x.x), round(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 round(float3 x) { return new float3(round(x.x), round(x.y), round(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 round(float4 x) { return new float4(round(x.x), round(x.y), round(x.z), round(x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float frac(float x) { return x - floor(x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 frac(float2 x) { return x - floor(x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 frac(float3 x) { return x - floor(x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 frac(float4 x) { return x - floor(x); }

        // ---- powers, roots, transcendental ----------------------------------------------------
        // The real C# path evaluates each of these in double through System.Math and rounds to float.

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float sqrt(float x) { return (float)Math.Sqrt((float)x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 sqrt(float2 x) { return new float2(sqrt(x.x), sqrt(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 sqrt(float3 x) { return new float3(sqrt(x.x), sqrt(x.y), sqrt(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 sqrt(float4 x) { return new float4(sqrt(x.x), sqrt(x.y), sqrt(x.z), sqrt(x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float rsqrt(float x) { return 1.0f / sqrt(x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 rsqrt(float2 x) { return 1.0f / sqrt(x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 rsqrt(float3 x) { return 1.0f / sqrt(x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 rsqrt(float4 x) { return 1.0f / sqrt(x); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float sin(float x) { return (float)Math.Sin((float)x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 sin(float2 x) { return new float2(sin(x.x), sin(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 sin(float3 x) { return new float3(sin(x.x), sin(x.y), sin(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 sin(float4 x) { return new float4(sin(x.x), sin(x.y), sin(x.z), sin(x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float cos(float x) { return (float)Math.Cos(x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 cos(float2 x) { return new float2(cos(x.x), cos(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 cos(float3 x) { return new float3(cos(x.x), cos(x.y), cos(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 cos(float4 x) { return new float4(cos(x.x), cos(x.y), cos(x.z), cos(x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void sincos(float x, out float s, out float c) { s = sin(x); c = cos(x); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float acos(float x) { return (float)Math.Acos((float)x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 acos(float2 x) { return new float2(acos(x.x), acos(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 acos(float3 x) { return new float3(acos(x.x), acos(x.y), acos(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 acos(float4 x) { return new float4(acos(x.x), acos(x.y), acos(x.z), acos(x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float atan2(float y, float x) { return (float)Math.Atan2(y, x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 atan2(float2 y, float2 x) { return new float2(atan2(y.x, x.x), atan2(y.y, x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 atan2(float3 y, float3 x) { return new float3(atan2(y.x, x.x), atan2(y.y, x.y), atan2(y.z, x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 atan2(float4 y, float4 x) { return new float4(atan2(y.x, x.x), atan2(y.y, x.y), atan2(y.z, x.z), atan2(y.w, x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float exp(float x) { return (float)Math.Exp((float)x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 exp(float2 x) { return new float2(exp(x.x), exp(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 exp(float3 x) { return new float3(exp(x.x), exp(x.y), exp(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 exp(float4 x) { return new float4(exp(x.x), exp(x.y), exp(x.z), exp(x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float pow(float x, float y) { return (float)Math.Pow((float)x, (float)y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 pow(float2 x, float2 y) { return new float2(pow(x.x, y.x), pow(x.y, y.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 pow(float3 x, float3 y) { return new float3(pow(x.x, y.x), pow(x.y, y.y), pow(x.z, y.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 pow(float4 x, float4 y) { return new float4(pow(x.x, y.x), pow(x.y, y.y), pow(x.z, y.z), pow(x.w, y.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float log(float x) { return (float)Math.Log((float)x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 log(float2 x) { return new float2(log(x.x), log(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 log(float3 x) { return new float3(log(x.x), log(x.y), log(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 log(float4 x) { return new float4(log(x.x), log(x.y), log(x.z), log(x.w)); }

        // Real definition: System.Math.Log(x, 2.0) (change of base), not Math.Log2.
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float log2(float x) { return (float)Math.Log((float)x, 2.0f); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 log2(float2 x) { return new float2(log2(x.x), log2(x.y)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 log2(float3 x) { return new float3(log2(x.x), log2(x.y), log2(x.z)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 log2(float4 x) { return new float4(log2(x.x), log2(x.y), log2(x.z), log2(x.w)); }

        /// <summary>The number of trailing zero bits of x, 64 for 0 (math.cs: <c>public static int tzcnt(ulong x)</c>);
        /// computed here by halving the search, an integer result the same whichever way it is found.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int tzcnt(ulong x)
        {
            if (x == 0UL)
                return 64;
            int n = 0;
            if ((x & 0xFFFFFFFFUL) == 0UL) { n += 32; x >>= 32; }
            if ((x & 0xFFFFUL) == 0UL) { n += 16; x >>= 16; }
            if ((x & 0xFFUL) == 0UL) { n += 8; x >>= 8; }
            if ((x & 0xFUL) == 0UL) { n += 4; x >>= 4; }
            if ((x & 0x3UL) == 0UL) { n += 2; x >>= 2; }
            if ((x & 0x1UL) == 0UL) n += 1;
            return n;
        }

        /// <summary>Smallest power of two greater than or equal to x (x - 1 with all lower bits smeared, plus 1).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static int ceilpow2(int x)
        {
            unchecked
            {
                int v = x - 1;
                v |= v >> 1;
                v |= v >> 2;
                v |= v >> 4;
                v |= v >> 8;
                v |= v >> 16;
                return v + 1;
            }
        }

        // ---- geometry -------------------------------------------------------------------------

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float dot(float x, float y) { return x * y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float dot(float2 x, float2 y) { return x.x * y.x + x.y * y.y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float dot(float3 x, float3 y) { return x.x * y.x + x.y * y.y + x.z * y.z; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float dot(float4 x, float4 y) { return x.x * y.x + x.y * y.y + x.z * y.z + x.w * y.w; }

        /// <summary>Cross product; componentwise equal to the real (x * y.yzx - x.yzx * y).yzx.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 cross(float3 x, float3 y)
        {
            return new float3(x.y * y.z - x.z * y.y,
                              x.z * y.x - x.x * y.z,
                              x.x * y.y - x.y * y.x);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float length(float x) { return abs(x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float length(float2 x) { return sqrt(dot(x, x)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float length(float3 x) { return sqrt(dot(x, x)); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float length(float4 x) { return sqrt(dot(x, x)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float lengthsq(float x) { return x * x; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float lengthsq(float2 x) { return dot(x, x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float lengthsq(float3 x) { return dot(x, x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float lengthsq(float4 x) { return dot(x, x); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float distance(float x, float y) { return abs(y - x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float distance(float2 x, float2 y) { return length(y - x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float distance(float3 x, float3 y) { return length(y - x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float distance(float4 x, float4 y) { return length(y - x); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float distancesq(float x, float y) { return (y - x) * (y - x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float distancesq(float2 x, float2 y) { return lengthsq(y - x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float distancesq(float3 x, float3 y) { return lengthsq(y - x); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float distancesq(float4 x, float4 y) { return lengthsq(y - x); }

        /// <summary>x * rsqrt(dot(x, x)); rsqrt(v) = 1.0f / sqrt(v).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 normalize(float2 x) { return rsqrt(dot(x, x)) * x; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 normalize(float3 x) { return rsqrt(dot(x, x)) * x; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 normalize(float4 x) { return rsqrt(dot(x, x)) * x; }

        /// <summary>normalize(x) when dot(x, x) &gt; FLT_MIN_NORMAL, otherwise defaultvalue.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float2 normalizesafe(float2 x, float2 defaultvalue = new float2())
        {
            float len = dot(x, x);
            return select(defaultvalue, x * rsqrt(len), len > FLT_MIN_NORMAL);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 normalizesafe(float3 x, float3 defaultvalue = new float3())
        {
            float len = dot(x, x);
            return select(defaultvalue, x * rsqrt(len), len > FLT_MIN_NORMAL);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float4 normalizesafe(float4 x, float4 defaultvalue = new float4())
        {
            float len = dot(x, x);
            return select(defaultvalue, x * rsqrt(len), len > FLT_MIN_NORMAL);
        }

        // ---- horizontal reductions ------------------------------------------------------------

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float cmin(float2 x) { return min(x.x, x.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float cmin(float3 x) { return min(min(x.x, x.y), x.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float cmin(float4 x) { return min(min(x.x, x.y), min(x.z, x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float cmax(float2 x) { return max(x.x, x.y); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float cmax(float3 x) { return max(max(x.x, x.y), x.z); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float cmax(float4 x) { return max(max(x.x, x.y), max(x.z, x.w)); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float csum(float2 x) { return x.x + x.y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float csum(float3 x) { return x.x + x.y + x.z; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float csum(float4 x) { return (x.x + x.y) + (x.z + x.w); }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool any(bool3 x) { return x.x || x.y || x.z; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool all(bool3 x) { return x.x && x.y && x.z; }

        // ---- private helpers ------------------------------------------------------------------

        // Wrapping dot product of a uint3 with three hash constants (csum(v * uint3(a, b, c))).
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        private static uint hash_dot(uint3 v, uint a, uint b, uint c)
        {
            unchecked { return v.x * a + v.y * b + v.z * c; }
        }
    }
}
