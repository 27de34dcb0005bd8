// Mirrors: UnityCsReference 2022.3 Runtime/Export/Debug/Debug.bindings.cs (Debug.Log, LogWarning, LogError with and
// without a context object, LogException with a context).
// Written for the .NET stand-in: messages go to standard error and to UnityStandIns.StandInLog, where tests can see
// what was logged (Unity's counterpart is Application.logMessageReceived).
using System;
using UnityStandIns;

namespace UnityEngine
{
    /// <summary>Logging to the console.</summary>
    public partial class Debug
    {
        public static void Log(object message) => StandInLog.Write(StandInLog.Level.Log, message, null);
        public static void LogWarning(object message) => StandInLog.Write(StandInLog.Level.Warning, message, null);
        public static void LogWarning(object message, Object context) => StandInLog.Write(StandInLog.Level.Warning, message, context);
        public static void LogError(object message) => StandInLog.Write(StandInLog.Level.Error, message, null);
        public static void LogError(object message, Object context) => StandInLog.Write(StandInLog.Level.Error, message, context);
        public static void LogException(Exception exception, Object context) => StandInLog.Write(StandInLog.Level.Exception, exception, context);
    }
}
