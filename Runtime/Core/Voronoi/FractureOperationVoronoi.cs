// The job graph of a Voronoi fracture: the root, the sites, one job per cell, then the same mass and gather jobs.
using System;
using Unity.Collections;
using Unity.Jobs;
using Unity.Jobs.LowLevel.Unsafe;
using Unity.Mathematics;

namespace RealtimeDestruction.Core
{
    public sealed partial class FractureOperation
    {
        VoronoiWorkspace[] m_VoronoiWorkspaces = new VoronoiWorkspace[0];
        NativeList<float3> m_Sites;
        // The tree over the cells (VoronoiTree): its nodes (first rank, end rank, parent) and the cell of each rank; the
        // grid over the root's triangles.
        NativeList<int3> m_TreeNodes;
        NativeList<int> m_CellOfRank;
        VoronoiTriangleGrid m_TriangleGrid;

        /// <summary>How many chains of cell jobs (each with its own workspace) per thread when several threads run
        /// them: the job system gives a free thread whichever chain's next cell is ready, so a thread that drew light
        /// cells takes over cells a heavy chain would otherwise leave to its own thread at the end.</summary>
        const int k_VoronoiChainsPerThread = 2;

        /// <summary>
        /// A <see cref="FracturePattern.Voronoi"/> fracture: the <see cref="FractureRootJob"/> (checks the input, writes
        /// its connected parts into slot 0) and beside it the <see cref="InputClosedJob"/>; then a
        /// <see cref="VoronoiSitesJob"/> and the <see cref="VoronoiTreeJob"/> (ranks the cells), and beside them the
        /// <see cref="VoronoiTriangleGridJob"/>s (the grid over the root's triangles: a prepare step, four chunks counted in
        /// parallel, a sum, four chunks filled in parallel); then one <see cref="VoronoiCellJob"/> per requested cell, the
        /// cell of rank r into slot 1 + r, all in parallel except that jobs sharing one of the workspaces (two per thread
        /// when worker threads run them, one on the main thread alone) run one after the other; then per cell the mass job,
        /// the reserve job and per cell the gather job, as for the planes. Every cell job starts as soon as the sites
        /// are drawn, the grid built and the input checked, so every worker is busy from the first cell; each writes only
        /// its own slot, so the pieces do not depend on the workers.
        /// </summary>
        void BuildVoronoi(in MeshBuffers input, in FractureSettings settings, JobHandle dependsOn, bool schedule)
        {
            var clamped = settings;
            clamped.MaxPieces = math.max(1, settings.MaxPieces);
            clamped.CellCount = VoronoiSites.Requested(clamped);
            int cells = clamped.CellCount;
            int threads = schedule ? JobsUtility.JobWorkerCount + 1 : 1;
            int chains = threads > 1 ? math.clamp(k_VoronoiChainsPerThread * threads, 1, cells) : 1;
            m_Layout = input.Layout;
            PrepareVoronoi(cells, input.IndexCount / 3, chains);

            for (int i = 0; i <= cells; i++)
                m_Handles[i] = default;
            JobHandle closedHandle = default, sitesHandle = default, treeHandle = default, gridHandle = default,
                allMass = default, reserved = default, gathered = default;
            try
            {
                closedHandle = ScheduleRoot(input, clamped, dependsOn, schedule);
                var sites = new VoronoiSitesJob { RootPieces = m_Slots[0].Pieces, Settings = clamped, Sites = m_Sites };
                sitesHandle = ScheduleOrRun(sites, m_Handles[0], schedule);
                var tree = new VoronoiTreeJob { Sites = m_Sites, Nodes = m_TreeNodes, CellOfRank = m_CellOfRank };
                treeHandle = ScheduleOrRun(tree, sitesHandle, schedule);
                ScheduleGrid(m_Handles[0], schedule, ref gridHandle);

                // The cells read whether the input is closed (a closed input's cut that cannot close its section is put
                // off), so they wait for the closedness check as well as the tree and the grid. The cell of rank r runs on
                // workspace r % chains after the cell of rank r - chains.
                JobHandle after = Combine(Combine(treeHandle, closedHandle, schedule), gridHandle, schedule);
                // One job value, its per-cell fields set before each is handed over (by value): a cell job is about
                // 9 KB of container handles (its workspace's), and a fresh one per cell would be cleared first each time.
                var job = new VoronoiCellJob
                {
                    Root = m_Slots[0].Meshes,
                    RootPieces = m_Slots[0].Pieces,
                    Grid = m_TriangleGrid,
                    RootBudget = m_Slots[0].Budget,
                    Sites = m_Sites,
                    InputClosed = m_InputClosed,
                    CellOfRank = m_CellOfRank,
                    InteriorSubMesh = input.SubMeshes.Length,
                    Settings = clamped,
                };
                for (int rank = 0; rank < cells; rank++)
                {
                    JobHandle dependsOnJobs = rank >= chains ? Combine(after, m_Handles[1 + rank - chains], schedule) : after;
                    job.Rank = rank;
                    job.Output = m_Slots[1 + rank].Meshes;
                    job.OutputPieces = m_Slots[1 + rank].Pieces;
                    job.Work = m_VoronoiWorkspaces[rank % chains];
                    job.Notes = m_Slots[1 + rank].Notes;
                    m_Handles[1 + rank] = ScheduleOrRun(job, dependsOnJobs, schedule);
                }
                ScheduleResult(1, cells, clamped.Density, closedHandle, schedule, ref allMass, ref reserved, ref gathered);
            }
            catch
            {
                sitesHandle.Complete();
                treeHandle.Complete();
                gridHandle.Complete();
                CompleteStarted(cells + 1, closedHandle, allMass, reserved, gathered);
                throw;
            }
            m_NotingCells = cells;
            Started(gathered, schedule);
        }

        // The grid's steps (VoronoiTriangleGridJob): prepare, the chunks' counts in parallel, the sum, the chunks' fills in
        // parallel. `built` waits for every step scheduled so far (a Schedule that throws part way completes it), and in
        // the end for the whole build.
        void ScheduleGrid(JobHandle root, bool schedule, ref JobHandle built)
        {
            var job = VoronoiTriangleGridJob.For(m_Slots[0].Meshes, m_TriangleGrid, VoronoiTriangleGridJob.PrepareStep, 0);
            JobHandle prepared = ScheduleOrRun(job, root, schedule);
            built = prepared;
            job.Step = VoronoiTriangleGridJob.CountStep;
            JobHandle counted = ScheduleChunks(job, prepared, schedule, ref built);
            job.Step = VoronoiTriangleGridJob.SumStep;
            JobHandle summed = ScheduleOrRun(job, counted, schedule);
            built = Combine(built, summed, schedule);
            job.Step = VoronoiTriangleGridJob.FillStep;
            JobHandle filled = ScheduleChunks(job, summed, schedule, ref built);
            built = filled;
        }

        // One job per chunk of the grid's step `job.Step`, each after `after`; returns them combined, and combines them
        // into `built` as they are scheduled.
        JobHandle ScheduleChunks(VoronoiTriangleGridJob job, JobHandle after, bool schedule, ref JobHandle built)
        {
            JobHandle all = default;
            for (int k = 0; k < VoronoiTriangleGrid.Chunks; k++)
            {
                job.Chunk = k;
                JobHandle h = ScheduleOrRun(job, after, schedule);
                all = k == 0 ? h : Combine(all, h, schedule);
                built = Combine(built, h, schedule);
            }
            return all;
        }

        void PrepareVoronoi(int cells, int triangles, int chains)
        {
            if (!m_TreeNodes.IsCreated)
            {
                m_TreeNodes = new NativeList<int3>(2 * FractureSettings.MaxCells, k_Allocator);
                m_CellOfRank = new NativeList<int>(FractureSettings.MaxCells, k_Allocator);
                m_TriangleGrid = new VoronoiTriangleGrid(k_Allocator);
            }
            VoronoiTree.Layout(cells, triangles, ref m_TreeNodes);
            EnsureSlots(cells + 1);
            if (m_VoronoiWorkspaces.Length < chains)
            {
                var grown = new VoronoiWorkspace[chains];
                Array.Copy(m_VoronoiWorkspaces, grown, m_VoronoiWorkspaces.Length);
                for (int i = m_VoronoiWorkspaces.Length; i < chains; i++)
                    grown[i] = new VoronoiWorkspace(m_Layout, k_Allocator);
                m_VoronoiWorkspaces = grown;
            }
            if (!m_Sites.IsCreated)
                m_Sites = new NativeList<float3>(FractureSettings.MaxCells, k_Allocator);
            PrepareShared(cells);
        }

        void DisposeVoronoi()
        {
            for (int i = 0; i < m_VoronoiWorkspaces.Length; i++)
                m_VoronoiWorkspaces[i].Dispose();
            if (m_Sites.IsCreated) m_Sites.Dispose();
            if (m_TreeNodes.IsCreated) m_TreeNodes.Dispose();
            if (m_CellOfRank.IsCreated) m_CellOfRank.Dispose();
            if (m_TriangleGrid.IsCreated) m_TriangleGrid.Dispose();
        }
    }
}
