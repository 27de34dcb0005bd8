// A graph of generations against impact speed for several materials, drawn with Painter2D.
using System.Collections.Generic;
using RealtimeDestruction.Core;
using UnityEngine;
using UnityEngine.UIElements;

namespace RealtimeDestruction.Editor
{
    /// <summary>
    /// Draws one step line per material: the generations its drop-test impact gets (<see cref="ResponseCurve"/>)
    /// from 0 to <see cref="MaxSpeed"/> m/s, generations up the vertical axis (0 at the bottom, the largest
    /// MaxGenerations of the materials at the top), plus a vertical marker at <see cref="MarkerSpeed"/>. Line i has
    /// colour <see cref="ColorOf"/>(i). Call <see cref="SetCurves"/> when the materials change.
    /// </summary>
    public sealed class ResponseCurveGraph : VisualElement
    {
        /// <summary>Samples per curve.</summary>
        public const int Samples = 121;

        static readonly Color[] s_Palette =
        {
            new Color(0.30f, 0.69f, 0.96f, 1f),
            new Color(0.96f, 0.62f, 0.26f, 1f),
            new Color(0.52f, 0.85f, 0.40f, 1f),
            new Color(0.92f, 0.40f, 0.48f, 1f),
            new Color(0.75f, 0.58f, 0.95f, 1f),
            new Color(0.95f, 0.86f, 0.35f, 1f),
        };

        readonly List<List<ResponsePoint>> m_Curves = new List<List<ResponsePoint>>();
        int m_TopGenerations = 1;

        public ResponseCurveGraph()
        {
            style.height = 150f;
            style.flexGrow = 0f;
            generateVisualContent = Draw;
        }

        /// <summary>Right end of the speed axis (m/s).</summary>
        public float MaxSpeed { get; private set; } = 20f;

        /// <summary>Speed (m/s) of the marker line; not drawn outside [0, <see cref="MaxSpeed"/>].</summary>
        public float MarkerSpeed { get; private set; }

        /// <summary>Generations at the top of the graph.</summary>
        public int TopGenerations => m_TopGenerations;

        /// <summary>The colour of curve <paramref name="index"/> (the palette repeats after six).</summary>
        public static Color ColorOf(int index) => s_Palette[((index % s_Palette.Length) + s_Palette.Length) % s_Palette.Length];

        /// <summary>Recomputes the curves of <paramref name="materials"/> up to <paramref name="maxSpeed"/> m/s
        /// (at least 0.1) and repaints.</summary>
        public void SetCurves(IReadOnlyList<DestructionProperties> materials, float maxSpeed, float markerSpeed)
        {
            MaxSpeed = maxSpeed > 0.1f ? maxSpeed : 0.1f;
            MarkerSpeed = markerSpeed;
            m_TopGenerations = 1;
            while (m_Curves.Count < materials.Count)
                m_Curves.Add(new List<ResponsePoint>());
            m_Curves.RemoveRange(materials.Count, m_Curves.Count - materials.Count);
            for (int i = 0; i < materials.Count; i++)
            {
                ResponseCurve.Sample(materials[i], MaxSpeed, Samples, m_Curves[i]);
                int top = Mathf.Clamp(materials[i].MaxGenerations, 1, DestructionProperties.MaxGenerationsLimit);
                if (top > m_TopGenerations)
                    m_TopGenerations = top;
            }
            MarkDirtyRepaint();
        }

        void Draw(MeshGenerationContext context)
        {
            Rect r = contentRect;
            if (r.width < 4f || r.height < 4f)
                return;
            Painter2D painter = context.painter2D;
            const float margin = 4f;
            float left = margin, right = r.width - margin, top = margin, bottom = r.height - margin;

            // Axes, and one faint line per generation.
            painter.lineWidth = 1f;
            painter.strokeColor = new Color(0.5f, 0.5f, 0.5f, 0.35f);
            for (int g = 1; g <= m_TopGenerations; g++)
            {
                float y = Y(g, top, bottom);
                painter.BeginPath();
                painter.MoveTo(new Vector2(left, y));
                painter.LineTo(new Vector2(right, y));
                painter.Stroke();
            }
            painter.strokeColor = new Color(0.6f, 0.6f, 0.6f, 1f);
            painter.BeginPath();
            painter.MoveTo(new Vector2(left, top));
            painter.LineTo(new Vector2(left, bottom));
            painter.LineTo(new Vector2(right, bottom));
            painter.Stroke();

            if (MarkerSpeed >= 0f && MarkerSpeed <= MaxSpeed)
            {
                float x = X(MarkerSpeed, left, right);
                painter.strokeColor = new Color(1f, 1f, 1f, 0.6f);
                painter.BeginPath();
                painter.MoveTo(new Vector2(x, top));
                painter.LineTo(new Vector2(x, bottom));
                painter.Stroke();
            }

            painter.lineWidth = 2f;
            for (int c = 0; c < m_Curves.Count; c++)
            {
                List<ResponsePoint> curve = m_Curves[c];
                if (curve.Count == 0)
                    continue;
                painter.strokeColor = ColorOf(c);
                painter.BeginPath();
                // Offset each curve by a pixel so equal curves stay visible side by side.
                float offset = c * 1.5f;
                float previousY = Y(curve[0].Generations, top, bottom) - offset;
                painter.MoveTo(new Vector2(X(curve[0].Speed, left, right), previousY));
                for (int i = 1; i < curve.Count; i++)
                {
                    float x = X(curve[i].Speed, left, right);
                    float y = Y(curve[i].Generations, top, bottom) - offset;
                    painter.LineTo(new Vector2(x, previousY)); // a step: generations are whole numbers
                    painter.LineTo(new Vector2(x, y));
                    previousY = y;
                }
                painter.Stroke();
            }
        }

        float X(float speed, float left, float right) => left + (right - left) * Mathf.Clamp01(speed / MaxSpeed);

        float Y(int generations, float top, float bottom) =>
            bottom - (bottom - top) * Mathf.Clamp01(generations / (float)m_TopGenerations);
    }
}
