// The ladder's log-log plot, drawn with ScottPlot: ms against triangles, one line per benchmark.
using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using ScottPlot;
using ScottPlot.TickGenerators;

namespace RealtimeDestruction.BenchmarkReport
{
    internal static class Plotter
    {
        /// <summary>Plots log10 of both axes with decade ticks labelled in plain numbers (ScottPlot's log-scale recipe).</summary>
        public static void Draw(List<LadderRow> rows, string png)
        {
            var plot = new Plot();
            AddLine(plot, rows.Where(r => r.Method == "OneCut").ToList(), "one cut", Colors.SteelBlue, MarkerShape.FilledCircle);
            AddLine(plot, rows.Where(r => r.Method == "Fracture32").ToList(), "32 pieces (5 generations)", Colors.OrangeRed, MarkerShape.FilledSquare);

            plot.Axes.Bottom.TickGenerator = LogTicks(FormatTriangles);
            plot.Axes.Left.TickGenerator = LogTicks(FormatMs);
            plot.Grid.MajorLineColor = Colors.Black.WithOpacity(0.15);
            plot.Grid.MinorLineColor = Colors.Black.WithOpacity(0.05);
            plot.Grid.MinorLineWidth = 1;

            plot.Title("Realtime Destruction: time against triangles (icosphere ladder, log-log)");
            plot.XLabel("triangles");
            plot.YLabel("ms per operation");
            plot.Legend.IsVisible = true;
            plot.Legend.Alignment = Alignment.UpperLeft;
            plot.Axes.Margins(0.08, 0.12);
            plot.SavePng(png, 1000, 640);
        }

        static void AddLine(Plot plot, List<LadderRow> rows, string label, Color color, MarkerShape marker)
        {
            if (rows.Count == 0)
                return;
            double[] xs = rows.Select(r => Math.Log10(r.Triangles)).ToArray();
            double[] ys = rows.Select(r => Math.Log10(r.MeanMs)).ToArray();
            var scatter = plot.Add.Scatter(xs, ys);
            scatter.LegendText = label;
            scatter.Color = color;
            scatter.LineWidth = 2;
            scatter.MarkerSize = 8;
            scatter.MarkerShape = marker;
        }

        static NumericAutomatic LogTicks(Func<double, string> format)
        {
            return new NumericAutomatic
            {
                MinorTickGenerator = new LogMinorTickGenerator(),
                IntegerTicksOnly = true,
                LabelFormatter = format,
            };
        }

        static string FormatTriangles(double log10)
        {
            double v = Math.Pow(10, log10);
            if (v >= 1e6) return (v / 1e6).ToString("0.#", CultureInfo.InvariantCulture) + "M";
            if (v >= 1e3) return (v / 1e3).ToString("0.#", CultureInfo.InvariantCulture) + "k";
            return v.ToString("0", CultureInfo.InvariantCulture);
        }

        static string FormatMs(double log10)
        {
            double v = Math.Pow(10, log10);
            return v >= 1 ? v.ToString("N0", CultureInfo.InvariantCulture) : v.ToString("0.###", CultureInfo.InvariantCulture);
        }
    }
}
