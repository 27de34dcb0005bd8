// The average colour of a pixel buffer, in linear light, and the cap tint it gives with a material's base colour.
using System;
using UnityEngine;

namespace RealtimeDestruction
{
    /// <summary>
    /// Pure colour arithmetic for the colour-sampled cap.
    /// <para>Linear vs gamma: 8-bit colour textures (and Unity's <see cref="Color"/> values in the Inspector and in
    /// Material.GetColor) are sRGB-encoded. Light mixes linearly, so the mean of a texture is taken in linear light:
    /// each sRGB byte is decoded (IEC 61966-2-1: c / 12.92 below 0.04045, else ((c + 0.055) / 1.055)^2.4), averaged,
    /// and re-encoded for use as a colour. A naive mean of the encoded bytes is darker: black and white pixels average
    /// to sRGB 0.5 (linear 0.214) instead of the correct sRGB 0.735 (linear 0.5). Alpha is never encoded and is averaged
    /// as it is. Textures holding linear data (not sRGB) are averaged without decoding.</para>
    /// <para>The cap colour is what a shader draws for "texture x base colour": both in linear light, multiplied, then
    /// sRGB-encoded again so it can be assigned to Material.color.</para>
    /// </summary>
    public static class ColorAverage
    {
        static readonly float[] s_SrgbToLinear = BuildTable();

        static float[] BuildTable()
        {
            var table = new float[256];
            for (int i = 0; i < 256; i++)
                table[i] = SrgbToLinear(i / 255f);
            return table;
        }

        /// <summary>sRGB-encoded value (0 to 1) to linear light; values outside [0, 1] are clamped.</summary>
        public static float SrgbToLinear(float encoded)
        {
            float c = Mathf.Clamp01(encoded);
            return c <= 0.04045f ? c / 12.92f : (float)Math.Pow((c + 0.055) / 1.055, 2.4);
        }

        /// <summary>Linear light (0 to 1) to sRGB-encoded; values outside [0, 1] are clamped.</summary>
        public static float LinearToSrgb(float linear)
        {
            float c = Mathf.Clamp01(linear);
            return c <= 0.0031308f ? c * 12.92f : (float)(1.055 * Math.Pow(c, 1.0 / 2.4) - 0.055);
        }

        /// <summary>The colour with r, g, b decoded from sRGB to linear (alpha unchanged).</summary>
        public static Color ToLinear(Color encoded) =>
            new Color(SrgbToLinear(encoded.r), SrgbToLinear(encoded.g), SrgbToLinear(encoded.b), encoded.a);

        /// <summary>The colour with r, g, b encoded from linear to sRGB (alpha unchanged).</summary>
        public static Color ToSrgb(Color linear) =>
            new Color(LinearToSrgb(linear.r), LinearToSrgb(linear.g), LinearToSrgb(linear.b), linear.a);

        /// <summary>
        /// Mean colour of <paramref name="pixels"/> in linear light (RGB linear, alpha averaged as stored). When
        /// <paramref name="srgb"/> is true the bytes are decoded from sRGB first (colour textures); false takes them as
        /// linear data. An empty buffer gives transparent black, flagged by returning false.
        /// </summary>
        public static bool TryMeanLinear(ReadOnlySpan<Color32> pixels, bool srgb, out Color meanLinear)
        {
            if (pixels.Length == 0)
            {
                meanLinear = new Color(0f, 0f, 0f, 0f);
                return false;
            }
            // Sums in double: 4096 x 4096 pixels of 1.0 stay exact.
            double r = 0, g = 0, b = 0, a = 0;
            for (int i = 0; i < pixels.Length; i++)
            {
                Color32 p = pixels[i];
                if (srgb)
                {
                    r += s_SrgbToLinear[p.r];
                    g += s_SrgbToLinear[p.g];
                    b += s_SrgbToLinear[p.b];
                }
                else
                {
                    r += p.r / 255.0;
                    g += p.g / 255.0;
                    b += p.b / 255.0;
                }
                a += p.a / 255.0;
            }
            double n = pixels.Length;
            meanLinear = new Color((float)(r / n), (float)(g / n), (float)(b / n), (float)(a / n));
            return true;
        }

        /// <summary>
        /// The cap colour, sRGB-encoded, of a material whose main texture has linear mean
        /// <paramref name="textureMeanLinear"/> and whose base colour is <paramref name="baseColor"/> (sRGB-encoded, as
        /// Material.GetColor returns it): encode(textureMeanLinear x decode(baseColor)), alpha multiplied.
        /// </summary>
        public static Color CapColor(Color textureMeanLinear, Color baseColor)
        {
            Color baseLinear = ToLinear(baseColor);
            var product = new Color(textureMeanLinear.r * baseLinear.r, textureMeanLinear.g * baseLinear.g,
                textureMeanLinear.b * baseLinear.b, textureMeanLinear.a * baseLinear.a);
            return ToSrgb(product);
        }
    }
}
