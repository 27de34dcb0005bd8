// Runtime/Core stays engine-free: no UnityEngine or UnityEditor in its sources; the check fails on bad examples.
using System.Collections.Generic;
using NUnit.Framework;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    public class LayerTests
    {
        static List<string> Check(string source)
        {
            return LayerChecks.Check(new[] { new SourceFile("Runtime/Core/Bad.cs", source) });
        }

        [Test]
        public void Repository_Core_UsesNoEngineNamespace()
        {
            List<SourceFile> core = RepositoryLayout.SourceFiles(RepositoryLayout.Root, "Runtime/Core");
            Assert.That(core, Is.Not.Empty);
            List<string> violations = LayerChecks.Check(core);
            Assert.That(violations, Is.Empty, string.Join("\n", violations));
        }

        [Test]
        public void Check_EngineFreeSource_ReportsNothing()
        {
            Assert.That(Check("// Talks about UnityEngine only in a comment.\nusing Unity.Collections;\nusing Unity.Mathematics;\n" +
                              "namespace RealtimeDestruction.Core { struct A { string s; void F() { s = \"UnityEngine\"; } } }"),
                Is.Empty);
        }

        [Test]
        public void Check_UsingDirectives_AreReported()
        {
            List<string> violations = Check("using UnityEngine;\nusing static UnityEngine.Mathf;\nusing V = UnityEditor.EditorGUI;\n" +
                                             "using global::UnityEngine.Rendering;\nclass A {}");
            Assert.That(violations, Has.Count.EqualTo(4));
            Assert.That(violations, Has.Some.Contains("Runtime/Core/Bad.cs:1: using UnityEngine"));
        }

        [Test]
        public void Check_FullyQualifiedUse_IsReported()
        {
            Assert.That(Check("class A { void F() { UnityEngine.Debug.Log(1); } }"), Has.Some.Contains("uses UnityEngine.Debug.Log"));
            Assert.That(Check("class A { global::UnityEditor.Editor e; }"), Has.Some.Contains("uses global::UnityEditor.Editor"));
        }

        [Test]
        public void Check_UseInsideInactiveIfBlock_IsReported()
        {
            Assert.That(Check("class A {\n#if UNITY_EDITOR\n void F() { UnityEditor.EditorApplication.Beep(); }\n#endif\n}"),
                Has.Some.Contains("inside an #if block"));
        }
    }
}
