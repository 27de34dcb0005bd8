// A one-line progress bar on stderr, drawn only when stderr is a terminal.
using System;
using System.IO;

namespace RealtimeDestruction.Shatter
{
    /// <summary>
    /// Redraws <c>[#####.....]  50% step</c> in place with a carriage return. Disabled (every call a no-op) when
    /// the output is not a terminal, so logs and pipes get no control characters. Not thread-safe.
    /// </summary>
    public sealed class ProgressBar : IDisposable
    {
        const int k_Width = 30;
        readonly TextWriter m_Writer;
        readonly bool m_Enabled;
        int m_LastLength;
        bool m_Drawn;

        public ProgressBar(TextWriter writer, bool enabled)
        {
            m_Writer = writer;
            m_Enabled = enabled;
        }

        /// <summary>Shows <paramref name="fraction"/> (clamped to 0..1) done, with the current step's name.</summary>
        public void Report(double fraction, string step)
        {
            if (!m_Enabled)
                return;
            fraction = Math.Clamp(double.IsNaN(fraction) ? 0.0 : fraction, 0.0, 1.0);
            int filled = (int)Math.Round(fraction * k_Width);
            string line = "[" + new string('#', filled) + new string('.', k_Width - filled) + "] " +
                          ((int)Math.Round(fraction * 100)).ToString().PadLeft(3) + "% " + step;
            string padding = line.Length < m_LastLength ? new string(' ', m_LastLength - line.Length) : "";
            m_Writer.Write("\r" + line + padding);
            m_Writer.Flush();
            m_LastLength = line.Length;
            m_Drawn = true;
        }

        /// <summary>Erases the bar, leaving the cursor at the start of an empty line.</summary>
        public void Finish()
        {
            if (!m_Enabled || !m_Drawn)
                return;
            m_Writer.Write("\r" + new string(' ', m_LastLength) + "\r");
            m_Writer.Flush();
            m_Drawn = false;
        }

        public void Dispose() => Finish();
    }
}
