// Mirrors: UnityCsReference 2022.3 Runtime/Export/AssemblyInfo.cs (only the line that matters here:
// UnityEngine.CoreModule grants InternalsVisibleTo("Unity.Collections"), which com.unity.collections relies on
// to reach NativeArray<T>.m_Buffer / m_Safety).
using System.Runtime.CompilerServices;

[assembly: InternalsVisibleTo("Unity.Collections")]
