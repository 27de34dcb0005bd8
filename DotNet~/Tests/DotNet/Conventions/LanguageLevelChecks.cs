// Package sources must be C# 9 that Unity's compiler accepts: a parse at C# 9 plus a scan for features Unity lacks.
using System.Collections.Generic;
using System.Linq;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;
using Microsoft.CodeAnalysis.CSharp.Syntax;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    /// <summary>
    /// Every source is parsed and bound at LanguageVersion.CSharp9, once with the .NET build's symbols and once with the symbols
    /// Unity may define, so code in #if blocks is reached too. Reported:
    /// <list type="bullet">
    /// <item>any parse error, in particular CS8773 "Feature is not available in C# 9.0", which Roslyn reports for
    /// every newer feature it parses at this language version;</item>
    /// <item>syntax that parses in C# 9 but that Unity does not support (UNITY.md 2.5): records, init accessors,
    /// module initializers, SkipLocalsInit, unmanaged calling conventions on function pointers, and default interface
    /// members; plus file-scoped namespaces and global usings (C# 10) by name, whatever the parser says.</item>
    /// </list>
    /// Binder-level C# 10+ features are caught by the .NET build itself, which compiles Runtime/Core and Tests/Core
    /// with LangVersion 9; sources not compiled on .NET (the Unity glue, the Editor) get this parse-level check.
    /// </summary>
    public static class LanguageLevelChecks
    {
        static readonly string[] s_UnsupportedAttributes = { "ModuleInitializer", "SkipLocalsInit" };

        /// <summary>Diagnostics that mean "this needs a newer C# than 9" (Roslyn reports them while binding).</summary>
        public static readonly string[] LanguageVersionErrors = { "CS8773", "CS8652" };

        public static List<string> Check(IEnumerable<SourceFile> files)
        {
            var violations = new List<string>();
            List<SourceFile> list = files.ToList();
            foreach (string[] symbols in new[] { RoslynSupport.BuildSymbols, RoslynSupport.UnitySymbols })
            {
                List<SyntaxTree> trees = list.Select(f => RoslynSupport.Parse(f, symbols)).ToList();
                foreach (SyntaxTree tree in trees)
                {
                    foreach (Diagnostic d in tree.GetDiagnostics().Where(d => d.Severity == DiagnosticSeverity.Error))
                    {
                        Add(violations, RoslynSupport.Describe(d));
                    }
                    ScanConstructs(tree.GetRoot(), violations);
                }
                // Most feature checks run in the binder, so bind (without references: only these errors are wanted).
                CSharpCompilation compilation = CSharpCompilation.Create("LanguageLevel", trees, null, RoslynSupport.LibraryOptions());
                foreach (Diagnostic d in compilation.GetDiagnostics().Where(d => LanguageVersionErrors.Contains(d.Id)))
                {
                    Add(violations, RoslynSupport.Describe(d));
                }
            }
            return violations;
        }

        static void Add(List<string> violations, string violation)
        {
            if (!violations.Contains(violation)) violations.Add(violation);
        }

        static void ScanConstructs(SyntaxNode root, List<string> violations)
        {
            foreach (SyntaxNode node in root.DescendantNodes())
            {
                string problem = Problem(node);
                if (problem != null) Add(violations, RoslynSupport.LineOf(node) + ": " + problem);
            }
        }

        static string Problem(SyntaxNode node)
        {
            switch (node)
            {
                case RecordDeclarationSyntax _:
                    return "record type (Unity needs a hand-written IsExternalInit for records and cannot serialize them)";
                case AccessorDeclarationSyntax accessor when accessor.IsKind(SyntaxKind.InitAccessorDeclaration):
                    return "init accessor (not supported by Unity)";
                case FileScopedNamespaceDeclarationSyntax _:
                    return "file-scoped namespace (C# 10)";
                case UsingDirectiveSyntax u when u.GlobalKeyword.IsKind(SyntaxKind.GlobalKeyword):
                    return "global using (C# 10)";
                case FunctionPointerCallingConventionSyntax convention when convention.ManagedOrUnmanagedKeyword.IsKind(SyntaxKind.UnmanagedKeyword):
                    return "unmanaged calling convention on a function pointer (not supported by Unity)";
                case AttributeSyntax attribute:
                    string name = attribute.Name.ToString();
                    int dot = name.LastIndexOf('.');
                    if (dot >= 0) name = name.Substring(dot + 1);
                    if (name.EndsWith("Attribute")) name = name.Substring(0, name.Length - "Attribute".Length);
                    return s_UnsupportedAttributes.Contains(name) ? "[" + name + "] (not supported by Unity)" : null;
                case MemberDeclarationSyntax member when member.Parent is InterfaceDeclarationSyntax && HasBody(member):
                    return "default interface member (a body in an interface; avoid in Unity)";
            }
            return null;
        }

        static bool HasBody(MemberDeclarationSyntax member)
        {
            switch (member)
            {
                case BaseMethodDeclarationSyntax method:
                    return method.Body != null || method.ExpressionBody != null;
                case PropertyDeclarationSyntax property:
                    return property.ExpressionBody != null || AccessorsHaveBodies(property.AccessorList);
                case IndexerDeclarationSyntax indexer:
                    return indexer.ExpressionBody != null || AccessorsHaveBodies(indexer.AccessorList);
                case EventDeclarationSyntax e:
                    return AccessorsHaveBodies(e.AccessorList);
            }
            return false;
        }

        static bool AccessorsHaveBodies(AccessorListSyntax accessors)
        {
            return accessors != null && accessors.Accessors.Any(a => a.Body != null || a.ExpressionBody != null);
        }
    }
}
