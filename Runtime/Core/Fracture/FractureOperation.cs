// A fracture in flight on the job system: the job graph, its buffers, and the result when it is done.
using System;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    /// <summary>
    /// One fracture as a graph of jobs: a root job that checks and takes in the input, then for each
    /// generation g one <see cref="FractureGenerationJob"/> per half of each slot of generation g - 1
    /// (2^(g-1) jobs that run in parallel), then per final slot a <see cref="FractureMassJob"/> (which also
    /// waits for the <see cref="InputClosedJob"/> that runs beside the root and the cuts), then a <see cref="FractureReserveJob"/> that
    /// sizes the result and per final slot a <see cref="FractureGatherJob"/> that copies it into its own region, in
    /// parallel. Poll <see cref="IsCompleted"/> across frames; <see cref="Complete"/> waits (only if still
    /// running) and returns the pieces. An operation can be scheduled again after <see cref="Complete"/>:
    /// its buffers are kept, so a reused operation allocates no managed memory and, once warm, little native
    /// memory. Main thread only. The input must stay alive and unchanged until the operation completes.
    /// The graph is drawn in Documentation~/design/job-graph.md. A <see cref="FracturePattern.Voronoi"/> fracture has
    /// another graph between the root and the mass jobs (see BuildVoronoi and Documentation~/design/voronoi.md).
    /// </summary>
    public sealed partial class FractureOperation : IDisposable
    {
        const Allocator k_Allocator = Allocator.Persistent;

        VertexLayout m_Layout;
        FractureSlot[] m_Slots = new FractureSlot[0];
        FractureWorkspace[] m_Workspaces = new FractureWorkspace[0];
        JobHandle[] m_Handles = new JobHandle[0];
        IslandScratch m_RootIslands;
        EdgeAnalysisScratch m_EdgeScratch;
        EdgeAnalysisScratch m_RootEdgeScratch;
        FractureResult m_Gathered;
        NativeArray<int> m_Status;
        NativeArray<int> m_InputClosed;
        NativeArray<int> m_InputPlanar;
        NativeArray<int> m_Sizes;
        JobHandle m_Handle;
        bool m_Pending;
        int m_NotingCells; // the Voronoi cell slots (1 to this) whose Notes the result adds; 0 for the planes
        bool m_HasResult;
        bool m_Disposed;

        /// <summary>The handle of the whole fracture, to depend on or to complete.</summary>
        public JobHandle Handle => m_Handle;

        /// <summary>True when nothing is scheduled or every job has finished.</summary>
        public bool IsCompleted => !m_Pending || m_Handle.IsCompleted;

        /// <summary>True once <see cref="Dispose"/> has run.</summary>
        public bool IsDisposed => m_Disposed;

        /// <summary>Waits for any running jobs and drops the fracture's result (a borrowed one becomes invalid), keeping
        /// every buffer for the next fracture: what a pool does with an operation handed back.</summary>
        internal void Abandon()
        {
            if (m_Disposed)
                return;
            m_Handle.Complete();
            m_Handle = default;
            m_Pending = false;
            m_HasResult = false;
        }

        /// <summary>Schedules the fracture of <paramref name="input"/> after <paramref name="dependsOn"/>.</summary>
        public FractureOperation Schedule(in MeshBuffers input, in FractureSettings settings, JobHandle dependsOn = default)
        {
            Build(input, settings, dependsOn, true);
            return this;
        }

        /// <summary>Runs the same jobs synchronously on the calling thread; the result is identical.</summary>
        public FractureOperation Run(in MeshBuffers input, in FractureSettings settings)
        {
            Build(input, settings, default, false);
            return this;
        }

        /// <summary>
        /// Waits for the fracture (if it is still running) and returns its pieces in a result the caller owns
        /// and disposes. With <see cref="Allocator.Persistent"/> the result's buffers are handed over without a
        /// copy; another allocator gets a copy.
        /// </summary>
        public FractureResult Complete(AllocatorManager.AllocatorHandle allocator)
        {
            CutStatus status = Finish();
            FractureResult result;
            if (allocator.ToAllocator == Allocator.Persistent)
            {
                result = m_Gathered;
                m_Gathered = default;
            }
            else
            {
                result = new FractureResult(m_Layout, allocator);
                for (int i = 0; i < m_Gathered.Count; i++)
                {
                    result.Meshes.AddFrom(m_Gathered.Meshes, i);
                    result.Pieces.Add(m_Gathered.Pieces[i]);
                }
            }
            result.Status = status;
            result.Notes = Notes();
            return result;
        }

        /// <summary>
        /// Waits for the fracture (if it is still running) and returns its pieces in place, in the operation's own
        /// buffers: no copy and no allocation, so a reused operation fractures without touching fresh memory. The
        /// result stays valid until this operation is scheduled, run or disposed again, or its result is taken by
        /// <see cref="Complete(AllocatorManager.AllocatorHandle)"/>; it is read-only, and its
        /// <see cref="FractureResult.Dispose"/> does nothing (<see cref="FractureResult.IsBorrowed"/>).
        /// </summary>
        public FractureResult CompleteInPlace()
        {
            CutStatus status = Finish();
            FractureResult result = m_Gathered;
            result.Status = status;
            result.Notes = Notes();
            result.MarkBorrowed();
            return result;
        }

        // Waits for the jobs of a fracture whose result is still here; returns its status.
        CutStatus Finish()
        {
            if (m_Disposed)
                throw new ObjectDisposedException(nameof(FractureOperation));
            if (!m_HasResult || !m_Gathered.IsCreated)
                throw new InvalidOperationException("Nothing was scheduled, or the result was already taken.");
            m_Handle.Complete();
            m_Pending = false;
            return (CutStatus)m_Status[0];
        }

        // The notes of a finished fracture: the root's, the Voronoi cells', and whether the input was closed (only for
        // a valid input).
        FractureNotes Notes()
        {
            if ((CutStatus)m_Status[0] != CutStatus.Valid)
                return FractureNotes.None;
            var notes = (FractureNotes)m_Status[1];
            for (int c = 1; c <= m_NotingCells; c++)
                notes |= (FractureNotes)m_Slots[c].Notes[0];
            if (m_InputClosed[0] == 0)
                notes |= FractureNotes.InputOpen;
            return notes;
        }

        // Checks the call, then builds the graph of the settings' pattern.
        void Build(in MeshBuffers input, in FractureSettings settings, JobHandle dependsOn, bool schedule)
        {
            CheckBuildable(input);
            m_NotingCells = 0;
            if (settings.Pattern == FracturePattern.Voronoi)
                BuildVoronoi(input, settings, dependsOn, schedule);
            else
                BuildPlanes(input, settings, dependsOn, schedule);
        }

        // Misuse throws before anything is scheduled: a disposed operation, one still running, an input not created.
        void CheckBuildable(in MeshBuffers input)
        {
            if (m_Disposed)
                throw new ObjectDisposedException(nameof(FractureOperation));
            if (m_Pending)
                throw new InvalidOperationException("Complete the previous fracture before scheduling another.");
            if (!input.IsCreated)
                throw new ArgumentException("The input mesh buffers were not created.", nameof(input));
        }

        // The recursive plane graph: the root and the closedness check, the generations, then the result's tail.
        void BuildPlanes(in MeshBuffers input, in FractureSettings settings, JobHandle dependsOn, bool schedule)
        {
            FractureSettings clamped = ClampedForPlanes(settings);
            int generations = clamped.Generations;
            m_Layout = input.Layout;
            Prepare(generations);

            // A Schedule that throws (the safety system refusing a container) must not leave earlier jobs running
            // on buffers the next fracture or a pool reuses: every handle made so far is completed first.
            int slotCount = 1 << generations;
            for (int i = 0; i < slotCount; i++)
                m_Handles[i] = default;
            JobHandle closedHandle = default, allMass = default, reserved = default, gathered = default;
            try
            {
                closedHandle = ScheduleRoot(input, clamped, dependsOn, schedule, generations > 0);

                ScheduleGenerations(clamped, input.SubMeshes.Length, schedule);

                int finalJobs = generations == 0 ? 1 : 1 << (generations - 1);
                ScheduleResult(FinalSlot(generations, 0), finalJobs, clamped.Density, closedHandle, schedule, ref allMass,
                    ref reserved, ref gathered);
            }
            catch
            {
                CompleteStarted(slotCount, closedHandle, allMass, reserved, gathered);
                throw;
            }
            Started(gathered, schedule);
        }

        // The start of every pattern's graph: the FractureRootJob (checks the input, writes its connected parts into
        // slot 0; its handle in m_Handles[0]) and beside it the InputClosedJob, whose handle it returns. With
        // checkPlanar (the plane generations), the InputPlanarJob runs beside the root too, before the closedness
        // check, and m_Handles[0] waits for both: the first generation reads its answer.
        JobHandle ScheduleRoot(in MeshBuffers input, in FractureSettings clamped, JobHandle dependsOn, bool schedule,
            bool checkPlanar = false)
        {
            var root = new FractureRootJob
            {
                Input = input,
                Settings = clamped,
                Output = m_Slots[0].Meshes,
                OutputPieces = m_Slots[0].Pieces,
                OutputBudget = m_Slots[0].Budget,
                Status = m_Status,
                Islands = m_RootIslands,
                Edges = m_RootEdgeScratch,
            };
            m_Handles[0] = ScheduleOrRun(root, dependsOn, schedule);
            JobHandle closedAfter = dependsOn;
            if (checkPlanar)
            {
                var planar = new InputPlanarJob
                {
                    Input = input,
                    HasPlanarRegion = m_InputPlanar,
                    Scratch = m_Workspaces[0].Merge,
                };
                closedAfter = ScheduleOrRun(planar, dependsOn, schedule);
                m_Handles[0] = Combine(m_Handles[0], closedAfter, schedule);
            }
            var closed = new InputClosedJob { Input = input, Closed = m_InputClosed, Scratch = m_EdgeScratch };
            return ScheduleOrRun(closed, closedAfter, schedule);
        }

        // After a Schedule threw while a graph was built: every job made so far is completed (the first handleCount
        // of m_Handles and the given handles; the caller completes any other), so none is left running on buffers the
        // next fracture or a pool reuses, and the operation holds no result.
        void CompleteStarted(int handleCount, JobHandle closedHandle, JobHandle allMass, JobHandle reserved,
            JobHandle gathered)
        {
            for (int i = 0; i < handleCount; i++)
                m_Handles[i].Complete();
            closedHandle.Complete();
            allMass.Complete();
            reserved.Complete();
            gathered.Complete();
            m_Pending = false;
            m_HasResult = false;
        }

        // A graph built: its last handle is the operation's, and scheduled jobs start now.
        void Started(JobHandle gathered, bool schedule)
        {
            m_Handle = gathered;
            m_Pending = schedule;
            m_HasResult = true;
            if (schedule)
                JobHandle.ScheduleBatchedJobs();
        }

        // The settings as the plane graph uses them: generations within 0 to MaxGenerations, a piece budget of at
        // least 1.
        static FractureSettings ClampedForPlanes(in FractureSettings settings)
        {
            var clamped = settings;
            clamped.Generations = math.clamp(settings.Generations, 0, FractureSettings.MaxGenerations);
            clamped.MaxPieces = math.max(1, settings.MaxPieces);
            return clamped;
        }

        // For each generation g of 1 to clamped.Generations, one FractureGenerationJob per half of each slot of
        // generation g - 1, each after the job that wrote its parent slot (the root's for g = 1).
        void ScheduleGenerations(in FractureSettings clamped, int interiorSubMesh, bool schedule)
        {
            // One job value, its fields set for each job before it is handed over (by value): a job is several
            // kilobytes of container handles, and a fresh one per job would be cleared first each time.
            var job = new FractureGenerationJob
            {
                Generation = 0,
                InteriorSubMesh = interiorSubMesh,
                Settings = clamped,
                InputPlanar = m_InputPlanar,
                RootNotes = m_Status,
            };
            for (int g = 1; g <= clamped.Generations; g++)
            {
                int jobs = 1 << (g - 1);
                for (int s = 0; s < jobs; s++)
                {
                    int parent = g == 1 ? 0 : SlotIndex(g - 1, s >> 1);
                    int slot = SlotIndex(g, s);
                    job.Parent = m_Slots[parent].Meshes;
                    job.ParentPieces = m_Slots[parent].Pieces;
                    job.ParentBudget = m_Slots[parent].Budget;
                    job.Share = g == 1 ? ParentShare.All : (s & 1) == 0 ? ParentShare.FirstHalf : ParentShare.SecondHalf;
                    job.Generation = g;
                    job.Output = m_Slots[slot].Meshes;
                    job.OutputPieces = m_Slots[slot].Pieces;
                    job.OutputBudget = m_Slots[slot].Budget;
                    job.Work = m_Workspaces[WorkspaceIndex(g, s)];
                    m_Handles[slot] = ScheduleOrRun(job, m_Handles[parent], schedule);
                }
            }
        }

        // Mass jobs for the count final slots from firstSlot on (each after its slot's last job and the closedness check),
        // then the reserve job and one gather job per slot: the tail every pattern's graph ends with.
        void ScheduleResult(int firstSlot, int count, float density, JobHandle closedHandle, bool schedule,
            ref JobHandle allMass, ref JobHandle reserved, ref JobHandle gathered)
        {
            if (!m_Gathered.IsCreated)
                m_Gathered = new FractureResult(m_Layout, k_Allocator);
            for (int s = 0; s < count; s++)
            {
                int slot = firstSlot + s;
                var mass = new FractureMassJob
                {
                    Meshes = m_Slots[slot].Meshes,
                    Pieces = m_Slots[slot].Pieces,
                    InputClosed = m_InputClosed,
                    Density = density,
                    Sizes = m_Sizes,
                    SizesIndex = s,
                };
                JobHandle massHandle = ScheduleOrRun(mass, Combine(m_Handles[slot], closedHandle, schedule), schedule);
                allMass = Combine(allMass, massHandle, schedule);
            }
            var reserve = new FractureReserveJob
            {
                Sizes = m_Sizes,
                SlotCount = count,
                Meshes = m_Gathered.Meshes,
                Pieces = m_Gathered.Pieces,
            };
            reserved = ScheduleOrRun(reserve, allMass, schedule);
            for (int s = 0; s < count; s++)
            {
                int slot = firstSlot + s;
                var gather = new FractureGatherJob
                {
                    Source = m_Slots[slot].Meshes,
                    SourcePieces = m_Slots[slot].Pieces,
                    Sizes = m_Sizes,
                    Slot = s,
                    Positions = m_Gathered.Meshes.Positions,
                    Attributes = m_Gathered.Meshes.Attributes,
                    Indices = m_Gathered.Meshes.Indices,
                    SubMeshes = m_Gathered.Meshes.SubMeshes,
                    Entries = m_Gathered.Meshes.Entries,
                    Pieces = m_Gathered.Pieces,
                };
                gathered = Combine(gathered, ScheduleOrRun(gather, reserved, schedule), schedule);
            }
        }

        // Schedules job after dependsOn, or (the synchronous path, where every earlier job has already run) runs it
        // now and returns no handle.
        static JobHandle ScheduleOrRun<T>(T job, JobHandle dependsOn, bool schedule) where T : struct, IJob
        {
            if (schedule)
                return job.Schedule(dependsOn);
            job.Run();
            return default;
        }

        // The handle that waits for both a and b; on the synchronous path every job has already run, so there is
        // nothing to combine.
        static JobHandle Combine(JobHandle a, JobHandle b, bool schedule) =>
            schedule ? JobHandle.CombineDependencies(a, b) : default;

        // The slot of the last generation's job s (the root when there are no generations).
        static int FinalSlot(int generations, int job) => generations == 0 ? 0 : SlotIndex(generations, job);

        // Slot 0 is the root; generation g's 2^(g-1) slots follow those of generation g - 1.
        static int SlotIndex(int generation, int job) => (1 << (generation - 1)) + job;

        // A job's first child inherits its workspace (it runs after it); the second takes a fresh one, so no
        // two jobs that may run at once share one.
        static int WorkspaceIndex(int generation, int job)
        {
            if (generation == 1)
                return 0;
            int parent = job >> 1;
            return (job & 1) == 0 ? WorkspaceIndex(generation - 1, parent) : (1 << (generation - 2)) + parent;
        }

        void Prepare(int generations)
        {
            int slots = 1 << generations;
            int workspaces = math.max(1, generations == 0 ? 1 : 1 << (generations - 1));
            EnsureSlots(slots);
            if (m_Workspaces.Length < workspaces)
            {
                var grown = new FractureWorkspace[workspaces];
                Array.Copy(m_Workspaces, grown, m_Workspaces.Length);
                for (int i = m_Workspaces.Length; i < workspaces; i++)
                    grown[i] = new FractureWorkspace(m_Layout, k_Allocator);
                m_Workspaces = grown;
            }
            PrepareShared(workspaces);
        }

        // At least count slots, with a handle each.
        void EnsureSlots(int count)
        {
            if (m_Slots.Length >= count)
                return;
            var grown = new FractureSlot[count];
            Array.Copy(m_Slots, grown, m_Slots.Length);
            for (int i = m_Slots.Length; i < count; i++)
                grown[i] = new FractureSlot(m_Layout, k_Allocator);
            m_Slots = grown;
            m_Handles = new JobHandle[count];
        }

        // The buffers every pattern uses, with room in the sizes for finalSlots final slots.
        void PrepareShared(int finalSlots)
        {
            // A job's Clear(layout) sets the layout of its own copy only: the slots and result kept from a fracture
            // of another mesh take this input's here, or the next jobs would read them with the old stride. (The
            // workspaces need none: every job clears them with the layout before it reads them.)
            for (int i = 0; i < m_Slots.Length; i++)
                m_Slots[i].Meshes.Layout = m_Layout;
            if (m_Gathered.IsCreated)
                m_Gathered.Meshes.Layout = m_Layout;
            if (!m_RootIslands.IsCreated)
                m_RootIslands = new IslandScratch(k_Allocator);
            if (!m_EdgeScratch.IsCreated)
                m_EdgeScratch = new EdgeAnalysisScratch(k_Allocator);
            if (!m_RootEdgeScratch.IsCreated)
                m_RootEdgeScratch = new EdgeAnalysisScratch(k_Allocator);
            int sizes = finalSlots * FractureSizes.Stride;
            if (!m_Sizes.IsCreated || m_Sizes.Length < sizes)
            {
                if (m_Sizes.IsCreated) m_Sizes.Dispose();
                m_Sizes = new NativeArray<int>(sizes, k_Allocator);
            }
            if (!m_Status.IsCreated)
                m_Status = new NativeArray<int>(2, k_Allocator); // [0] the CutStatus, [1] the root's FractureNotes
            if (!m_InputClosed.IsCreated)
                m_InputClosed = new NativeArray<int>(1, k_Allocator);
            if (!m_InputPlanar.IsCreated)
                m_InputPlanar = new NativeArray<int>(1, k_Allocator);
        }

        /// <summary>Waits for any running jobs and frees every buffer (not a result already handed over).</summary>
        public void Dispose()
        {
            if (m_Disposed)
                return;
            m_Handle.Complete();
            m_Pending = false;
            for (int i = 0; i < m_Slots.Length; i++)
                m_Slots[i].Dispose();
            for (int i = 0; i < m_Workspaces.Length; i++)
                m_Workspaces[i].Dispose();
            if (m_RootIslands.IsCreated) m_RootIslands.Dispose();
            if (m_EdgeScratch.IsCreated) m_EdgeScratch.Dispose();
            if (m_RootEdgeScratch.IsCreated) m_RootEdgeScratch.Dispose();
            if (m_Gathered.IsCreated) m_Gathered.Dispose();
            if (m_Status.IsCreated) m_Status.Dispose();
            if (m_InputClosed.IsCreated) m_InputClosed.Dispose();
            if (m_InputPlanar.IsCreated) m_InputPlanar.Dispose();
            if (m_Sizes.IsCreated) m_Sizes.Dispose();
            DisposeVoronoi();
            m_Disposed = true;
        }
    }
}
