// Runtime/Core must not use UnityEngine or UnityEditor: a syntax scan of usings, names and inactive #if blocks.
using System.Collections.Generic;
using System.Linq;
using System.Text.RegularExpressions;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;
using Microsoft.CodeAnalysis.CSharp.Syntax;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    /// <summary>
    /// Finds uses of the engine namespaces in sources that must stay engine-free: using directives (plain, static,
    /// alias, global), any name or qualified name starting with UnityEngine/UnityEditor (global:: included), and the
    /// same words in code that an #if hides from the .NET build. Comments and string contents are not code and are
    /// not reported. (Unity.Collections, Unity.Jobs and the rest of Unity.* are allowed: only the two engine
    /// namespaces are banned.)
    /// </summary>
    public static class LayerChecks
    {
        public static readonly string[] BannedNamespaces = { "UnityEngine", "UnityEditor" };

        static readonly Regex s_BannedWord = new Regex(@"\bUnity(Engine|Editor)\b");

        public static List<string> Check(IEnumerable<SourceFile> files)
        {
            var violations = new List<string>();
            foreach (SourceFile file in files)
            {
                SyntaxTree tree = RoslynSupport.Parse(file, RoslynSupport.BuildSymbols);
                SyntaxNode root = tree.GetRoot();

                foreach (UsingDirectiveSyntax u in root.DescendantNodes().OfType<UsingDirectiveSyntax>())
                {
                    string target = u.Name.ToString().Replace("global::", "");
                    if (BannedNamespaces.Any(b => target == b || target.StartsWith(b + ".")))
                    {
                        violations.Add(RoslynSupport.LineOf(u) + ": using " + target);
                    }
                }
                foreach (IdentifierNameSyntax name in root.DescendantNodes().OfType<IdentifierNameSyntax>())
                {
                    if (!BannedNamespaces.Contains(name.Identifier.ValueText)) continue;
                    if (name.Ancestors().Any(a => a is UsingDirectiveSyntax)) continue; // reported above
                    SyntaxNode outer = name;
                    while (outer.Parent is QualifiedNameSyntax || outer.Parent is MemberAccessExpressionSyntax ||
                           outer.Parent is AliasQualifiedNameSyntax)
                    {
                        outer = outer.Parent;
                    }
                    violations.Add(RoslynSupport.LineOf(name) + ": uses " + outer);
                }
                foreach (SyntaxTrivia trivia in root.DescendantTrivia().Where(t => t.IsKind(SyntaxKind.DisabledTextTrivia)))
                {
                    string code = StripComments(trivia.ToString());
                    if (s_BannedWord.IsMatch(code))
                    {
                        FileLinePositionSpan span = trivia.GetLocation().GetLineSpan();
                        violations.Add(span.Path + ":" + (span.StartLinePosition.Line + 1) + ": " +
                                       s_BannedWord.Match(code).Value + " inside an #if block the .NET build skips");
                    }
                }
            }
            return violations;
        }

        /// <summary>Inactive code is not parsed, so drop // and /* */ comments from it by hand before looking for words.</summary>
        static string StripComments(string code)
        {
            code = Regex.Replace(code, @"/\*.*?\*/", "", RegexOptions.Singleline);
            return Regex.Replace(code, @"//[^\n]*", "");
        }
    }
}
