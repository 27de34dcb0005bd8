// Every imported file and folder of the package has one .meta with a unique GUID and the right importer.
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using RealtimeDestruction.PackageTool;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    public class MetaFileTests
    {
        const string k_Guid1 = "0123456789abcdef0123456789abcdef";
        const string k_Guid2 = "fedcba9876543210fedcba9876543210";

        static List<string> Problems(string root)
        {
            return UnityMetaFiles.Check(root).Select(p => p.ToString()).ToList();
        }

        static string Meta(string guid, string name, bool isFolder)
        {
            return UnityMetaFiles.CreateMetaText(guid, name, isFolder);
        }

        /// <summary>A minimal valid package: package.json, Runtime/ and one script, each with its .meta.</summary>
        static TempDirectory ValidPackage()
        {
            var dir = new TempDirectory();
            dir.Write("package.json", "{}");
            dir.Write("package.json.meta", Meta("11111111111111111111111111111111", "package.json", false));
            dir.Folder("Runtime");
            dir.Write("Runtime.meta", Meta("22222222222222222222222222222222", "Runtime", true));
            dir.Write("Runtime/A.cs", "class A {}");
            dir.Write("Runtime/A.cs.meta", Meta("33333333333333333333333333333333", "A.cs", false));
            return dir;
        }

        [Test]
        public void Repository_EveryImportedItem_HasAValidUniqueMeta()
        {
            List<string> problems = Problems(RepositoryLayout.Root);
            Assert.That(problems, Is.Empty,
                "run `dotnet run --project DotNet~/PackageTool -- metas` to add missing metas:\n" + string.Join("\n", problems));
        }

        [Test]
        public void Check_ValidPackage_ReportsNothing()
        {
            using (TempDirectory dir = ValidPackage())
            {
                Assert.That(Problems(dir.Path), Is.Empty);
            }
        }

        [Test]
        public void Check_FileWithoutMeta_ReportsMissing()
        {
            using (TempDirectory dir = ValidPackage())
            {
                dir.Write("Runtime/B.cs", "class B {}");
                List<MetaProblem> problems = UnityMetaFiles.Check(dir.Path);
                Assert.That(problems.Select(p => p.Kind), Is.EqualTo(new[] { MetaProblemKind.Missing }));
                Assert.That(problems[0].Path, Is.EqualTo("Runtime/B.cs.meta"));
            }
        }

        [Test]
        public void Check_FolderWithoutMeta_ReportsMissing()
        {
            using (TempDirectory dir = ValidPackage())
            {
                dir.Folder("Runtime/Sub");
                Assert.That(Problems(dir.Path), Has.Some.StartWith("Missing: Runtime/Sub.meta"));
            }
        }

        [Test]
        public void Check_MetaWithoutItem_ReportsOrphan()
        {
            using (TempDirectory dir = ValidPackage())
            {
                dir.Write("Runtime/Gone.cs.meta", Meta(k_Guid1, "Gone.cs", false));
                Assert.That(Problems(dir.Path), Has.Some.StartWith("Orphan: Runtime/Gone.cs.meta"));
            }
        }

        [Test]
        public void Check_SameGuidTwice_ReportsBothAsDuplicates()
        {
            using (TempDirectory dir = ValidPackage())
            {
                dir.Write("Runtime/B.cs", "class B {}");
                dir.Write("Runtime/B.cs.meta", Meta("33333333333333333333333333333333", "B.cs", false));
                List<MetaProblem> problems = UnityMetaFiles.Check(dir.Path);
                Assert.That(problems.Where(p => p.Kind == MetaProblemKind.DuplicateGuid).Select(p => p.Path),
                    Is.EquivalentTo(new[] { "Runtime/A.cs.meta", "Runtime/B.cs.meta" }));
            }
        }

        [Test]
        public void Check_MetaForHiddenOrTildeOrBuildFolder_ReportsNotImported()
        {
            using (TempDirectory dir = ValidPackage())
            {
                dir.Folder("Samples~");
                dir.Write("Samples~.meta", Meta(k_Guid1, "Samples~", true));
                dir.Folder("Runtime/obj");
                dir.Write("Runtime/obj.meta", Meta(k_Guid2, "obj", true));
                dir.Folder("Assets");
                dir.Write("Assets.meta", Meta("44444444444444444444444444444444", "Assets", true));
                List<string> problems = Problems(dir.Path);
                Assert.That(problems, Has.Some.StartWith("NotImported: Samples~.meta"));
                Assert.That(problems, Has.Some.StartWith("NotImported: Runtime/obj.meta"));
                Assert.That(problems, Has.Some.StartWith("NotImported: Assets.meta"));
            }
        }

        [Test]
        public void Check_GuidNotLowercaseHex_ReportsMalformed()
        {
            using (TempDirectory dir = ValidPackage())
            {
                dir.Write("Runtime/A.cs.meta", "fileFormatVersion: 2\nguid: NOT-A-GUID\nMonoImporter:\n");
                Assert.That(Problems(dir.Path), Has.Some.StartWith("Malformed: Runtime/A.cs.meta"));
            }
        }

        [Test]
        public void Check_ScriptWithFolderImporter_ReportsWrongImporter()
        {
            using (TempDirectory dir = ValidPackage())
            {
                dir.Write("Runtime/A.cs.meta", Meta("33333333333333333333333333333333", "Runtime", true));
                Assert.That(Problems(dir.Path), Has.Some.StartWith("WrongImporter: Runtime/A.cs.meta"));
            }
        }

        [Test]
        public void Check_FolderWithoutFolderAsset_ReportsWrongImporter()
        {
            using (TempDirectory dir = ValidPackage())
            {
                dir.Write("Runtime.meta", Meta("22222222222222222222222222222222", "Runtime.txt", false));
                Assert.That(Problems(dir.Path), Has.Some.StartWith("WrongImporter: Runtime.meta"));
            }
        }

        [Test]
        public void WriteMissing_CreatesMetasForImportedItemsOnly_AndTheResultChecksClean()
        {
            using (var dir = new TempDirectory())
            {
                dir.Write("package.json", "{}");
                dir.Write("README.md", "# x");
                dir.Write("Runtime/Core/A.cs", "class A {}");
                dir.Write("Runtime/Core/Core.asmdef", "{}");
                dir.Write("Runtime/.hidden/B.cs", "class B {}");
                dir.Write("Runtime/Tool~/C.cs", "class C {}");
                dir.Write("Editor/Style.uss", "");
                dir.Write("Tests/Icon.png", "");
                dir.Write("Samples~/Demo/README.md", "");
                dir.Write("DotNet~/X.csproj", "");
                dir.Write("Assets/DropTest/Scene.unity", "");
                dir.Write("Assets/.gitkeep", "");

                List<string> written = UnityMetaFiles.WriteMissing(dir.Path);

                Assert.That(written, Is.EquivalentTo(new[]
                {
                    "package.json.meta", "README.md.meta",
                    "Runtime.meta", "Runtime/Core.meta", "Runtime/Core/A.cs.meta", "Runtime/Core/Core.asmdef.meta",
                    "Editor.meta", "Editor/Style.uss.meta", "Tests.meta", "Tests/Icon.png.meta",
                    "Assets/DropTest.meta", "Assets/DropTest/Scene.unity.meta",
                }));
                Assert.That(Problems(dir.Path), Is.Empty);
                Assert.That(File.ReadAllText(Path.Combine(dir.Path, "Runtime/Core/A.cs.meta")), Does.Contain("\nMonoImporter:\n"));
                Assert.That(File.ReadAllText(Path.Combine(dir.Path, "Runtime/Core/Core.asmdef.meta")),
                    Does.Contain("\nAssemblyDefinitionImporter:\n"));
                Assert.That(File.ReadAllText(Path.Combine(dir.Path, "Runtime/Core.meta")), Does.Contain("\nfolderAsset: yes\n"));
                Assert.That(File.ReadAllText(Path.Combine(dir.Path, "README.md.meta")), Does.Contain("\nTextScriptImporter:\n"));
                Assert.That(UnityMetaFiles.WriteMissing(dir.Path), Is.Empty, "a second run must not rewrite anything");
            }
        }

        [Test]
        public void CreateMetaText_Script_MatchesWhatUnityWrites()
        {
            string expected =
                "fileFormatVersion: 2\n" +
                "guid: " + k_Guid1 + "\n" +
                "MonoImporter:\n" +
                "  externalObjects: {}\n" +
                "  serializedVersion: 2\n" +
                "  defaultReferences: []\n" +
                "  executionOrder: 0\n" +
                "  icon: {instanceID: 0}\n" +
                "  userData: \n" +
                "  assetBundleName: \n" +
                "  assetBundleVariant: \n";
            Assert.That(UnityMetaFiles.CreateMetaText(k_Guid1, "A.cs", false), Is.EqualTo(expected));
        }

        [Test]
        public void NewGuid_Is32LowercaseHexDigits()
        {
            Assert.That(UnityMetaFiles.NewGuid(), Does.Match("^[0-9a-f]{32}$"));
        }
    }
}
