// Makes a GameObject break into rigid-body fragments when it is hit hard enough, or when a script says so.
using System;
using System.Collections.Generic;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;
using UnityEngine;

namespace RealtimeDestruction
{
    /// <summary>
    /// Breaks this object's mesh into fragments when a collision exceeds its <see cref="DestructionMaterial"/>'s
    /// strength, or when <see cref="Fracture"/> or <see cref="FractureImmediate"/> is called.
    /// <list type="bullet">
    /// <item>On OnCollisionEnter the impact speed is |relativeVelocity|, the force |impulse| / Time.fixedDeltaTime and
    /// the point the first contact's (GetContact(0), no allocation); <see cref="ImpactResponse.Evaluate"/> decides
    /// whether it breaks and into how many generations (<see cref="ImpactEvaluation"/>).</item>
    /// <item>The mesh is read (MeshFilter.sharedMesh, which is never modified) and the fracture is scheduled on worker
    /// threads at the contact point in the mesh's local space; it is polled every frame, then the fragment meshes are
    /// written (a Burst job) and their collision meshes cooked, both on worker threads and polled the same way, and the
    /// fragments swapped in. The main thread never waits for these jobs, except in <see cref="FractureImmediate"/>.</item>
    /// <item>The original is deactivated, or destroyed if <see cref="DestroyOriginal"/> is set; a fragment that breaks
    /// again goes back to the <see cref="FragmentPool"/>. Then <see cref="Fractured"/> and <see cref="OnFractured"/> are
    /// raised with the fragments.</item>
    /// <item>Fragments can be destructible in turn with the generations left, down to the material's minimum fragment
    /// size (<see cref="FragmentsAreDestructible"/>).</item>
    /// </list>
    /// One fracture at a time: requests while one is under way, or after the object has broken, are refused (also
    /// from inside the events). Works on rotated, scaled and non-uniformly scaled objects and on meshes with several
    /// submeshes and materials. The mesh must be readable (Read/Write enabled in its import settings).
    /// </summary>
    [RequireComponent(typeof(MeshFilter))]
    [DisallowMultipleComponent]
    [AddComponentMenu("Realtime Destruction/Destructible")]
    [HelpURL(DocumentationLinks.Destructible)]
    public sealed class Destructible : MonoBehaviour
    {
        enum State
        {
            Intact,
            Fracturing,
            Writing,
            Baking,
            Fractured,
        }

        [SerializeField, Tooltip("How strong the object is, how finely it shatters and how its fragments look. Without one it never breaks.")]
        DestructionMaterial m_Material;

        [SerializeField, Tooltip("Break when a collision is hard enough. Needs a Collider, and a Rigidbody on this object or the one hitting it.")]
        bool m_BreakOnCollision = true;

        [SerializeField, Tooltip("Destroy this GameObject after it breaks, instead of deactivating it. Its mesh asset is never modified either way.")]
        bool m_DestroyOriginal;

        [SerializeField, Tooltip("Give fragments a Destructible too, so they can break again with the generations left, down to the material's minimum fragment size.")]
        bool m_FragmentsAreDestructible = true;

        [SerializeField, Tooltip("Seconds during which new fragments ignore collisions for breaking: they touch each other and the ground when they appear.")]
        float m_FragmentArmingDelay = 0.25f;

        [SerializeField, Tooltip("Seed of the fracture pattern; 0 picks a different one for each fracture.")]
        int m_Seed;

        [SerializeField, Tooltip("Invoked after the object has broken, with the fragments that replaced it.")]
        FractureEvent m_OnFractured = new FractureEvent();

        [SerializeField, HideInInspector]
        int m_GenerationsUsed;

        State m_State;
        bool m_IsFragment;
        bool m_ReportedUnusableMesh;
        float m_ArmedAt;
        FractureOperation m_Operation;
        MeshBuffers m_Input;
        FragmentBatch m_Batch;
        FragmentSpawner.Impact m_Impact;
        FractureNotes m_Notes;

        /// <summary>Raised after the object has broken and its fragments are in the scene (after the original was
        /// deactivated or destroyed), before <see cref="OnFractured"/>.</summary>
        public event Action<FractureReport> Fractured;

        /// <summary>The serialized event raised after <see cref="Fractured"/>.</summary>
        public FractureEvent OnFractured => m_OnFractured;

        /// <summary>The material; null means the object never breaks.</summary>
        public DestructionMaterial Material
        {
            get => m_Material;
            set => m_Material = value;
        }

        /// <summary>Whether collisions break it (scripts can always call <see cref="Fracture"/>).</summary>
        public bool BreakOnCollision
        {
            get => m_BreakOnCollision;
            set => m_BreakOnCollision = value;
        }

        /// <summary>Destroy the GameObject after it breaks, rather than deactivate it.</summary>
        public bool DestroyOriginal
        {
            get => m_DestroyOriginal;
            set => m_DestroyOriginal = value;
        }

        /// <summary>Whether fragments get a Destructible of their own.</summary>
        public bool FragmentsAreDestructible
        {
            get => m_FragmentsAreDestructible;
            set => m_FragmentsAreDestructible = value;
        }

        /// <summary>Fixed seed of the fracture pattern; 0 for a new one each time.</summary>
        public int Seed
        {
            get => m_Seed;
            set => m_Seed = value;
        }

        /// <summary>Generations of cuts spent by the fractures this object came from (0 for an original object).</summary>
        public int GenerationsUsed => m_GenerationsUsed;

        /// <summary>Generations this object may still be cut into (0 without a material).</summary>
        public int GenerationsLeft =>
            m_Material != null ? ImpactEvaluation.GenerationsLeft(m_Material.Properties, m_GenerationsUsed) : 0;

        /// <summary>True from the moment a fracture is scheduled until the fragments are in.</summary>
        public bool IsFracturing => m_State == State.Fracturing || m_State == State.Writing || m_State == State.Baking;

        /// <summary>True once the object has broken.</summary>
        public bool IsFractured => m_State == State.Fractured;

        /// <summary>True for a fragment of an earlier fracture.</summary>
        public bool IsFragment => m_IsFragment;

        /// <summary>
        /// Breaks the object at <paramref name="worldPoint"/>, hit along <paramref name="worldDirection"/>, asynchronously:
        /// the fragments appear a few frames later (see <see cref="Fractured"/>). It breaks whatever the speed (the caller
        /// decided); <paramref name="impactSpeed"/> (m/s) sets how finely, as a collision at that speed would, with at
        /// least one generation (<see cref="ImpactEvaluation.ScriptedGenerations"/>). Returns false, doing nothing, when
        /// there is no material, no generation left, no readable mesh, or a fracture already under way or done.
        /// </summary>
        public bool Fracture(Vector3 worldPoint, Vector3 worldDirection, float impactSpeed)
        {
            if (m_State != State.Intact || m_Material == null)
                return false;
            int generations = ImpactEvaluation.ScriptedGenerations(m_Material.Properties, impactSpeed, m_GenerationsUsed);
            return Begin(worldPoint, worldDirection, impactSpeed, generations, false, out _);
        }

        /// <summary>
        /// As <see cref="Fracture"/>, but now: the fracture runs, the fragments are made and swapped in before this
        /// returns (the main thread waits for the jobs). Returns the report, or null when nothing broke.
        /// </summary>
        public FractureReport FractureImmediate(Vector3 worldPoint, Vector3 worldDirection, float impactSpeed)
        {
            if (m_State != State.Intact || m_Material == null)
                return null;
            int generations = ImpactEvaluation.ScriptedGenerations(m_Material.Properties, impactSpeed, m_GenerationsUsed);
            Begin(worldPoint, worldDirection, impactSpeed, generations, true, out FractureReport report);
            return report;
        }

        /// <summary>Makes a pooled fragment's component a destructible fragment of <paramref name="material"/>.</summary>
        internal void ConfigureAsFragment(DestructionMaterial material, int generationsUsed, bool breakOnCollision, float armedAt)
        {
            Cancel();
            m_State = State.Intact;
            m_IsFragment = true;
            m_Material = material;
            m_GenerationsUsed = generationsUsed;
            m_BreakOnCollision = breakOnCollision;
            m_FragmentsAreDestructible = true;
            m_DestroyOriginal = false;
            m_Seed = 0;
            m_ArmedAt = armedAt;
            m_ReportedUnusableMesh = false;
            Fractured = null;
            m_OnFractured.RemoveAllListeners();
        }

        /// <summary>Makes a pooled fragment's component inert (no material, no collision breaking).</summary>
        internal void Disarm()
        {
            Cancel();
            m_State = State.Intact;
            m_IsFragment = true;
            m_Material = null;
            m_BreakOnCollision = false;
            Fractured = null;
            m_OnFractured.RemoveAllListeners();
        }

        void OnCollisionEnter(Collision collision)
        {
            if (!m_BreakOnCollision || m_State != State.Intact || m_Material == null || Time.time < m_ArmedAt)
                return;
            if (collision.contactCount == 0)
                return;
            ImpactInfo impact = ImpactEvaluation.FromCollision(collision.relativeVelocity, collision.impulse, Time.fixedDeltaTime);
            int generations = ImpactEvaluation.CollisionGenerations(m_Material.Properties, impact, m_GenerationsUsed);
            if (generations <= 0)
                return;
            ContactPoint contact = collision.GetContact(0);
            Vector3 center = TryGetComponent(out Renderer bodyRenderer) ? bodyRenderer.bounds.center : transform.position;
            Vector3 direction = (Vector3)ImpactEvaluation.IntoObject(contact.normal, contact.point, center);
            Begin(contact.point, direction, impact.RelativeSpeed, generations, false, out _);
        }

        void Update()
        {
            try
            {
                if (m_State == State.Fracturing && m_Operation.IsCompleted)
                {
                    // Read in place (no copy of the pieces): the fragment meshes are written from the operation's
                    // own buffers on worker threads, so the operation is kept until they are.
                    if (!Prepare(m_Operation.CompleteInPlace()))
                        ReleaseOperation();
                }
                else if (m_State == State.Writing && m_Batch.IsWritten)
                {
                    m_Batch.CompleteWrite();
                    ReleaseOperation();
                    m_Batch.ScheduleBake();
                    m_State = State.Baking;
                }
                else if (m_State == State.Baking && m_Batch.IsReady)
                {
                    Finish();
                }
            }
            catch (Exception e)
            {
                Debug.LogException(e, this);
                Cancel();
            }
        }

        void OnDisable()
        {
            Cancel();
        }

        void OnDestroy()
        {
            Cancel();
        }

        void Reset()
        {
            m_Material = null;
            m_BreakOnCollision = true;
            m_DestroyOriginal = false;
            m_FragmentsAreDestructible = true;
            m_FragmentArmingDelay = 0.25f;
            m_Seed = 0;
        }

        void OnValidate()
        {
            m_FragmentArmingDelay = Mathf.Max(0f, m_FragmentArmingDelay);
        }

        /// <summary>Reads the mesh and runs (immediate) or schedules the fracture. False when it cannot start.</summary>
        bool Begin(Vector3 worldPoint, Vector3 worldDirection, float impactSpeed, int generations, bool immediate,
            out FractureReport report)
        {
            report = null;
            if (m_State != State.Intact || m_Material == null || generations <= 0)
                return false;
            Mesh mesh = TryGetComponent(out MeshFilter filter) ? filter.sharedMesh : null;
            if (!CanRead(mesh))
                return false;

            Transform t = transform;
            float4x4 localToWorld = t.localToWorldMatrix;
            Vector3 direction = worldDirection.sqrMagnitude > 0f ? worldDirection.normalized : Vector3.zero;
            FractureSettings settings = ImpactEvaluation.Settings(m_Material.Settings, generations,
                ImpactEvaluation.Seed(m_Seed, GetInstanceID(), Time.frameCount), t.InverseTransformPoint(worldPoint),
                t.InverseTransformVector(direction), FragmentPhysics.VolumeScale(localToWorld));
            m_Impact = new FragmentSpawner.Impact
            {
                Point = worldPoint,
                Direction = direction,
                Speed = impactSpeed,
                Generations = generations,
                Pattern = settings.Pattern,
            };

            // The fracture reads the input until it completes, so the buffers live as long as the operation.
            MeshBuffers input = MeshBridge.Read(mesh, Allocator.Persistent);
            // The operation comes from a shared pool and goes back once the fragment meshes are written. A failure
            // anywhere below leaves the object intact, with nothing allocated and no job running.
            m_Input = input;
            m_Operation = SharedFractureOperations.Rent();
            try
            {
                if (!immediate)
                {
                    m_Operation.Schedule(m_Input, settings);
                    m_State = State.Fracturing;
                    return true;
                }
                bool broke = Prepare(m_Operation.Run(m_Input, settings).CompleteInPlace());
                if (broke)
                    m_Batch.CompleteWrite();
                ReleaseOperation();
                if (!broke)
                    return false;
                m_Batch.ScheduleBake();
                m_Batch.CompleteBake();
                report = Finish();
                return true;
            }
            catch
            {
                if (m_State != State.Fractured)
                    Cancel(); // the batch first, then the operation and the input
                throw;
            }
        }

        /// <summary>False, with one error logged per object, when there is no mesh or it cannot be read.</summary>
        bool CanRead(Mesh mesh)
        {
            string problem = null;
            if (mesh == null)
                problem = "Destructible '" + name + "' has no mesh to fracture (its MeshFilter is empty).";
            else if (!mesh.isReadable)
                problem = MeshBridge.NotReadableMessage(mesh);
            if (problem == null)
                return true;
            if (!m_ReportedUnusableMesh)
                Debug.LogError(problem, this);
            m_ReportedUnusableMesh = true;
            return false;
        }

        /// <summary>Starts turning a finished fracture into meshes (<see cref="m_Batch"/>, written on worker threads
        /// from <paramref name="result"/>, which must stay alive until they are); false, back to intact, when it did not
        /// break the object.</summary>
        bool Prepare(in FractureResult result)
        {
            if (result.Status != CutStatus.Valid)
            {
                Debug.LogWarning("Destructible '" + name + "' could not be fractured: " + CutStatusText.Describe(result.Status), this);
                m_State = State.Intact;
                return false;
            }
            if (result.Count < 2)
            {
                m_State = State.Intact; // every cut missed: nothing broke
                return false;
            }
            m_Notes = result.Notes;
            if ((result.Notes & FractureNotes.SectionUncapped) != 0)
                Debug.LogWarning("Destructible '" + name + "': a Voronoi section could not be capped, so at least one " +
                    "fragment is open and the fragments' volumes need not add up to the object's (FractureNotes.SectionUncapped).", this);
            m_Batch = FragmentBatch.Create(result, name, transform.localToWorldMatrix);
            if (m_Batch.Count == 0)
            {
                m_Batch.Dispose();
                m_Batch = null;
                m_State = State.Intact;
                return false;
            }
            m_State = State.Writing;
            return true;
        }

        FractureReport Finish()
        {
            // A cooking that failed throws here, while the object is still fracturing: it goes back to intact.
            m_Batch.CompleteBake();
            m_State = State.Fractured;
            var rebreak = new FragmentSpawner.Rebreak
            {
                Enabled = m_FragmentsAreDestructible,
                BreakOnCollision = m_BreakOnCollision,
                GenerationsUsed = m_GenerationsUsed + m_Impact.Generations,
                ArmedAt = Time.time + m_FragmentArmingDelay,
            };
            List<Fragment> fragments = FragmentSpawner.Spawn(this, m_Material, m_Batch, m_Impact, rebreak, out float totalMass);
            m_Batch.Dispose();
            m_Batch = null;
            var report = new FractureReport(this, fragments, m_Impact.Point, m_Impact.Direction, m_Impact.Speed,
                m_Impact.Generations, totalMass, m_Impact.Pattern, m_Notes);
            // A kept original is deactivated before the events. One to destroy is destroyed after them, so listeners
            // see it alive in Edit Mode too, where only DestroyImmediate is allowed (ObjectUtility.Destroy; in Play
            // Mode Destroy waits for the frame's end anyway). A fragment goes back to the pool only after them, since
            // the pool clears its listeners.
            bool destroy = m_DestroyOriginal && !m_IsFragment;
            if (!destroy)
                gameObject.SetActive(false);
            try
            {
                Fractured?.Invoke(report);
                m_OnFractured.Invoke(report);
            }
            finally
            {
                if (destroy)
                    ObjectUtility.Destroy(gameObject);
            }
            if (m_IsFragment && TryGetComponent(out Fragment fragment))
                FragmentPool.Release(fragment);
            return report;
        }

        /// <summary>Returns the fracture operation to the shared pool (waiting for its jobs), then frees its input.</summary>
        void ReleaseOperation()
        {
            if (m_Operation != null)
            {
                SharedFractureOperations.Return(m_Operation);
                m_Operation = null;
            }
            if (m_Input.IsCreated)
                m_Input.Dispose();
            m_Input = default;
        }

        /// <summary>Drops a fracture under way (jobs completed, memory and meshes freed); an intact or broken object
        /// keeps its state.</summary>
        void Cancel()
        {
            // The batch first: while its meshes are being written it reads the operation's buffers.
            if (m_Batch != null)
            {
                m_Batch.Dispose();
                m_Batch = null;
            }
            ReleaseOperation();
            if (IsFracturing)
                m_State = State.Intact;
        }
    }
}
