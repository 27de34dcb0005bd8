// Rules for package.json (Unity Manual "Package manifest", UNITY.md 2.1 and 7) and the files it points to.
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Text.RegularExpressions;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    /// <summary>
    /// Checks a package root's package.json: required and recommended fields, SemVer versions, the minimum Unity
    /// release, dependency minimums, samples, the "files" whitelist, and the README, CHANGELOG and LICENSE beside it.
    /// </summary>
    public static class PackageManifestChecks
    {
        public static readonly string[] KnownKeys =
        {
            "name", "version", "displayName", "description", "unity", "unityRelease", "dependencies", "keywords",
            "author", "license", "samples", "documentationUrl", "changelogUrl", "licensesUrl", "hideInEditor", "type",
            "files", "repository",
        };

        /// <summary>The lowest dependency versions the package supports (UNITY.md 7).</summary>
        public static readonly Dictionary<string, string> MinimumDependencies = new Dictionary<string, string>
        {
            { "com.unity.burst", "1.8.19" },
            { "com.unity.collections", "2.5.7" },
            { "com.unity.mathematics", "1.3.2" },
            { "com.unity.modules.physics", "1.0.0" },
        };

        /// <summary>Collections 2.5.7 needs 2022.3.20f1; nothing older can load the package.</summary>
        public const string MinimumUnity = "2022.3";
        public const string MinimumUnityRelease = "20f1";

        /// <summary>Packages the host project provides for testing; a package must not force them on its users.</summary>
        public static readonly string[] HostOnlyPackages = { "com.unity.test-framework", "com.unity.test-framework.performance" };

        // SemVer 2.0.0, from semver.org.
        static readonly Regex s_SemVer = new Regex(
            @"^(0|[1-9]\d*)\.(0|[1-9]\d*)\.(0|[1-9]\d*)" +
            @"(?:-((?:0|[1-9]\d*|\d*[a-zA-Z-][0-9a-zA-Z-]*)(?:\.(?:0|[1-9]\d*|\d*[a-zA-Z-][0-9a-zA-Z-]*))*))?" +
            @"(?:\+([0-9a-zA-Z-]+(?:\.[0-9a-zA-Z-]+)*))?$");

        static readonly Regex s_Name = new Regex(@"^[a-z0-9][a-z0-9-_]*(\.[a-z0-9][a-z0-9-_]*){2,}$");
        static readonly Regex s_UnityVersion = new Regex(@"^(\d{4})\.(\d+)$");
        static readonly Regex s_UnityRelease = new Regex(@"^(\d+)([abfp])(\d+)$");

        public static bool IsSemVer(string version)
        {
            return version != null && s_SemVer.IsMatch(version);
        }

        /// <summary>Compares the MAJOR.MINOR.PATCH parts of two SemVer strings (pre-release tags ignored).</summary>
        public static int CompareVersions(string a, string b)
        {
            int[] x = a.Split('-', '+')[0].Split('.').Select(int.Parse).ToArray();
            int[] y = b.Split('-', '+')[0].Split('.').Select(int.Parse).ToArray();
            for (int i = 0; i < 3; i++)
            {
                int c = x[i].CompareTo(y[i]);
                if (c != 0) return c;
            }
            return 0;
        }

        /// <summary>Every violation, as "package.json: what is wrong" (or the file concerned).</summary>
        public static List<string> Check(string root)
        {
            var violations = new List<string>();
            string path = Path.Combine(root, "package.json");
            if (!File.Exists(path))
            {
                violations.Add("package.json: missing");
                return violations;
            }
            JsonDocument doc;
            try
            {
                doc = JsonDocument.Parse(File.ReadAllText(path));
            }
            catch (JsonException e)
            {
                violations.Add("package.json: not valid JSON: " + e.Message);
                return violations;
            }
            using (doc)
            {
                JsonElement p = doc.RootElement;
                if (p.ValueKind != JsonValueKind.Object)
                {
                    violations.Add("package.json: the top level is not a JSON object");
                    return violations;
                }
                foreach (JsonProperty property in p.EnumerateObject().Where(x => !KnownKeys.Contains(x.Name)))
                {
                    violations.Add("package.json: unknown key '" + property.Name + "'");
                }

                string name = ReadString(p, "name", true, violations);
                if (name != null && (!s_Name.IsMatch(name) || name.Length > 214 || name.StartsWith("com.unity.", StringComparison.Ordinal)))
                {
                    violations.Add("package.json: name '" + name + "' is not a lowercase reverse-domain name of our own");
                }
                string version = ReadString(p, "version", true, violations);
                if (version != null && !IsSemVer(version)) violations.Add("package.json: version '" + version + "' is not SemVer");
                ReadString(p, "displayName", true, violations);
                ReadString(p, "description", true, violations);
                CheckUnity(p, violations);
                CheckDependencies(p, violations);
                CheckLicense(root, p, violations);
                CheckSamples(root, p, violations);
                CheckFiles(root, p, violations);
                CheckAuthor(p, violations);
            }

            CheckChangelog(root, violations);
            if (!File.Exists(Path.Combine(root, "README.md"))) violations.Add("README.md: missing");
            return violations;
        }

        static string ReadString(JsonElement p, string key, bool required, List<string> violations)
        {
            if (!p.TryGetProperty(key, out JsonElement value))
            {
                if (required) violations.Add("package.json: '" + key + "' is missing");
                return null;
            }
            if (value.ValueKind != JsonValueKind.String || value.GetString().Trim().Length == 0)
            {
                violations.Add("package.json: '" + key + "' must be a non-empty string");
                return null;
            }
            return value.GetString();
        }

        static void CheckUnity(JsonElement p, List<string> violations)
        {
            string unity = ReadString(p, "unity", true, violations);
            string release = ReadString(p, "unityRelease", false, violations);
            if (unity == null) return;
            Match u = s_UnityVersion.Match(unity);
            if (!u.Success)
            {
                violations.Add("package.json: unity '" + unity + "' is not MAJOR.MINOR");
                return;
            }
            Match m = s_UnityVersion.Match(MinimumUnity);
            int major = int.Parse(u.Groups[1].Value), minor = int.Parse(u.Groups[2].Value);
            int minMajor = int.Parse(m.Groups[1].Value), minMinor = int.Parse(m.Groups[2].Value);
            if (major < minMajor || (major == minMajor && minor < minMinor))
            {
                violations.Add("package.json: unity " + unity + " is older than " + MinimumUnity + ", which Collections 2.5.7 needs");
                return;
            }
            if (release != null && !s_UnityRelease.IsMatch(release))
            {
                violations.Add("package.json: unityRelease '" + release + "' is not like 20f1");
                return;
            }
            if (major == minMajor && minor == minMinor)
            {
                int patch = release == null ? 0 : int.Parse(s_UnityRelease.Match(release).Groups[1].Value);
                int minPatch = int.Parse(s_UnityRelease.Match(MinimumUnityRelease).Groups[1].Value);
                if (patch < minPatch)
                {
                    violations.Add("package.json: Unity " + unity + "." + (release ?? "0") + " is older than " +
                                   MinimumUnity + "." + MinimumUnityRelease + ", which Collections 2.5.7 needs");
                }
            }
        }

        static void CheckDependencies(JsonElement p, List<string> violations)
        {
            if (!p.TryGetProperty("dependencies", out JsonElement deps) || deps.ValueKind != JsonValueKind.Object)
            {
                violations.Add("package.json: 'dependencies' must be an object");
                return;
            }
            var declared = new Dictionary<string, string>(StringComparer.Ordinal);
            foreach (JsonProperty dep in deps.EnumerateObject())
            {
                if (dep.Value.ValueKind != JsonValueKind.String || !IsSemVer(dep.Value.GetString()))
                {
                    violations.Add("package.json: dependency " + dep.Name + " needs a SemVer version (no git or file URLs)");
                    continue;
                }
                declared[dep.Name] = dep.Value.GetString();
                if (HostOnlyPackages.Contains(dep.Name))
                {
                    violations.Add("package.json: " + dep.Name + " belongs in the host project's manifest, not in the package's dependencies");
                }
            }
            foreach (KeyValuePair<string, string> min in MinimumDependencies)
            {
                if (!declared.TryGetValue(min.Key, out string v))
                {
                    violations.Add("package.json: dependency " + min.Key + " (at least " + min.Value + ") is missing");
                }
                else if (CompareVersions(v, min.Value) < 0)
                {
                    violations.Add("package.json: dependency " + min.Key + " " + v + " is below the minimum " + min.Value);
                }
            }
        }

        static void CheckLicense(string root, JsonElement p, List<string> violations)
        {
            string license = ReadString(p, "license", true, violations);
            if (license != null && license != "MIT") violations.Add("package.json: license '" + license + "' is not the MIT of LICENSE.md");
            string file = Path.Combine(root, "LICENSE.md");
            if (!File.Exists(file)) violations.Add("LICENSE.md: missing");
            else if (!File.ReadAllText(file).StartsWith("MIT License", StringComparison.Ordinal)) violations.Add("LICENSE.md: not the MIT licence");
        }

        static void CheckSamples(string root, JsonElement p, List<string> violations)
        {
            if (!p.TryGetProperty("samples", out JsonElement samples)) return;
            if (samples.ValueKind != JsonValueKind.Array)
            {
                violations.Add("package.json: 'samples' must be an array");
                return;
            }
            foreach (JsonElement sample in samples.EnumerateArray())
            {
                if (sample.ValueKind != JsonValueKind.Object)
                {
                    violations.Add("package.json: each sample must be an object");
                    continue;
                }
                string display = ReadString(sample, "displayName", true, violations);
                ReadString(sample, "description", true, violations);
                string samplePath = ReadString(sample, "path", true, violations);
                if (samplePath == null) continue;
                if (!samplePath.StartsWith("Samples~/", StringComparison.Ordinal))
                {
                    violations.Add("package.json: sample '" + display + "' path '" + samplePath + "' is not under Samples~/");
                }
                else if (!Directory.Exists(Path.Combine(root, samplePath)))
                {
                    violations.Add("package.json: sample '" + display + "' path '" + samplePath + "' does not exist");
                }
            }
        }

        static void CheckFiles(string root, JsonElement p, List<string> violations)
        {
            if (!p.TryGetProperty("files", out JsonElement files)) return;
            if (files.ValueKind != JsonValueKind.Array)
            {
                violations.Add("package.json: 'files' must be an array");
                return;
            }
            foreach (JsonElement entry in files.EnumerateArray())
            {
                string e = entry.ValueKind == JsonValueKind.String ? entry.GetString() : null;
                if (e == null)
                {
                    violations.Add("package.json: 'files' holds a non-string");
                    continue;
                }
                string full = Path.Combine(root, e.TrimEnd('/'));
                if (!File.Exists(full) && !Directory.Exists(full))
                {
                    violations.Add("package.json: 'files' names '" + e + "', which does not exist");
                }
            }
        }

        static void CheckAuthor(JsonElement p, List<string> violations)
        {
            if (!p.TryGetProperty("author", out JsonElement author)) return;
            if (author.ValueKind == JsonValueKind.Object)
            {
                ReadString(author, "name", true, violations);
                foreach (JsonProperty property in author.EnumerateObject().Where(x => x.Name != "name" && x.Name != "email" && x.Name != "url"))
                {
                    violations.Add("package.json: author has an unknown key '" + property.Name + "'");
                }
            }
            else
            {
                violations.Add("package.json: 'author' must be an object { name, email, url }");
            }
        }

        static void CheckChangelog(string root, List<string> violations)
        {
            string file = Path.Combine(root, "CHANGELOG.md");
            if (!File.Exists(file))
            {
                violations.Add("CHANGELOG.md: missing");
                return;
            }
            string text = File.ReadAllText(file);
            if (!Regex.IsMatch(text, @"^## \[Unreleased\]\s*$", RegexOptions.Multiline))
            {
                violations.Add("CHANGELOG.md: no '## [Unreleased]' section (Keep a Changelog)");
            }
        }
    }
}
