// Mirrors: UnityCsReference 2022.3 Editor/Mono/AssetDatabase/AssetDatabaseSearching.cs (FindAssets(string),
// FindAssets(string, string[])).
// Written for the .NET stand-in: the filter's "t:Type" terms match the asset's type or a base type by name, other
// words match the asset's name (case-insensitive, all must match); folders match by prefix. GUIDs come back in path
// order.
using System;
using System.Collections.Generic;
using System.Linq;

namespace UnityEditor
{
    public sealed partial class AssetDatabase
    {
        public static string[] FindAssets(string filter) => FindAssets(filter, null);

        public static string[] FindAssets(string filter, string[] searchInFolders)
        {
            string[] terms = (filter ?? "").Split(new[] { ' ' }, StringSplitOptions.RemoveEmptyEntries);
            var result = new List<KeyValuePair<string, string>>();
            foreach (KeyValuePair<string, string> pathAndGuid in AllPathsAndGuids())
            {
                UnityEngine.Object asset = AssetAt(pathAndGuid.Key);
                if (asset == null)
                    continue;
                if (searchInFolders != null && !searchInFolders.Any(f => pathAndGuid.Key.StartsWith(f.TrimEnd('/') + "/", StringComparison.OrdinalIgnoreCase)))
                    continue;
                if (terms.All(term => Matches(asset, term)))
                    result.Add(pathAndGuid);
            }
            return result.OrderBy(p => p.Key, StringComparer.Ordinal).Select(p => p.Value).ToArray();
        }

        static bool Matches(UnityEngine.Object asset, string term)
        {
            if (term.StartsWith("t:", StringComparison.OrdinalIgnoreCase))
            {
                string typeName = term.Substring(2);
                for (Type t = asset.GetType(); t != null; t = t.BaseType)
                    if (string.Equals(t.Name, typeName, StringComparison.OrdinalIgnoreCase))
                        return true;
                return false;
            }
            return asset.name.IndexOf(term, StringComparison.OrdinalIgnoreCase) >= 0;
        }
    }
}
