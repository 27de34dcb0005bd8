// Stand-in only: no Unity counterpart file. Records what the UnityEngine.Debug stand-in logs, so .NET tests can check
// that code logged no error (in Unity: Application.logMessageReceived, or LogAssert in the Test Framework).
using System;
using System.Collections.Generic;

namespace UnityStandIns
{
    /// <summary>Every message logged through UnityEngine.Debug since the last <see cref="Clear"/>. Thread-safe.</summary>
    public static class StandInLog
    {
        public enum Level
        {
            Log,
            Warning,
            Error,
            Exception,
        }

        /// <summary>One logged message.</summary>
        public readonly struct Entry
        {
            public readonly Level Level;
            public readonly string Message;

            public Entry(Level level, string message)
            {
                Level = level;
                Message = message;
            }

            public override string ToString() => Level + ": " + Message;
        }

        static readonly List<Entry> s_Entries = new List<Entry>();

        internal static void Write(Level level, object message, UnityEngine.Object context)
        {
            string text = (message == null ? "Null" : message.ToString()) +
                          ((object)context != null ? " (context: " + context.name + ")" : "");
            lock (s_Entries)
                s_Entries.Add(new Entry(level, text));
            Console.Error.WriteLine("[" + level + "] " + text);
        }

        /// <summary>A copy of the messages logged so far.</summary>
        public static IReadOnlyList<Entry> Entries
        {
            get
            {
                lock (s_Entries)
                    return s_Entries.ToArray();
            }
        }

        /// <summary>Forgets every message.</summary>
        public static void Clear()
        {
            lock (s_Entries)
                s_Entries.Clear();
        }
    }
}
