// Cooks the collision meshes of new fragments on worker threads, so assigning them to MeshColliders is cheap.
using Unity.Collections;
using Unity.Jobs;
using UnityEngine;

namespace RealtimeDestruction
{
    /// <summary>
    /// Physics.BakeMesh for each mesh instance ID of <see cref="MeshIds"/> (Unity's documented pattern for cooking off
    /// the main thread). The cooking options are Physics.BakeMesh(int, bool)'s defaults, which are also a new
    /// MeshCollider's, so a collider given the mesh afterwards reuses the cooked data instead of cooking again.
    /// </summary>
    struct CollisionBakeJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<int> MeshIds;
        public bool Convex;

        public void Execute(int index)
        {
            Physics.BakeMesh(MeshIds[index], Convex);
        }
    }
}
