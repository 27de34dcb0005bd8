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

        /// <summary>
        /// A <see cref="FracturePattern.Voronoi"/> fracture: the <see cref="FractureRootJob"/> (checks the input, writes
        /// its connected parts into slot 0) and beside it the <see cref="InputClosedJob"/>; then a
        /// <see cref="VoronoiSitesJob"/>; then one <see cref="VoronoiCellJob"/> per requested cell, cell c into slot
        /// 1 + c, all after the sites and the closedness check and in parallel, except that cells sharing one of the
        /// workspaces (one per worker thread plus the main thread) run one after the other; then per cell the mass job,
        /// the reserve job and per cell the gather job, as for the planes. Every cell job starts as soon as the sites
        /// are drawn and the input checked, so every worker is busy from the first cell; each writes only its own slot,
        /// so the pieces do not depend on the workers.
        /// </summary>
        void BuildVoronoi(in MeshBuffers input, in FractureSettings settings, JobHandle dependsOn, bool schedule)
        {
            var clamped = settings;
            clamped.MaxPieces = math.max(1, settings.MaxPieces);
            clamped.CellCount = VoronoiSites.Requested(clamped);
            int cells = clamped.CellCount;
            int chains = schedule ? math.clamp(JobsUtility.JobWorkerCount + 1, 1, cells) : 1;
            m_Layout = input.Layout;
            PrepareVoronoi(cells, chains);

            for (int i = 0; i <= cells; i++)
                m_Handles[i] = default;
            JobHandle closedHandle = default, sitesHandle = default, allMass = default, reserved = default, gathered = default;
            try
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
                var closed = new InputClosedJob { Input = input, Closed = m_InputClosed, Scratch = m_EdgeScratch };
                closedHandle = ScheduleOrRun(closed, dependsOn, schedule);
                var sites = new VoronoiSitesJob { RootPieces = m_Slots[0].Pieces, Settings = clamped, Sites = m_Sites };
                sitesHandle = ScheduleOrRun(sites, m_Handles[0], schedule);

                // The cells read whether the input is closed (a closed input's cut that cannot close its section is put
                // off), so they wait for the closedness check as well as the sites.
                JobHandle cellsAfter = Combine(sitesHandle, closedHandle, schedule);
                int interior = input.SubMeshes.Length;
                for (int c = 0; c < cells; c++)
                {
                    var job = new VoronoiCellJob
                    {
                        Parent = m_Slots[0].Meshes,
                        ParentPieces = m_Slots[0].Pieces,
                        Sites = m_Sites,
                        InputClosed = m_InputClosed,
                        Cell = c,
                        InteriorSubMesh = interior,
                        Settings = clamped,
                        Output = m_Slots[1 + c].Meshes,
                        OutputPieces = m_Slots[1 + c].Pieces,
                        Work = m_VoronoiWorkspaces[c % chains],
                        Notes = m_Slots[1 + c].Notes,
                    };
                    JobHandle after = c >= chains ? Combine(cellsAfter, m_Handles[1 + c - chains], schedule) : cellsAfter;
                    m_Handles[1 + c] = ScheduleOrRun(job, after, schedule);
                }
                ScheduleResult(1, cells, clamped.Density, closedHandle, schedule, ref allMass, ref reserved, ref gathered);
            }
            catch
            {
                for (int i = 0; i <= cells; i++)
                    m_Handles[i].Complete();
                closedHandle.Complete();
                sitesHandle.Complete();
                allMass.Complete();
                reserved.Complete();
                gathered.Complete();
                m_Pending = false;
                m_HasResult = false;
                throw;
            }
            m_Handle = gathered;
            m_NotingCells = cells;
            m_Pending = schedule;
            m_HasResult = true;
            if (schedule)
                JobHandle.ScheduleBatchedJobs();
        }

        void PrepareVoronoi(int cells, int chains)
        {
            EnsureSlots(1 + cells);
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
        }
    }
}
