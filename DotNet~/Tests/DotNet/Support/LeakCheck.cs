// Leak checking for the .NET test run: fails a test that left native memory allocated (NativeArray, NativeList,
// NativeReference, UnsafeUtility.Malloc ...) or whose jobs threw exceptions nobody observed through
// JobHandle.Complete. Built on the stand-ins' NUnit-independent UnityStandIns.NativeLeakTracker and
// UnityStandIns.JobSystemStandIn. .NET only: in Unity the engine's own leak detection plays this role.
//
// Three ways to use it:
//   * derive a fixture from LeakCheckedFixture;
//   * put [LeakChecked] on a fixture or a test method (or [assembly: LeakChecked] for the whole test assembly);
//   * call LeakCheck.Begin() / LeakCheck.End(scope) yourself.
// Fixtures run sequentially (nothing is marked Parallelizable), so "allocated after the mark and still alive"
// is exactly "leaked by this test".
using System;
using System.Collections.Generic;
using System.Text;
using NUnit.Framework;
using NUnit.Framework.Interfaces;
using UnityStandIns;

namespace RealtimeDestruction.Tests.Support
{
    /// <summary>Marks and checks native allocations around a piece of test code.</summary>
    public static class LeakCheck
    {
        /// <summary>How long End waits for scheduled jobs (e.g. Dispose(JobHandle)) to finish before checking.</summary>
        public const int JobDrainTimeoutMilliseconds = 10000;

        /// <summary>State captured by <see cref="Begin"/>.</summary>
        public readonly struct Scope
        {
            internal readonly int Mark;
            internal readonly bool PreviousCaptureStackTraces;

            internal Scope(int mark, bool previousCaptureStackTraces)
            {
                Mark = mark;
                PreviousCaptureStackTraces = previousCaptureStackTraces;
            }
        }

        /// <summary>Lets earlier jobs finish, turns on stack-trace capture and takes a mark.</summary>
        public static Scope Begin(bool captureStackTraces = true)
        {
            JobSystemStandIn.WaitForIdle(JobDrainTimeoutMilliseconds);
            JobSystemStandIn.TakeUnobservedExceptions(); // not ours: drop what earlier code left behind
            bool previous = NativeLeakTracker.CaptureStackTraces;
            NativeLeakTracker.CaptureStackTraces = captureStackTraces;
            return new Scope(NativeLeakTracker.Mark(), previous);
        }

        /// <summary>
        /// Returns a failure message describing the allocations made since <paramref name="scope"/> that are still
        /// alive and the unobserved job exceptions, or null when there are none. Restores stack-trace capture.
        /// </summary>
        public static string Collect(Scope scope)
        {
            bool drained = JobSystemStandIn.WaitForIdle(JobDrainTimeoutMilliseconds);
            IReadOnlyList<string> leaks = NativeLeakTracker.LiveSince(scope.Mark);
            IReadOnlyList<Exception> exceptions = JobSystemStandIn.TakeUnobservedExceptions();
            NativeLeakTracker.CaptureStackTraces = scope.PreviousCaptureStackTraces;

            if (leaks.Count == 0 && exceptions.Count == 0 && drained)
                return null;

            var message = new StringBuilder();
            if (!drained)
                message.AppendLine($"Scheduled jobs were still running {JobDrainTimeoutMilliseconds} ms after the test ({JobSystemStandIn.IncompleteJobCount} incomplete).");
            if (leaks.Count > 0)
            {
                message.AppendLine($"{leaks.Count} native allocation(s) made during the test were not disposed:");
                foreach (var leak in leaks)
                    message.AppendLine(leak);
            }
            if (exceptions.Count > 0)
            {
                message.AppendLine($"{exceptions.Count} job exception(s) were never observed through JobHandle.Complete:");
                foreach (var exception in exceptions)
                    message.AppendLine(exception.ToString());
            }
            return message.ToString();
        }

        /// <summary>Fails the current test (Assert.Fail) when <see cref="Collect"/> finds anything.</summary>
        public static void End(Scope scope)
        {
            var message = Collect(scope);
            if (message != null)
                Assert.Fail(message);
        }
    }

    /// <summary>Base class for fixtures whose tests must not leak native memory.</summary>
    public abstract class LeakCheckedFixture
    {
        LeakCheck.Scope m_LeakScope;

        /// <summary>Set to false in a derived fixture to skip the (costly) allocation stack traces.</summary>
        protected virtual bool CaptureAllocationStackTraces => true;

        [SetUp]
        public void TakeNativeAllocationMark()
        {
            m_LeakScope = LeakCheck.Begin(CaptureAllocationStackTraces);
        }

        [TearDown]
        public void AssertNoNativeAllocationLeaked()
        {
            LeakCheck.End(m_LeakScope);
        }
    }

    /// <summary>
    /// Leak check as an NUnit action: on a test method, a fixture (each of its tests) or the assembly
    /// (<c>[assembly: LeakChecked]</c>, every test).
    /// </summary>
    [AttributeUsage(AttributeTargets.Method | AttributeTargets.Class | AttributeTargets.Assembly, AllowMultiple = false)]
    public sealed class LeakCheckedAttribute : Attribute, ITestAction
    {
        [ThreadStatic]
        static Stack<LeakCheck.Scope> s_Scopes;

        public ActionTargets Targets => ActionTargets.Test;

        public void BeforeTest(ITest test)
        {
            (s_Scopes ??= new Stack<LeakCheck.Scope>()).Push(LeakCheck.Begin());
        }

        public void AfterTest(ITest test)
        {
            if (s_Scopes == null || s_Scopes.Count == 0)
                return;
            LeakCheck.End(s_Scopes.Pop());
        }
    }
}
