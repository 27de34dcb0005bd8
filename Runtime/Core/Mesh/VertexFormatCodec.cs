// The real-number vertex formats of a raw vertex buffer: their sizes and the encoding of one component.
using System;
using System.Diagnostics;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Reads and writes one component of a <see cref="VertexElementFormat"/> (float, half or normalized, little-endian,
    /// any alignment). Decoding then encoding gives back the same bytes for every format; encoding then decoding is
    /// exact for Float32 and within half a quantisation step for the others (Float16: 2^-11 relative; UNorm8: 1/510;
    /// SNorm8: 1/254; UNorm16: 1/131070; SNorm16: 1/65534), values outside a normalized format's range being clamped.
    /// A format outside the enum throws where collection checks are on (ENABLE_UNITY_COLLECTIONS_CHECKS: the Editor);
    /// where they are off, its size is 0, it decodes as 0 and encodes nothing.
    /// </summary>
    public static unsafe class VertexFormatCodec
    {
        /// <summary>Bytes of one component of <paramref name="format"/>.</summary>
        public static int ComponentSize(VertexElementFormat format)
        {
            switch (format)
            {
                case VertexElementFormat.Float32: return 4;
                case VertexElementFormat.Float16: return 2;
                case VertexElementFormat.UNorm8: return 1;
                case VertexElementFormat.SNorm8: return 1;
                case VertexElementFormat.UNorm16: return 2;
                case VertexElementFormat.SNorm16: return 2;
                default:
                    CheckFormat(format);
                    return 0;
            }
        }

        /// <summary>Reads one component of <paramref name="format"/> at <paramref name="p"/> (any alignment).</summary>
        public static float DecodeComponent(byte* p, VertexElementFormat format)
        {
            switch (format)
            {
                case VertexElementFormat.Float32:
                    return UnsafeUtility.ReadArrayElement<float>(p, 0);
                case VertexElementFormat.Float16:
                    return HalfToFloat(ReadUInt16(p));
                case VertexElementFormat.UNorm8:
                    return p[0] * (1f / 255f);
                case VertexElementFormat.SNorm8:
                    return math.max((sbyte)p[0] * (1f / 127f), -1f);
                case VertexElementFormat.UNorm16:
                    return ReadUInt16(p) * (1f / 65535f);
                case VertexElementFormat.SNorm16:
                    return math.max((short)ReadUInt16(p) * (1f / 32767f), -1f);
                default:
                    CheckFormat(format);
                    return 0f;
            }
        }

        /// <summary>Writes <paramref name="value"/> as one component of <paramref name="format"/> at <paramref name="p"/>:
        /// half precision rounds to nearest even (overflow to infinity); normalized formats clamp to their range and
        /// round to the nearest code (halves away from zero); NaN becomes 0 in normalized formats.</summary>
        public static void EncodeComponent(float value, VertexElementFormat format, byte* p)
        {
            switch (format)
            {
                case VertexElementFormat.Float32:
                    UnsafeUtility.WriteArrayElement(p, 0, value);
                    break;
                case VertexElementFormat.Float16:
                    WriteUInt16(p, FloatToHalf(value));
                    break;
                case VertexElementFormat.UNorm8:
                    p[0] = (byte)Quantize(value, 0f, 255f);
                    break;
                case VertexElementFormat.SNorm8:
                    p[0] = (byte)(sbyte)Quantize(value, -1f, 127f);
                    break;
                case VertexElementFormat.UNorm16:
                    WriteUInt16(p, (ushort)Quantize(value, 0f, 65535f));
                    break;
                case VertexElementFormat.SNorm16:
                    WriteUInt16(p, (ushort)(short)Quantize(value, -1f, 32767f));
                    break;
                default:
                    CheckFormat(format);
                    break;
            }
        }

        /// <summary>clamp(value, min, 1) x scale rounded to the nearest integer, halves away from zero; NaN gives 0.</summary>
        static int Quantize(float value, float min, float scale)
        {
            if (math.isnan(value))
                return 0;
            float scaled = math.clamp(value, min, 1f) * scale;
            return scaled >= 0f ? (int)(scaled + 0.5f) : -(int)(-scaled + 0.5f);
        }

        static ushort ReadUInt16(byte* p) => (ushort)(p[0] | (p[1] << 8));

        static void WriteUInt16(byte* p, ushort value)
        {
            p[0] = (byte)value;
            p[1] = (byte)(value >> 8);
        }

        /// <summary>The float of an IEEE 754 half (little-endian bits), subnormals, infinities and NaN included.</summary>
        public static float HalfToFloat(ushort half)
        {
            uint sign = (uint)(half & 0x8000) << 16;
            uint exponent = (uint)(half >> 10) & 0x1Fu;
            uint mantissa = half & 0x3FFu;
            if (exponent == 0)
            {
                float magnitude = mantissa * (1f / 16777216f); // mantissa x 2^-24
                return sign != 0 ? -magnitude : magnitude;
            }
            if (exponent == 31)
                return math.asfloat(sign | 0x7F800000u | (mantissa << 13));
            return math.asfloat(sign | ((exponent + 112u) << 23) | (mantissa << 13));
        }

        /// <summary>The IEEE 754 half nearest <paramref name="value"/> (ties to even): above 65519.99 becomes infinity,
        /// below 2^-25 becomes a signed zero, NaN stays NaN.</summary>
        public static ushort FloatToHalf(float value)
        {
            uint bits = math.asuint(value);
            uint sign = (bits >> 16) & 0x8000u;
            uint magnitude = bits & 0x7FFFFFFFu;
            if (magnitude >= 0x7F800000u) // infinity or NaN (keeps a quiet NaN)
                return (ushort)(sign | (magnitude > 0x7F800000u ? 0x7E00u : 0x7C00u));
            if (magnitude >= 0x477FF000u) // 65520 and above round to infinity
                return (ushort)(sign | 0x7C00u);
            if (magnitude < 0x38800000u) // below 2^-14: a half subnormal, mantissa = round(|value| x 2^24)
            {
                int shift = 126 - (int)(magnitude >> 23);
                if (shift > 24)
                    return (ushort)sign;
                uint full = (magnitude & 0x7FFFFFu) | 0x800000u;
                uint quotient = full >> shift;
                uint remainder = full & ((1u << shift) - 1u);
                uint halfway = 1u << (shift - 1);
                if (remainder > halfway || (remainder == halfway && (quotient & 1u) != 0))
                    quotient++;
                return (ushort)(sign | quotient);
            }
            uint rebiased = magnitude - 0x38000000u; // exponent 127 bias -> 15 bias
            uint rounded = rebiased + 0x0FFFu + ((rebiased >> 13) & 1u);
            return (ushort)(sign | (rounded >> 13));
        }

        [Conditional("ENABLE_UNITY_COLLECTIONS_CHECKS")]
        static void CheckFormat(VertexElementFormat format)
        {
            throw new ArgumentOutOfRangeException("format", "not a real-number vertex format");
        }
    }
}
