// The meshes of a finished fracture, waiting for their collision meshes to be cooked before they become fragments.
using System;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;
using UnityEngine;

namespace RealtimeDestruction
{
    /// <summary>
    /// Between a completed fracture and its fragments: the pieces that can be spawned (see
    /// <see cref="FragmentPhysics.IsSpawnable"/>), their new Unity meshes, and the job cooking their convex collision
    /// meshes (<see cref="CollisionBakeJob"/>). Owns the meshes until <see cref="TakeMeshes"/>; disposing it before then
    /// destroys them. Main thread only.
    /// </summary>
    sealed class FragmentBatch : IDisposable
    {
        Mesh[] m_Meshes;
        FracturePiece[] m_Pieces;
        NativeArray<int> m_MeshIds;
        JobHandle m_Bake;
        bool m_Baking;

        FragmentBatch(Mesh[] meshes, FracturePiece[] pieces)
        {
            m_Meshes = meshes;
            m_Pieces = pieces;
        }

        public int Count => m_Pieces.Length;
        public FracturePiece[] Pieces => m_Pieces;

        /// <summary>True once the collision meshes are cooked (or when none were scheduled).</summary>
        public bool IsReady => !m_Baking || m_Bake.IsCompleted;

        /// <summary>
        /// The spawnable pieces of <paramref name="result"/>, for an object whose local-to-world matrix is
        /// <paramref name="localToWorld"/>, as meshes named after <paramref name="name"/>. The result is only read; the
        /// caller still disposes it.
        /// </summary>
        public static FragmentBatch Create(in FractureResult result, string name, float4x4 localToWorld)
        {
            int count = result.Count;
            int spawnable = 0;
            var keep = new bool[count];
            for (int i = 0; i < count; i++)
            {
                FracturePiece piece = result.Pieces[i];
                keep[i] = !piece.Bounds.IsEmpty && result.Meshes.Entries[i].IndexCount > 0 &&
                          FragmentPhysics.IsSpawnable(FragmentPhysics.WorldSize(piece.Bounds.Size, localToWorld));
                if (keep[i])
                    spawnable++;
            }

            var pieces = new FracturePiece[spawnable];
            Mesh[] meshes;
            if (spawnable == count)
            {
                for (int i = 0; i < count; i++)
                    pieces[i] = result.Pieces[i];
                meshes = MeshBridge.CreateMeshes(result.Meshes, name + " fragment");
            }
            else
            {
                var kept = new MeshBatch(result.Meshes.Layout, result.Meshes.Positions.Length,
                    result.Meshes.Indices.Length, Allocator.TempJob);
                try
                {
                    int k = 0;
                    for (int i = 0; i < count; i++)
                    {
                        if (!keep[i])
                            continue;
                        kept.AddFrom(result.Meshes, i);
                        pieces[k++] = result.Pieces[i];
                    }
                    meshes = MeshBridge.CreateMeshes(kept, name + " fragment");
                }
                finally
                {
                    kept.Dispose();
                }
            }
            return new FragmentBatch(meshes, pieces);
        }

        /// <summary>Starts cooking the convex collision meshes on worker threads.</summary>
        public void ScheduleBake()
        {
            if (m_Baking || m_Meshes.Length == 0)
                return;
            m_MeshIds = new NativeArray<int>(m_Meshes.Length, Allocator.Persistent);
            for (int i = 0; i < m_Meshes.Length; i++)
                m_MeshIds[i] = m_Meshes[i].GetInstanceID();
            m_Bake = new CollisionBakeJob { MeshIds = m_MeshIds, Convex = true }.Schedule(m_Meshes.Length, 1);
            m_Baking = true;
            JobHandle.ScheduleBatchedJobs();
        }

        /// <summary>Waits for the cooking (if any) and frees its data.</summary>
        public void CompleteBake()
        {
            if (!m_Baking)
                return;
            m_Bake.Complete();
            m_MeshIds.Dispose();
            m_Baking = false;
        }

        /// <summary>Hands the meshes over (the fragments own them from now on); the batch keeps none.</summary>
        public Mesh[] TakeMeshes()
        {
            CompleteBake();
            Mesh[] meshes = m_Meshes;
            m_Meshes = Array.Empty<Mesh>();
            return meshes;
        }

        public void Dispose()
        {
            CompleteBake();
            foreach (Mesh mesh in m_Meshes)
                ObjectUtility.Destroy(mesh);
            m_Meshes = Array.Empty<Mesh>();
        }
    }
}
