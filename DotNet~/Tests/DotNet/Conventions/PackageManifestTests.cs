// package.json has the fields and versions the package promises; each rule fails on a bad example.
using System.Collections.Generic;
using System.IO;
using System.Text.Json;
using NUnit.Framework;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    public class PackageManifestTests
    {
        const string k_Valid = @"{
  ""name"": ""com.example.thing"",
  ""version"": ""0.1.0"",
  ""displayName"": ""Thing"",
  ""description"": ""Does things."",
  ""unity"": ""2022.3"",
  ""unityRelease"": ""20f1"",
  ""dependencies"": {
    ""com.unity.burst"": ""1.8.19"",
    ""com.unity.collections"": ""2.5.7"",
    ""com.unity.mathematics"": ""1.3.2"",
    ""com.unity.modules.physics"": ""1.0.0""
  },
  ""author"": { ""name"": ""Someone"" },
  ""license"": ""MIT"",
  ""samples"": [ { ""displayName"": ""Demo"", ""description"": ""A demo."", ""path"": ""Samples~/Demo"" } ],
  ""files"": [ ""Runtime/"", ""README.md"" ]
}";

        static List<string> Check(string packageJson)
        {
            using (var dir = new TempDirectory())
            {
                dir.Write("package.json", packageJson);
                dir.Write("README.md", "# Thing");
                dir.Write("CHANGELOG.md", "# Changelog\n\n## [Unreleased]\n");
                dir.Write("LICENSE.md", "MIT License\n");
                dir.Folder("Samples~/Demo");
                dir.Folder("Runtime");
                return PackageManifestChecks.Check(dir.Path);
            }
        }

        static string Manifest(string name)
        {
            using (JsonDocument doc = JsonDocument.Parse(File.ReadAllText(Path.Combine(RepositoryLayout.Root, "package.json"))))
            {
                return doc.RootElement.GetProperty(name).ToString();
            }
        }

        [Test]
        public void Repository_PackageJson_FollowsTheRules()
        {
            List<string> violations = PackageManifestChecks.Check(RepositoryLayout.Root);
            Assert.That(violations, Is.Empty, string.Join("\n", violations));
        }

        [Test]
        public void Repository_PackageJson_HasTheAgreedIdentity()
        {
            Assert.That(Manifest("name"), Is.EqualTo("com.realtimedestruction.fracture"));
            Assert.That(Manifest("displayName"), Is.EqualTo("Realtime Destruction"));
            Assert.That(Manifest("unity"), Is.EqualTo("2022.3"));
            Assert.That(Manifest("unityRelease"), Is.EqualTo("20f1"));
            Assert.That(Manifest("license"), Is.EqualTo("MIT"));
        }

        [Test]
        public void Check_ValidExample_ReportsNothing()
        {
            Assert.That(Check(k_Valid), Is.Empty);
        }

        [Test]
        public void Check_InvalidJson_IsReported()
        {
            Assert.That(Check("{ \"name\": "), Has.Some.Contains("not valid JSON"));
        }

        [Test]
        public void Check_VersionNotSemVer_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("\"0.1.0\"", "\"0.1\"")), Has.Some.Contains("is not SemVer"));
        }

        [Test]
        public void Check_UnityOlderThan2022_3_20_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("\"2022.3\"", "\"2021.3\"")), Has.Some.Contains("older than 2022.3"));
            Assert.That(Check(k_Valid.Replace("\"20f1\"", "\"19f1\"")), Has.Some.Contains("older than 2022.3.20f1"));
        }

        [Test]
        public void Check_DependencyBelowMinimum_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("\"2.5.7\"", "\"2.4.3\"")), Has.Some.Contains("com.unity.collections 2.4.3 is below"));
        }

        [Test]
        public void Check_MissingDependency_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("\"com.unity.modules.physics\": \"1.0.0\"", "\"com.unity.ugui\": \"2.0.0\"")),
                Has.Some.Contains("com.unity.modules.physics (at least 1.0.0) is missing"));
        }

        [Test]
        public void Check_GitUrlDependency_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("\"1.3.2\"", "\"https://example.com/m.git\"")), Has.Some.Contains("needs a SemVer version"));
        }

        [Test]
        public void Check_TestFrameworkAsDependency_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("\"com.unity.burst\"", "\"com.unity.test-framework\": \"1.4.6\", \"com.unity.burst\"")),
                Has.Some.Contains("belongs in the host project's manifest"));
        }

        [Test]
        public void Check_MissingRequiredField_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("\"displayName\": \"Thing\",", "")), Has.Some.Contains("'displayName' is missing"));
        }

        [Test]
        public void Check_UnknownKey_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("\"license\"", "\"licence\": \"MIT\", \"license\"")), Has.Some.Contains("unknown key 'licence'"));
        }

        [Test]
        public void Check_BadName_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("com.example.thing", "Com.Example")), Has.Some.Contains("is not a lowercase reverse-domain name"));
        }

        [Test]
        public void Check_SampleOutsideSamplesFolderOrMissing_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("Samples~/Demo", "Assets/Demo")), Has.Some.Contains("is not under Samples~/"));
            Assert.That(Check(k_Valid.Replace("Samples~/Demo", "Samples~/Gone")), Has.Some.Contains("does not exist"));
        }

        [Test]
        public void Check_FilesEntryThatDoesNotExist_IsReported()
        {
            Assert.That(Check(k_Valid.Replace("\"README.md\" ]", "\"README.md\", \"Editor/\" ]")), Has.Some.Contains("names 'Editor/'"));
        }

        [Test]
        public void Check_ChangelogWithoutUnreleased_IsReported()
        {
            using (var dir = new TempDirectory())
            {
                dir.Write("package.json", k_Valid);
                dir.Write("README.md", "# Thing");
                dir.Write("CHANGELOG.md", "# Changelog\n\n## 0.1.0\n");
                dir.Write("LICENSE.md", "MIT License\n");
                dir.Folder("Samples~/Demo");
                dir.Folder("Runtime");
                Assert.That(PackageManifestChecks.Check(dir.Path), Has.Some.Contains("no '## [Unreleased]' section"));
            }
        }

        [Test]
        public void CompareVersions_OrdersNumerically()
        {
            Assert.That(PackageManifestChecks.CompareVersions("1.10.0", "1.9.9"), Is.GreaterThan(0));
            Assert.That(PackageManifestChecks.CompareVersions("2.5.7", "2.5.7"), Is.EqualTo(0));
            Assert.That(PackageManifestChecks.CompareVersions("1.8.2", "1.8.19"), Is.LessThan(0));
        }
    }
}
