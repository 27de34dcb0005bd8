// Names of the material presets for tools, menus and the command line (managed code, not for Burst).
using System;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// Text for <see cref="MaterialPresetId"/>: the display name of each preset and the reverse look-up. Managed
    /// helpers (they use strings); call them from editor, runtime glue or tool code, never from a job.
    /// </summary>
    public static class MaterialPresetNames
    {
        /// <summary>The name of preset <paramref name="id"/> ("Glass", "Concrete", ...), or null for an id outside
        /// the enum.</summary>
        public static string NameOf(MaterialPresetId id)
        {
            switch (id)
            {
                case MaterialPresetId.Glass: return "Glass";
                case MaterialPresetId.Concrete: return "Concrete";
                case MaterialPresetId.Stone: return "Stone";
                case MaterialPresetId.Brick: return "Brick";
                case MaterialPresetId.Wood: return "Wood";
                case MaterialPresetId.Ice: return "Ice";
                case MaterialPresetId.Ceramic: return "Ceramic";
                default: return null;
            }
        }

        /// <summary>
        /// The preset whose name is <paramref name="name"/>, ignoring case and surrounding white space ("glass",
        /// " CONCRETE "). Only names are accepted: not numbers, not lists. False (and <see cref="MaterialPresetId.Glass"/>)
        /// for null, empty or unknown names.
        /// </summary>
        public static bool TryParse(string name, out MaterialPresetId id)
        {
            id = MaterialPresetId.Glass;
            if (name == null)
                return false;
            string trimmed = name.Trim();
            for (int i = 0; i < MaterialPresets.Count; i++)
            {
                var candidate = (MaterialPresetId)i;
                if (string.Equals(trimmed, NameOf(candidate), StringComparison.OrdinalIgnoreCase))
                {
                    id = candidate;
                    return true;
                }
            }
            return false;
        }
    }
}
