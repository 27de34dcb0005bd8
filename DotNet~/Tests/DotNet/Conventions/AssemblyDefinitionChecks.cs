// Rules for the package's .asmdef files: valid JSON, known keys, resolvable references, test and layer conventions.
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using RealtimeDestruction.PackageTool;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    /// <summary>One parsed .asmdef file.</summary>
    public sealed class AssemblyDefinition
    {
        public string Path;
        public string Name;
        public List<string> References = new List<string>();
        public List<string> IncludePlatforms = new List<string>();
        public List<string> ExcludePlatforms = new List<string>();
        public List<string> DefineConstraints = new List<string>();
        public List<string> PrecompiledReferences = new List<string>();
        public List<KeyValuePair<string, string>> VersionDefines = new List<KeyValuePair<string, string>>();
        public bool OverrideReferences;
        public bool AutoReferenced = true;
        public bool NoEngineReferences;
        public string RootNamespace;

        public bool IsEditorOnly => IncludePlatforms.Count == 1 && IncludePlatforms[0] == "Editor";
        public bool IsTestAssembly => DefineConstraints.Contains("UNITY_INCLUDE_TESTS");
    }

    /// <summary>
    /// Checks every .asmdef under Runtime/, Editor/ and Tests/ of a package root. Keys and their types follow the
    /// asmdef file-format reference (UNITY.md 2.2); references are by name and must be one of the package's own
    /// assemblies or an assembly of a package the package depends on (or, for test assemblies, the test framework;
    /// or a package gated by a versionDefines entry whose define is also a define constraint).
    /// </summary>
    public static class AssemblyDefinitionChecks
    {
        public static readonly string[] KnownKeys =
        {
            "name", "rootNamespace", "references", "includePlatforms", "excludePlatforms", "allowUnsafeCode",
            "overrideReferences", "precompiledReferences", "autoReferenced", "defineConstraints", "versionDefines",
            "noEngineReferences", "optionalUnityReferences",
        };

        static readonly string[] s_BoolKeys = { "allowUnsafeCode", "overrideReferences", "autoReferenced", "noEngineReferences" };

        static readonly string[] s_StringArrayKeys =
        {
            "references", "includePlatforms", "excludePlatforms", "precompiledReferences", "defineConstraints",
            "optionalUnityReferences",
        };

        /// <summary>Assemblies of other packages this package may reference, and the package that provides each.</summary>
        public static readonly Dictionary<string, string> ExternalAssemblies = new Dictionary<string, string>
        {
            { "Unity.Burst", "com.unity.burst" },
            { "Unity.Collections", "com.unity.collections" },
            { "Unity.Mathematics", "com.unity.mathematics" },
            { "UnityEngine.TestRunner", "com.unity.test-framework" },
            { "UnityEditor.TestRunner", "com.unity.test-framework" },
            { "Unity.PerformanceTesting", "com.unity.test-framework.performance" },
        };

        /// <summary>Precompiled DLLs a test assembly may name (the test framework's NUnit); the package ships no DLLs.</summary>
        public static readonly string[] AllowedPrecompiledReferences = { "nunit.framework.dll" };

        /// <summary>Parses every asmdef under <paramref name="root"/>; files that fail to parse are reported in <paramref name="violations"/>.</summary>
        public static List<AssemblyDefinition> Load(string root, List<string> violations)
        {
            var result = new List<AssemblyDefinition>();
            foreach (string folder in UnityMetaFiles.PackageFolders)
            {
                string full = Path.Combine(root, folder);
                if (!Directory.Exists(full)) continue;
                foreach (string file in Directory.EnumerateFiles(full, "*.asmdef", SearchOption.AllDirectories).OrderBy(f => f, StringComparer.Ordinal))
                {
                    string rel = RepositoryLayout.Relative(root, file);
                    if (rel.Split('/').Any(part => UnityMetaFiles.IsHiddenName(part, true))) continue;
                    AssemblyDefinition asmdef = Parse(rel, File.ReadAllText(file), violations);
                    if (asmdef != null) result.Add(asmdef);
                }
            }
            return result;
        }

        static AssemblyDefinition Parse(string rel, string text, List<string> violations)
        {
            JsonDocument doc;
            try
            {
                doc = JsonDocument.Parse(text);
            }
            catch (JsonException e)
            {
                violations.Add(rel + ": not valid JSON: " + e.Message);
                return null;
            }
            using (doc)
            {
                JsonElement obj = doc.RootElement;
                if (obj.ValueKind != JsonValueKind.Object)
                {
                    violations.Add(rel + ": the top level is not a JSON object");
                    return null;
                }
                var asmdef = new AssemblyDefinition { Path = rel };
                foreach (JsonProperty property in obj.EnumerateObject())
                {
                    string key = property.Name;
                    JsonElement value = property.Value;
                    if (!KnownKeys.Contains(key))
                    {
                        violations.Add(rel + ": unknown key '" + key + "'");
                        continue;
                    }
                    if (s_BoolKeys.Contains(key))
                    {
                        if (value.ValueKind != JsonValueKind.True && value.ValueKind != JsonValueKind.False)
                        {
                            violations.Add(rel + ": '" + key + "' must be true or false");
                            continue;
                        }
                        bool b = value.GetBoolean();
                        if (key == "overrideReferences") asmdef.OverrideReferences = b;
                        else if (key == "autoReferenced") asmdef.AutoReferenced = b;
                        else if (key == "noEngineReferences") asmdef.NoEngineReferences = b;
                    }
                    else if (s_StringArrayKeys.Contains(key))
                    {
                        List<string> list = StringArray(rel, key, value, violations);
                        if (list == null) continue;
                        if (key == "references") asmdef.References = list;
                        else if (key == "includePlatforms") asmdef.IncludePlatforms = list;
                        else if (key == "excludePlatforms") asmdef.ExcludePlatforms = list;
                        else if (key == "precompiledReferences") asmdef.PrecompiledReferences = list;
                        else if (key == "defineConstraints") asmdef.DefineConstraints = list;
                    }
                    else if (key == "name" || key == "rootNamespace")
                    {
                        if (value.ValueKind != JsonValueKind.String)
                        {
                            violations.Add(rel + ": '" + key + "' must be a string");
                            continue;
                        }
                        if (key == "name") asmdef.Name = value.GetString();
                        else asmdef.RootNamespace = value.GetString();
                    }
                    else if (key == "versionDefines")
                    {
                        ParseVersionDefines(rel, value, asmdef, violations);
                    }
                }
                return asmdef;
            }
        }

        static List<string> StringArray(string rel, string key, JsonElement value, List<string> violations)
        {
            if (value.ValueKind != JsonValueKind.Array || value.EnumerateArray().Any(e => e.ValueKind != JsonValueKind.String))
            {
                violations.Add(rel + ": '" + key + "' must be an array of strings");
                return null;
            }
            return value.EnumerateArray().Select(e => e.GetString()).ToList();
        }

        static void ParseVersionDefines(string rel, JsonElement value, AssemblyDefinition asmdef, List<string> violations)
        {
            if (value.ValueKind != JsonValueKind.Array)
            {
                violations.Add(rel + ": 'versionDefines' must be an array");
                return;
            }
            foreach (JsonElement entry in value.EnumerateArray())
            {
                if (entry.ValueKind != JsonValueKind.Object ||
                    !entry.TryGetProperty("name", out JsonElement name) || name.ValueKind != JsonValueKind.String ||
                    !entry.TryGetProperty("expression", out JsonElement expression) || expression.ValueKind != JsonValueKind.String ||
                    !entry.TryGetProperty("define", out JsonElement define) || define.ValueKind != JsonValueKind.String ||
                    entry.EnumerateObject().Any(p => p.Name != "name" && p.Name != "expression" && p.Name != "define"))
                {
                    violations.Add(rel + ": each 'versionDefines' entry needs exactly the strings name, expression and define");
                    continue;
                }
                asmdef.VersionDefines.Add(new KeyValuePair<string, string>(name.GetString(), define.GetString()));
            }
        }

        /// <summary>Every rule violation of the package's asmdef files, as "path: what is wrong".</summary>
        public static List<string> Check(string root)
        {
            var violations = new List<string>();
            HashSet<string> dependencies = PackageDependencies(root, violations);
            List<AssemblyDefinition> asmdefs = Load(root, violations);
            var byName = new Dictionary<string, AssemblyDefinition>(StringComparer.Ordinal);

            foreach (AssemblyDefinition a in asmdefs)
            {
                if (string.IsNullOrEmpty(a.Name))
                {
                    violations.Add(a.Path + ": 'name' is missing");
                    continue;
                }
                string fileName = Path.GetFileNameWithoutExtension(a.Path);
                if (fileName != a.Name) violations.Add(a.Path + ": file name differs from its name '" + a.Name + "'");
                if (byName.ContainsKey(a.Name)) violations.Add(a.Path + ": name '" + a.Name + "' is also used by " + byName[a.Name].Path);
                else byName.Add(a.Name, a);
            }

            foreach (AssemblyDefinition a in asmdefs)
            {
                if (string.IsNullOrEmpty(a.Name)) continue;
                if (a.RootNamespace != null && a.RootNamespace != "RealtimeDestruction" &&
                    !a.RootNamespace.StartsWith("RealtimeDestruction.", StringComparison.Ordinal))
                {
                    violations.Add(a.Path + ": rootNamespace '" + a.RootNamespace + "' is outside RealtimeDestruction");
                }
                if (a.IncludePlatforms.Count > 0 && a.ExcludePlatforms.Count > 0)
                {
                    violations.Add(a.Path + ": includePlatforms and excludePlatforms are mutually exclusive");
                }
                if (a.PrecompiledReferences.Count > 0 && !a.OverrideReferences)
                {
                    violations.Add(a.Path + ": precompiledReferences are ignored unless overrideReferences is true");
                }
                foreach (string dll in a.PrecompiledReferences.Where(d => !AllowedPrecompiledReferences.Contains(d)))
                {
                    violations.Add(a.Path + ": precompiled reference '" + dll + "' is not allowed (the package ships no DLLs)");
                }
                if (a.References.Distinct().Count() != a.References.Count)
                {
                    violations.Add(a.Path + ": a reference is listed twice");
                }

                foreach (string reference in a.References)
                {
                    CheckReference(a, reference, byName, dependencies, violations);
                }

                bool underTests = a.Path.StartsWith("Tests/", StringComparison.Ordinal);
                if (underTests) CheckTestAssembly(a, violations);
                else if (a.IsTestAssembly) violations.Add(a.Path + ": a test assembly outside Tests/");
            }
            return violations;
        }

        static void CheckReference(AssemblyDefinition a, string reference, Dictionary<string, AssemblyDefinition> byName,
            HashSet<string> dependencies, List<string> violations)
        {
            if (reference.StartsWith("GUID:", StringComparison.Ordinal))
            {
                violations.Add(a.Path + ": reference '" + reference + "' is by GUID; reference assemblies by name");
                return;
            }
            if (byName.TryGetValue(reference, out AssemblyDefinition target))
            {
                if (target == a) violations.Add(a.Path + ": references itself");
                if (target.IsEditorOnly && !a.IsEditorOnly)
                {
                    violations.Add(a.Path + ": references the Editor-only '" + reference + "' but also builds for players");
                }
                if (target.IsTestAssembly && !a.IsTestAssembly)
                {
                    violations.Add(a.Path + ": references the test assembly '" + reference + "'");
                }
                return;
            }
            if (!ExternalAssemblies.TryGetValue(reference, out string package))
            {
                violations.Add(a.Path + ": reference '" + reference + "' is neither a package assembly nor one of a dependency");
                return;
            }
            if (dependencies.Contains(package)) return;
            if (package == "com.unity.test-framework")
            {
                if (!a.IsTestAssembly) violations.Add(a.Path + ": only test assemblies may reference '" + reference + "'");
                return;
            }
            bool gated = a.VersionDefines.Any(v => v.Key == package && a.DefineConstraints.Contains(v.Value));
            if (!gated)
            {
                violations.Add(a.Path + ": reference '" + reference + "' needs " + package + " in package.json dependencies, " +
                               "or a versionDefines entry on it whose define is also in defineConstraints");
            }
        }

        static void CheckTestAssembly(AssemblyDefinition a, List<string> violations)
        {
            if (!a.IsTestAssembly) violations.Add(a.Path + ": a test assembly needs the define constraint UNITY_INCLUDE_TESTS");
            if (a.AutoReferenced) violations.Add(a.Path + ": a test assembly must set autoReferenced to false");
            if (!a.OverrideReferences || !a.PrecompiledReferences.Contains("nunit.framework.dll"))
            {
                violations.Add(a.Path + ": a test assembly needs overrideReferences true and precompiledReferences [\"nunit.framework.dll\"]");
            }
            if (!a.References.Contains("UnityEngine.TestRunner"))
            {
                violations.Add(a.Path + ": a test assembly references UnityEngine.TestRunner");
            }
            if (a.References.Contains("UnityEditor.TestRunner") && !a.IsEditorOnly)
            {
                violations.Add(a.Path + ": UnityEditor.TestRunner is Editor-only; so must the test assembly be");
            }
        }

        /// <summary>The names in package.json "dependencies" (empty, with a violation, if it cannot be read).</summary>
        static HashSet<string> PackageDependencies(string root, List<string> violations)
        {
            var result = new HashSet<string>(StringComparer.Ordinal);
            string path = Path.Combine(root, "package.json");
            if (!File.Exists(path))
            {
                violations.Add("package.json: missing");
                return result;
            }
            try
            {
                using (JsonDocument doc = JsonDocument.Parse(File.ReadAllText(path)))
                {
                    if (doc.RootElement.ValueKind == JsonValueKind.Object &&
                        doc.RootElement.TryGetProperty("dependencies", out JsonElement deps) &&
                        deps.ValueKind == JsonValueKind.Object)
                    {
                        foreach (JsonProperty dep in deps.EnumerateObject()) result.Add(dep.Name);
                    }
                }
            }
            catch (JsonException e)
            {
                violations.Add("package.json: not valid JSON: " + e.Message);
            }
            return result;
        }
    }
}
