// The Drop Test script exists twice (the host project's Assets/DropTest and the package sample): keep them identical.
using System.IO;
using NUnit.Framework;
using RealtimeDestruction.Tests.DotNet.Conventions;

namespace RealtimeDestruction.Tests.DotNet.Samples
{
    public class SampleCopyTests
    {
        [Test]
        public void DropTestBootstrap_InAssetsAndInTheSample_AreTheSameFile()
        {
            string root = RepositoryLayout.Root;
            string assets = File.ReadAllText(Path.Combine(root, "Assets", "DropTest", "DropTestBootstrap.cs"));
            string sample = File.ReadAllText(Path.Combine(root, "Samples~", "DropTest", "DropTestBootstrap.cs"));
            Assert.That(sample, Is.EqualTo(assets), "copy Assets/DropTest/DropTestBootstrap.cs over the sample's");
        }

        [Test]
        public void DropTestScene_HoldsTheBootstrapScript()
        {
            string root = RepositoryLayout.Root;
            string meta = File.ReadAllText(Path.Combine(root, "Assets", "DropTest", "DropTestBootstrap.cs.meta"));
            string guid = System.Text.RegularExpressions.Regex.Match(meta, @"guid: ([0-9a-f]{32})").Groups[1].Value;
            string scene = File.ReadAllText(Path.Combine(root, "Assets", "DropTest", "DropTest.unity"));
            Assert.That(scene, Does.Contain("m_Script: {fileID: 11500000, guid: " + guid + ", type: 3}"));
        }
    }
}
