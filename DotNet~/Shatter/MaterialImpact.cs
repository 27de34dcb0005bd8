// --material NAME --speed M/S: a preset and the runtime's impact response decide the generations and the density.
using System;
using System.Collections.Generic;
using RealtimeDestruction.Core;

namespace RealtimeDestruction.Shatter
{
    /// <summary>What a preset hit at a speed does, through the same <see cref="ImpactResponse"/> the runtime uses.</summary>
    public struct MaterialOutcome
    {
        /// <summary>The preset's name in lower case ("glass").</summary>
        public string Preset;
        public DestructionProperties Properties;
        public ImpactInfo Impact;
        public ImpactDecision Decision;
    }

    /// <summary>The one place the tool touches the material presets and the impact response.</summary>
    public static class MaterialImpact
    {
        /// <summary>The preset names in lower case, in id order: glass, concrete, stone, ...</summary>
        public static string[] PresetNames()
        {
            var names = new List<string>(MaterialPresets.Count);
            for (int i = 0; i < MaterialPresets.Count; i++)
                names.Add(MaterialPresetNames.NameOf((MaterialPresetId)i).ToLowerInvariant());
            return names.ToArray();
        }

        public static bool IsPreset(string name) => MaterialPresetNames.TryParse(name, out _);

        /// <summary>
        /// The outcome of a solid of <paramref name="volume"/> (m^3) made of preset <paramref name="name"/> that
        /// hits a rigid surface at <paramref name="speed"/> m/s and stops within one physics step, as in the
        /// presets' drop test (<see cref="ImpactResponse.DropImpact(in DestructionProperties, float, float, float)"/>):
        /// force = density x volume x speed / <see cref="ImpactResponse.DropTestStep"/>.
        /// </summary>
        public static MaterialOutcome Evaluate(string name, float speed, double volume)
        {
            if (!MaterialPresetNames.TryParse(name, out MaterialPresetId id))
                throw new UsageException("unknown --material '" + name + "' (one of " + string.Join(", ", PresetNames()) + ")");
            DestructionProperties properties = MaterialPresets.Get(id);
            float mass = (float)(properties.Density * Math.Max(0.0, volume));
            ImpactInfo impact = ImpactInfo.FromImpulse(speed, mass * speed, ImpactResponse.DropTestStep);
            return new MaterialOutcome
            {
                Preset = MaterialPresetNames.NameOf(id).ToLowerInvariant(),
                Properties = properties,
                Impact = impact,
                Decision = ImpactResponse.Evaluate(properties, impact),
            };
        }
    }
}
