// Mirrors: UnityCsReference 2022.3 Runtime/Export/SystemInfo/SystemInfo.bindings.cs (SystemInfo.graphicsDeviceType).
// Written for the .NET stand-in: always GraphicsDeviceType.Null, the value Unity reports with -nographics, since the
// stand-ins have no graphics device.
using UnityEngine.Rendering;

namespace UnityEngine
{
    /// <summary>What the device can do.</summary>
    public sealed class SystemInfo
    {
        public static GraphicsDeviceType graphicsDeviceType => GraphicsDeviceType.Null;
    }
}
