// The cap colour: the linear-light mean of a pixel buffer, and its product with a material's base colour.
using System;
using NUnit.Framework;
using UnityEngine;

namespace RealtimeDestruction.Tests.Runtime
{
    public class ColorAverageTests
    {
        [Test]
        public void SrgbCurve_MatchesIec61966()
        {
            Assert.That(ColorAverage.SrgbToLinear(0f), Is.EqualTo(0f));
            Assert.That(ColorAverage.SrgbToLinear(1f), Is.EqualTo(1f).Within(1e-6f));
            Assert.That(ColorAverage.SrgbToLinear(0.04045f), Is.EqualTo(0.04045f / 12.92f).Within(1e-7f), "linear segment");
            Assert.That(ColorAverage.SrgbToLinear(0.5f), Is.EqualTo(0.21404f).Within(1e-4f));
            Assert.That(ColorAverage.LinearToSrgb(0.5f), Is.EqualTo(0.73536f).Within(1e-4f));
            Assert.That(ColorAverage.SrgbToLinear(2f), Is.EqualTo(1f).Within(1e-6f), "clamped");
            for (int i = 0; i <= 255; i++)
            {
                float c = i / 255f;
                Assert.That(ColorAverage.LinearToSrgb(ColorAverage.SrgbToLinear(c)), Is.EqualTo(c).Within(1e-5f), "round trip " + i);
            }
        }

        [Test]
        public void MeanOfBlackAndWhite_IsHalfInLinearLight_NotHalfInSrgb()
        {
            var pixels = new[] { new Color32(0, 0, 0, 255), new Color32(255, 255, 255, 255) };
            Assert.That(ColorAverage.TryMeanLinear(pixels, true, out Color mean), Is.True);
            Assert.That(mean.r, Is.EqualTo(0.5f).Within(1e-6f), "linear mean");
            Assert.That(ColorAverage.ToSrgb(mean).g, Is.EqualTo(0.735f).Within(1e-3f), "as a colour: sRGB 0.735, lighter than the naive 0.5");
            Assert.That(mean.a, Is.EqualTo(1f));
        }

        [Test]
        public void MeanOfLinearData_IsThePlainMean()
        {
            var pixels = new[] { new Color32(0, 51, 255, 0), new Color32(255, 153, 255, 255) };
            Assert.That(ColorAverage.TryMeanLinear(pixels, false, out Color mean), Is.True);
            Assert.That(mean.r, Is.EqualTo(0.5f).Within(1e-6f));
            Assert.That(mean.g, Is.EqualTo(0.4f).Within(1e-6f));
            Assert.That(mean.b, Is.EqualTo(1f).Within(1e-6f));
            Assert.That(mean.a, Is.EqualTo(0.5f).Within(1e-6f), "alpha is averaged as stored");
        }

        [Test]
        public void MeanOfAUniformImage_IsThatColour()
        {
            var pixels = new Color32[64 * 64];
            for (int i = 0; i < pixels.Length; i++)
                pixels[i] = new Color32(200, 100, 50, 255);
            Assert.That(ColorAverage.TryMeanLinear(pixels, true, out Color mean), Is.True);
            Color encoded = ColorAverage.ToSrgb(mean);
            Assert.That(encoded.r, Is.EqualTo(200f / 255f).Within(1e-5f));
            Assert.That(encoded.g, Is.EqualTo(100f / 255f).Within(1e-5f));
            Assert.That(encoded.b, Is.EqualTo(50f / 255f).Within(1e-5f));
        }

        [Test]
        public void EmptyBuffer_IsReported()
        {
            Assert.That(ColorAverage.TryMeanLinear(ReadOnlySpan<Color32>.Empty, true, out Color mean), Is.False);
            Assert.That(mean.a, Is.EqualTo(0f));
        }

        [Test]
        public void CapColor_MultipliesTextureAndBaseColourInLinearLight()
        {
            // A white texture leaves the base colour as it is.
            Color baseColor = new Color(0.8f, 0.4f, 0.2f, 1f);
            Color same = ColorAverage.CapColor(Color.white, baseColor);
            Assert.That(same.r, Is.EqualTo(0.8f).Within(1e-5f));
            Assert.That(same.g, Is.EqualTo(0.4f).Within(1e-5f));
            Assert.That(same.b, Is.EqualTo(0.2f).Within(1e-5f));
            // A texture of linear mean 0.5 under a white base colour: sRGB 0.735.
            Color half = ColorAverage.CapColor(new Color(0.5f, 0.5f, 0.5f, 1f), Color.white);
            Assert.That(half.r, Is.EqualTo(0.735f).Within(1e-3f));
            // Under a mid-grey base (sRGB 0.5 = linear 0.214): linear 0.107 = sRGB 0.36.
            Color product = ColorAverage.CapColor(new Color(0.5f, 0.5f, 0.5f, 0.5f), new Color(0.5f, 0.5f, 0.5f, 0.5f));
            Assert.That(product.r, Is.EqualTo(ColorAverage.LinearToSrgb(0.5f * ColorAverage.SrgbToLinear(0.5f))).Within(1e-6f));
            Assert.That(product.a, Is.EqualTo(0.25f).Within(1e-6f), "alphas multiply");
        }
    }
}
