// Mirrors: UnityCsReference 2022.3 Runtime/Export/Graphics/Graphics.cs (Graphics.Blit(Texture, RenderTexture)).
// Written for the .NET stand-in: there is no GPU, so Blit throws NotSupportedException.
using System;

namespace UnityEngine
{
    /// <summary>Low-level drawing.</summary>
    public partial class Graphics
    {
        public static void Blit(Texture source, RenderTexture dest) =>
            throw new NotSupportedException("Graphics.Blit draws on the GPU; there is none in the .NET stand-ins.");
    }
}
