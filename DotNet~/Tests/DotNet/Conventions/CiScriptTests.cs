// The README shows the exact test command that .ci/run runs, and .ci/run is a runnable bash script.
using System.IO;
using System.Linq;
using NUnit.Framework;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    public class CiScriptTests
    {
        static string Read(string relativePath)
        {
            string path = Path.Combine(RepositoryLayout.Root, relativePath);
            Assert.That(File.Exists(path), Is.True, relativePath + " is missing");
            return File.ReadAllText(path);
        }

        [Test]
        public void CiRun_RunsTheTestCommandTheReadmeShows()
        {
            string[] commands = Read(".ci/run").Split('\n')
                .Select(line => line.Trim())
                .Where(line => line.StartsWith("dotnet test "))
                .ToArray();
            Assert.That(commands, Has.Length.EqualTo(1), ".ci/run should run one dotnet test command");
            string command = commands[0].Replace(" </dev/null", "");
            Assert.That(Read("README.md").Split('\n').Select(line => line.Trim()), Does.Contain(command),
                "README.md must show the test command of .ci/run exactly: " + command);
            Assert.That(Read("README.md"), Does.Contain("bash .ci/run"));
        }

        [Test]
        public void CiRun_IsABashScriptThatStopsOnNoTests()
        {
            string script = Read(".ci/run");
            Assert.That(script, Does.StartWith("#!/usr/bin/env bash\n"));
            Assert.That(script, Does.Contain("passed + failed == 0"), "zero tests run must fail the run");
            Assert.That(script, Does.Contain("%d passed, %d failed"), "the closing line");
        }
    }
}
