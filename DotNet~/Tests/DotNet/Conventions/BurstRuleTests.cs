// What Burst compiles in Runtime/Core follows the HPC# rules, by reflection and by source analysis; each rule fails on a bad example.
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using Microsoft.CodeAnalysis.CSharp;
using NUnit.Framework;

namespace RealtimeDestruction.Tests.DotNet.Conventions
{
    public class BurstRuleTests
    {
        /// <summary>Minimal declarations of the Unity types the checks look for, so the examples compile on their own.</summary>
        const string k_Stubs = @"
namespace Unity.Burst
{
    [System.AttributeUsage(System.AttributeTargets.All)] public class BurstCompileAttribute : System.Attribute {}
    [System.AttributeUsage(System.AttributeTargets.Method)] public class BurstDiscardAttribute : System.Attribute {}
}
namespace Unity.Jobs { public interface IJob { void Execute(); } }
namespace Unity.Collections
{
    // A stand-in may track leaks with managed state; the check must still accept the container itself.
    public struct NativeArray<T> where T : struct { object m_Tracker; public int Length { get { return m_Tracker == null ? 0 : 1; } } }
}
";

        static List<string> SourceViolations(string source, string path = "Runtime/Core/Fracture/Example.cs")
        {
            return BurstSourceChecks.Check(RoslynSupport.CompileSnippet(k_Stubs + source, path));
        }

        /// <summary>The source check over a [BurstCompile] job whose Execute body is <paramref name="body"/>.</summary>
        static List<string> JobBodyViolations(string body, string members = "")
        {
            return SourceViolations(
                "namespace Example {\n" +
                "using Unity.Burst; using Unity.Collections; using Unity.Jobs; using System.Linq;\n" +
                "[BurstCompile] public struct ExampleJob : IJob {\n" +
                "  public NativeArray<int> Data;\n" +
                "  static readonly int k_Limit = 3;\n" +
                members + "\n" +
                "  public void Execute() {\n" + body + "\n  }\n" +
                "}\n}");
        }

        static List<string> FieldViolations(string source)
        {
            Assembly assembly = RoslynSupport.EmitAndLoad(RoslynSupport.CompileSnippet(k_Stubs + source, "Example.cs"));
            return BurstFieldChecks.Check(assembly);
        }

        // ---- the repository ------------------------------------------------------------------------------------

        [Test]
        public void Repository_BurstAndJobStructs_HoldOnlyUnmanagedFieldsAndNoMutableStatics()
        {
            Assembly core = Assembly.Load(new AssemblyName("RealtimeDestruction.Core"));
            List<string> violations = BurstFieldChecks.Check(core);
            Assert.That(violations, Is.Empty, string.Join("\n", violations));
        }

        [Test]
        public void Repository_BurstCompiledCode_FollowsTheHpcSubset()
        {
            var analysed = new List<string>();
            List<string> violations = BurstSourceChecks.Check(RoslynSupport.CompileCore(RepositoryLayout.Root), analysed);
            Assert.That(violations, Is.Empty, string.Join("\n", violations));
            TestContext.WriteLine("analysed as Burst code: " + string.Join(", ", analysed));
            bool hasKernels = RepositoryLayout.SourceFiles(RepositoryLayout.Root, "Runtime/Core")
                .Any(f => BurstSourceChecks.KernelFolders.Any(k => f.Path.StartsWith(k)) && f.Text.Contains("static class"));
            if (hasKernels) Assert.That(analysed, Is.Not.Empty, "kernel classes exist but nothing was analysed");
        }

        // The runtime glue has Burst jobs too (the fragment mesh writer); they follow the same rules, down into the
        // Core code they call (the vertex stream encoding), compiled from source with them for that.
        [Test]
        public void Runtime_BurstCompiledCode_FollowsTheHpcSubset()
        {
            CSharpCompilation runtime = RoslynSupport.CompileRuntimeWithCoreSources(RepositoryLayout.Root);
            Assert.That(RoslynSupport.Errors(runtime), Is.Empty, "the runtime compiles for the analysis");
            var analysed = new List<string>();
            List<string> violations = BurstSourceChecks.Check(runtime, analysed);
            Assert.That(violations, Is.Empty, string.Join("\n", violations));
            Assert.That(analysed, Has.Some.Contains("MeshWriteJob.Execute"));
            Assert.That(analysed, Has.Some.Contains("MeshBridge.TryWriteMeshData"), "what the job calls is analysed too");
            Assert.That(analysed, Has.Some.Contains("VertexStreamCodec.Pack"), "and what that calls in Core");
        }

        // ---- fields, by reflection --------------------------------------------------------------------------------

        [Test]
        public void Fields_UnmanagedAndNativeContainers_AreAccepted()
        {
            Assert.That(FieldViolations(@"
public struct Vec { public float X, Y, Z; }
public enum Mode { A, B }
[Unity.Burst.BurstCompile] public unsafe struct Good : Unity.Jobs.IJob
{
    public Vec V; public Mode M; public int* P; public bool B; public System.IntPtr H;
    public Unity.Collections.NativeArray<Vec> Array;
    static readonly int k_Limit = 3; const int k_Max = 4;
    public void Execute() {}
}"), Is.Empty);
        }

        [Test]
        public void Fields_ManagedFieldsOfABurstStruct_AreReported()
        {
            List<string> violations = FieldViolations(@"
public class Box {}
public struct HoldsString { public string Name; }
[Unity.Burst.BurstCompile] public struct Bad
{
    public string Name; public int[] Values; public Box Box; public System.Action Callback; public System.IComparable Any;
    public HoldsString Nested; public Unity.Collections.NativeArray<HoldsString> Elements;
}");
            Assert.That(violations, Has.Some.Contains("Bad.Name: string is managed"));
            Assert.That(violations, Has.Some.Contains("Bad.Values: managed array"));
            Assert.That(violations, Has.Some.Contains("Bad.Box: class Box is managed"));
            Assert.That(violations, Has.Some.Contains("Bad.Callback: delegate"));
            Assert.That(violations, Has.Some.Contains("Bad.Any: interface"));
            Assert.That(violations, Has.Some.Contains("Bad.Nested: struct HoldsString has field Name"));
            Assert.That(violations, Has.Some.Contains("Bad.Elements: native container"));
            Assert.That(violations, Has.Count.EqualTo(7));
        }

        [Test]
        public void Fields_JobStructWithoutBurstCompile_IsCheckedToo()
        {
            Assert.That(FieldViolations("public struct PlainJob : Unity.Jobs.IJob { public object State; public void Execute() {} }"),
                Has.Some.Contains("PlainJob.State: class System.Object is managed"));
        }

        [Test]
        public void Fields_MutableStaticOfABurstType_IsReported()
        {
            Assert.That(FieldViolations("[Unity.Burst.BurstCompile] public static class Kernels { public static int s_Calls; }"),
                Has.Some.Contains("Kernels.s_Calls: static field is not readonly"));
        }

        [Test]
        public void Fields_StructsBurstDoesNotCompile_AreIgnored()
        {
            Assert.That(FieldViolations("public struct Settings { public string Label; } public class Glue { public static int s_Count; }"), Is.Empty);
        }

        // ---- code, by source analysis -----------------------------------------------------------------------------

        [Test]
        public void Source_HpcCode_ReportsNothing()
        {
            List<string> violations = JobBodyViolations(@"
    int sum = 0;
    unsafe { int* scratch = stackalloc int[4]; scratch[0] = 1; sum += scratch[0]; }
    for (int i = 0; i < Data.Length && i < k_Limit; i++) sum += i;
    try { sum++; } finally { sum--; }
    CheckSum(sum);
#if ENABLE_UNITY_COLLECTIONS_CHECKS
    if (sum > 100) throw new System.ArgumentException(""sum too large"");
#endif
    Log();",
                @"
  [System.Diagnostics.Conditional(""ENABLE_UNITY_COLLECTIONS_CHECKS"")]
  static void CheckSum(int sum) { if (sum < 0) throw new System.ArgumentException(""negative sum"", nameof(sum)); }
  static readonly int[] k_Table = { 1, 2, 3 };
  static readonly float[] k_Weights = new float[] { 0.5f, 0.5f };
  const string k_Name = ""example"";
  [BurstDiscard] static void Log() { System.Console.WriteLine(""managed only: "" + k_Name); }");
            Assert.That(violations, Is.Empty);
        }

        [Test]
        public void Source_ClassAllocation_IsReported()
        {
            Assert.That(JobBodyViolations("var list = new System.Collections.Generic.List<int>(); list.Add(1);"),
                Has.Some.Contains("allocates a managed object (new System.Collections.Generic.List<int>)"));
            Assert.That(JobBodyViolations("System.Text.StringBuilder b = new(); b.Append('x');"),
                Has.Some.Contains("allocates a managed object (new System.Text.StringBuilder)"));
        }

        [Test]
        public void Source_ArrayAllocation_IsReported()
        {
            Assert.That(JobBodyViolations("int[] values = new int[4]; values[0] = 1;"), Has.Some.Contains("allocates a managed array"));
            Assert.That(JobBodyViolations("int[] values = { 1, 2 }; values[0] = 1;"), Has.Some.Contains("allocates a managed array"));
        }

        [Test]
        public void Source_StringWork_IsReported()
        {
            Assert.That(JobBodyViolations("string s = \"x\"; s.GetHashCode();"), Has.Some.Contains("uses a string literal"));
            Assert.That(JobBodyViolations("int n = 1; var s = $\"{n}\"; s.GetHashCode();"), Has.Some.Contains("uses string interpolation"));
            Assert.That(JobBodyViolations("int n = 1; var s = n.ToString() + n.ToString(); s.GetHashCode();"),
                Has.Some.Contains("concatenates strings"));
        }

        // Burst keeps a thrown exception's message only when it is a constant.
        [Test]
        public void Source_BuiltExceptionMessage_IsReported_AConstantOneIsNot()
        {
            Assert.That(JobBodyViolations("int n = 1; if (n > 0) throw new System.ArgumentException(\"n is \" + n);"),
                Has.Some.Contains("concatenates strings"));
            Assert.That(JobBodyViolations("int n = 1; if (n > 0) throw new System.ArgumentException($\"n is {n}\");"),
                Has.Some.Contains("uses string interpolation"));
            Assert.That(JobBodyViolations("Check(1);",
                    "  [System.Diagnostics.Conditional(\"ENABLE_UNITY_COLLECTIONS_CHECKS\")] static void Check(int n) { if (n > 0) throw new System.ArgumentException(\"n is \" + \"positive\"); }"),
                Is.Empty, "a constant concatenation is a constant");
        }

        [Test]
        public void Source_TryCatch_IsReported()
        {
            Assert.That(JobBodyViolations("try { Data[0] = 1; } catch (System.Exception) { }"),
                Has.Some.Contains("catches exceptions"));
        }

        [Test]
        public void Source_DelegatesAndLambdas_AreReported()
        {
            Assert.That(JobBodyViolations("System.Func<int> f = () => 1; f();"), Has.Some.Contains("creates a lambda"));
            Assert.That(JobBodyViolations("System.Func<int, int> f = delegate (int x) { return x; }; f(1);"),
                Has.Some.Contains("creates an anonymous method"));
            Assert.That(JobBodyViolations("System.Action a = Execute; a();"), Has.Some.Contains("turns the method Execute into a delegate"));
        }

        [Test]
        public void Source_Linq_IsReported()
        {
            Assert.That(JobBodyViolations("int n = System.Linq.Enumerable.Range(0, 3).Count();"), Has.Some.Contains("calls LINQ"));
            Assert.That(JobBodyViolations("var q = from i in System.Linq.Enumerable.Range(0, 3) select i; q.GetHashCode();"),
                Has.Some.Contains("uses a LINQ query"));
        }

        [Test]
        public void Source_MutableStatic_IsReported()
        {
            List<string> violations = JobBodyViolations("s_Calls++;", "  static int s_Calls;");
            Assert.That(violations, Has.Some.Contains("declares a static field that is not readonly"));
            Assert.That(violations, Has.Some.Contains("uses the static field ExampleJob.s_Calls"));
        }

        [Test]
        public void Source_Boxing_IsReported()
        {
            Assert.That(JobBodyViolations("object o = Data.Length; o.GetHashCode();"), Has.Some.Contains("boxes a int"));
        }

        [Test]
        public void Source_ParamsArray_IsReported()
        {
            Assert.That(JobBodyViolations("Sum(1, 2, 3);", "  static int Sum(params int[] values) { return values.Length; }"),
                Has.Some.Contains("passes a params array"));
        }

        // A throw in a player build aborts it: only checks-only code may throw.
        [Test]
        public void Source_ThrowOutsideChecksOnlyCode_IsReported()
        {
            Assert.That(JobBodyViolations("if (Data.Length == 0) throw new System.ArgumentException(\"empty\");"),
                Has.Some.Contains("throws outside checks-only code"));
            Assert.That(JobBodyViolations("Check(Data.Length);",
                    "  [System.Diagnostics.Conditional(\"SOME_OTHER_SYMBOL\")] static void Check(int n) { if (n == 0) throw new System.ArgumentException(\"empty\"); }"),
                Has.Some.Contains("throws outside checks-only code"), "a Conditional on a symbol that is not a checks symbol");
            Assert.That(JobBodyViolations("#if ENABLE_UNITY_COLLECTIONS_CHECKS\n    int n = 0;\n#else\n    if (Data.Length == 0) throw new System.ArgumentException(\"empty\");\n#endif"),
                Is.Empty, "an inactive #else branch is not compiled");
            Assert.That(JobBodyViolations("#if UNITY_DOTS_DEBUG || ENABLE_UNITY_COLLECTIONS_CHECKS\n    if (Data.Length == 0) throw new System.ArgumentException(\"empty\");\n#endif"),
                Is.Empty, "an #if on checks symbols only");
            Assert.That(JobBodyViolations("#if ENABLE_UNITY_COLLECTIONS_CHECKS\n    int n = 1;\n#endif\n    if (Data.Length == 0) throw new System.ArgumentException(\"empty\");"),
                Has.Some.Contains("throws outside checks-only code"), "after the #endif");
            Assert.That(JobBodyViolations("int n = Data.Length; int m = n > 0 ? n : throw new System.ArgumentException(\"empty\");"),
                Has.Some.Contains("throws outside checks-only code"), "a throw expression");
        }

        [Test]
        public void Source_ThrowOfAnythingButNewException_IsReported()
        {
            Assert.That(JobBodyViolations("throw Make();", "  static System.Exception Make() { return null; }"),
                Has.Some.Contains("throws something other than new SomeException"));
        }

        [Test]
        public void Source_MethodsCalledFromBurstCode_AreCheckedTransitively()
        {
            List<string> violations = SourceViolations(@"
namespace Example {
  public static class Helpers { public static int Describe(int x) { string s = ""value""; return s.Length + x; } }
  [Unity.Burst.BurstCompile] public struct CallsHelper : Unity.Jobs.IJob { public void Execute() { Helpers.Describe(1); } }
}");
            Assert.That(violations, Has.Some.Contains("Helpers.Describe: uses a string literal"));
        }

        [Test]
        public void Source_StaticClassInKernelFolder_IsCheckedWithoutAttribute()
        {
            const string kernel = "namespace Example { public static class Kernel { public static object Make() { return new object(); } } }";
            Assert.That(SourceViolations(kernel, "Runtime/Core/Geometry/Kernel.cs"), Has.Some.Contains("Kernel.Make: allocates a managed object"));
            Assert.That(SourceViolations(kernel, "Runtime/Core/Fracture/Jobs/Kernel.cs"), Has.Some.Contains("Kernel.Make: allocates a managed object"));
            Assert.That(SourceViolations(kernel, "Runtime/Core/Materials/Kernel.cs"), Has.Some.Contains("Kernel.Make: allocates a managed object"));
            Assert.That(SourceViolations(kernel, "Runtime/Core/Analysis/Kernel.cs"), Is.Empty, "not Burst code: outside the kernel folders");
            Assert.That(SourceViolations(kernel, "Runtime/Core/Fracture/Kernel.cs"), Is.Empty, "the managed entry points beside the jobs");
        }

        [Test]
        public void Source_BurstCompileOnAMethodOnly_ChecksThatMethod()
        {
            List<string> violations = SourceViolations(@"
namespace Example {
  public static class Mixed {
    [Unity.Burst.BurstCompile] public static int Fast() { return ""x"".Length; }
    public static int Managed() { return ""y"".Length; }
  }
}");
            Assert.That(violations, Has.Some.Contains("Mixed.Fast: uses a string literal"));
            Assert.That(violations, Has.None.Contains("Mixed.Managed"));
        }
    }
}
