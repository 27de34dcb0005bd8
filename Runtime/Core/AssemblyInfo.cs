// Assembly-level attributes of RealtimeDestruction.Core: which test assemblies may see its internals.
using System.Runtime.CompilerServices;

// Unity test assemblies (Tests/*/*.asmdef). "RealtimeDestruction.Tests" is also the name of the
// .NET test assembly (DotNet~/Tests/RealtimeDestruction.Tests.csproj), which compiles Tests/Core.
[assembly: InternalsVisibleTo("RealtimeDestruction.Core.Tests")]
[assembly: InternalsVisibleTo("RealtimeDestruction.Tests")]
[assembly: InternalsVisibleTo("RealtimeDestruction.Editor.Tests")]
[assembly: InternalsVisibleTo("RealtimeDestruction.PerformanceTests")]
