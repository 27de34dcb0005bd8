// Destructible's state machine on the stand-ins with its jobs really running: intact, fracturing, writing, baking,
// fractured; refused requests; fragments' generations and minimum size; the failure paths.
using System;
using System.Collections.Generic;
using System.Reflection;
using NUnit.Framework;
using RealtimeDestruction.Core;
using Unity.Collections;
using Unity.Mathematics;
using UnityEngine;
using UnityStandIns;
using Object = UnityEngine.Object;

namespace RealtimeDestruction.Tests.DotNet.Runtime
{
    // A job that never finishes fails its test after two minutes instead of hanging the run.
    [Timeout(120000)]
    public class DestructibleStateTests
    {
        // The stand-ins have no player loop: the tests send Update as Unity would, by name, once per frame.
        static readonly MethodInfo s_Update = typeof(Destructible).GetMethod("Update", BindingFlags.Instance | BindingFlags.NonPublic);
        static readonly FieldInfo s_State = typeof(Destructible).GetField("m_State", BindingFlags.Instance | BindingFlags.NonPublic);

        static readonly Vector3 s_Down = new Vector3(0f, -1f, 0f);

        readonly List<Object> m_Created = new List<Object>();

        [SetUp]
        public void SetUp()
        {
            PhysicsStandIn.Reset();
            StandInLog.Clear();
        }

        [TearDown]
        public void TearDown()
        {
            PhysicsStandIn.Reset();
            foreach (Object o in m_Created)
                if (o != null)
                    Object.DestroyImmediate(o);
            m_Created.Clear();
            StandInLog.Clear();
        }

        static string StateOf(Destructible d) => s_State.GetValue(d).ToString();

        Destructible MakeBox(float3 size, DestructionMaterial material, bool readable = true, bool insideOut = false)
        {
            var go = new GameObject("box");
            m_Created.Add(go);
            var destructible = go.AddComponent<Destructible>();
            var mesh = new Mesh { name = "box mesh" };
            m_Created.Add(mesh);
            MeshBuffers box = BoxShape.Create(size, Allocator.Temp);
            if (insideOut)
                for (int i = 0; i < box.Indices.Length; i += 3)
                    (box.Indices[i + 1], box.Indices[i + 2]) = (box.Indices[i + 2], box.Indices[i + 1]);
            MeshBridge.Write(box, mesh);
            box.Dispose();
            if (!readable)
                mesh.UploadMeshData(true);
            go.GetComponent<MeshFilter>().sharedMesh = mesh;
            go.AddComponent<MeshRenderer>();
            destructible.Material = material;
            destructible.Seed = 7;
            return destructible;
        }

        DestructionMaterial Material(int maxGenerations, float minFragmentSize)
        {
            DestructionMaterial material = DestructionMaterial.CreatePreset(MaterialPresetId.Glass);
            m_Created.Add(material);
            DestructionMaterialSettings settings = material.Settings;
            DestructionProperties properties = settings.Properties;
            properties.MaxGenerations = maxGenerations;
            properties.MinFragmentSize = minFragmentSize;
            settings.Properties = properties;
            material.Settings = settings;
            return material;
        }

        // Sends Update until the object leaves the fracture, recording every state seen; bounded, so a stuck state fails.
        static List<string> RunToEnd(Destructible d, int maxFrames = 20000)
        {
            var states = new List<string> { StateOf(d) };
            for (int frame = 0; frame < maxFrames && d.IsFracturing; frame++)
            {
                s_Update.Invoke(d, null);
                string state = StateOf(d);
                if (state != states[states.Count - 1])
                    states.Add(state);
                if (d.IsFracturing)
                    System.Threading.Thread.Sleep(0);
            }
            Assert.That(d.IsFracturing, Is.False, "the fracture ended within the frames allowed");
            return states;
        }

        [Test]
        public void ScheduledFracture_GoesThroughEveryState_InOrder_AndSwapsInTheFragments()
        {
            Destructible d = MakeBox(new float3(1f), Material(3, 0.01f));
            var reports = new List<FractureReport>();
            d.Fractured += reports.Add;
            Assert.That(StateOf(d), Is.EqualTo("Intact"));
            Assert.That(d.Fracture(new Vector3(0f, 0.5f, 0f), s_Down, 20f), Is.True, "starts");
            Assert.That(StateOf(d), Is.EqualTo("Fracturing"));
            Assert.That(d.IsFracturing, Is.True);

            List<string> states = RunToEnd(d);
            Assert.That(states, Is.EqualTo(new[] { "Fracturing", "Writing", "Baking", "Fractured" }), "every state, in order");
            Assert.That(d.IsFractured, Is.True);
            Assert.That(d.gameObject.activeSelf, Is.False, "the original is deactivated");
            Assert.That(reports, Has.Count.EqualTo(1), "Fractured raised once");
            FractureReport report = reports[0];
            Assert.That(report.Fragments.Count, Is.GreaterThanOrEqualTo(2));
            Assert.That(PhysicsStandIn.BakedMeshes, Is.EqualTo(report.Fragments.Count), "one collision mesh cooked per fragment");
            foreach (Fragment fragment in report.Fragments)
            {
                Assert.That(fragment.gameObject.activeSelf, Is.True);
                Assert.That(fragment.GetComponent<MeshCollider>().sharedMesh, Is.Not.Null);
                Assert.That(fragment.GetComponent<Rigidbody>().mass, Is.GreaterThan(0f));
            }
            Assert.That(StandInLog.Entries, Has.None.Matches<StandInLog.Entry>(e => e.Level == StandInLog.Level.Error), "no error logged");
        }

        // The report carries the fracture's notes: none for a closed outward box, InputReoriented for the same box
        // wound inside out, whose fragments still get positive masses.
        [Test]
        public void Report_CarriesTheFractureNotes()
        {
            FractureReport outward = MakeBox(new float3(1f), Material(2, 0.01f)).FractureImmediate(Vector3.zero, s_Down, 20f);
            Assert.That(outward, Is.Not.Null);
            Assert.That(outward.Notes, Is.EqualTo(FractureNotes.None));

            FractureReport inverted = MakeBox(new float3(1f), Material(2, 0.01f), insideOut: true).FractureImmediate(Vector3.zero, s_Down, 20f);
            Assert.That(inverted, Is.Not.Null);
            Assert.That(inverted.Notes, Is.EqualTo(FractureNotes.InputReoriented));
            Assert.That(inverted.Fragments.Count, Is.EqualTo(outward.Fragments.Count));
            foreach (Fragment f in inverted.Fragments)
                Assert.That(f.GetComponent<Rigidbody>().mass, Is.GreaterThan(0f), "fractured as its outward self");
            Assert.That(inverted.TotalMass, Is.EqualTo(outward.TotalMass).Within(1e-4f * outward.TotalMass));
        }

        [Test]
        public void Requests_WhileFracturing_OrAfterBreaking_OrWithoutMaterial_AreRefused()
        {
            Destructible d = MakeBox(new float3(1f), Material(3, 0.01f));
            Assert.That(d.Fracture(Vector3.zero, s_Down, 20f), Is.True);
            Assert.That(d.Fracture(Vector3.zero, s_Down, 20f), Is.False, "a second request while fracturing");
            Assert.That(d.FractureImmediate(Vector3.zero, s_Down, 20f), Is.Null, "an immediate one while fracturing");
            RunToEnd(d);
            Assert.That(d.IsFractured, Is.True);
            Assert.That(d.Fracture(Vector3.zero, s_Down, 20f), Is.False, "after breaking");
            Assert.That(d.FractureImmediate(Vector3.zero, s_Down, 20f), Is.Null, "immediately after breaking");
            Assert.That(StateOf(d), Is.EqualTo("Fractured"));

            Destructible bare = MakeBox(new float3(1f), null);
            Assert.That(bare.Fracture(Vector3.zero, s_Down, 20f), Is.False, "no material");
            Assert.That(StateOf(bare), Is.EqualTo("Intact"));

            Destructible spent = MakeBox(new float3(1f), Material(0, 0.01f));
            Assert.That(spent.GenerationsLeft, Is.EqualTo(0));
            Assert.That(spent.Fracture(Vector3.zero, s_Down, 20f), Is.False, "no generation left");
            Assert.That(StateOf(spent), Is.EqualTo("Intact"));
        }

        // Each fracture spends its generations: a fragment's GenerationsUsed is its parent's plus the generations of the
        // fracture that made it, through every level, until none is left.
        [Test]
        public void Fragments_AccumulateGenerationsUsed_UntilNoneIsLeft()
        {
            Destructible d = MakeBox(new float3(1f), Material(3, 0.001f));
            FractureReport first = d.FractureImmediate(Vector3.zero, s_Down, 1f);
            Assert.That(first, Is.Not.Null);
            Assert.That(first.Generations, Is.EqualTo(1), "slow: one generation");
            Destructible child = null;
            foreach (Fragment f in first.Fragments)
            {
                Assert.That(f.TryGetComponent(out Destructible again), Is.True, "fragments break again");
                Assert.That(again.IsFragment, Is.True);
                Assert.That(again.GenerationsUsed, Is.EqualTo(first.Generations));
                child = again;
            }
            FractureReport second = child.FractureImmediate(child.transform.position, s_Down, 1f);
            Assert.That(second, Is.Not.Null);
            int used = first.Generations + second.Generations;
            foreach (Fragment f in second.Fragments)
            {
                Assert.That(f.TryGetComponent(out Destructible again), Is.True);
                Assert.That(again.GenerationsUsed, Is.EqualTo(used), "accumulated over both fractures");
                Assert.That(again.GenerationsLeft, Is.EqualTo(3 - used));
                child = again;
            }
            FractureReport third = child.FractureImmediate(child.transform.position, s_Down, 1f);
            Assert.That(third, Is.Not.Null);
            foreach (Fragment f in third.Fragments)
                Assert.That(f.TryGetComponent(out Destructible again) && again.Material != null, Is.False,
                    "no generation left: the fragments are inert");
        }

        [Test]
        public void FragmentsBelowTwiceTheMinimumSize_DoNotBreakAgain()
        {
            // A 1 m box cut once gives pieces at most its 1.73 m diagonal across: a minimum of 0.9 m leaves them all
            // below twice it.
            Destructible d = MakeBox(new float3(1f), Material(4, 0.9f));
            FractureReport report = d.FractureImmediate(Vector3.zero, s_Down, 1f);
            Assert.That(report, Is.Not.Null);
            foreach (Fragment f in report.Fragments)
                Assert.That(f.TryGetComponent(out Destructible again) && again.Material != null, Is.False, "too small to break again");

            Destructible large = MakeBox(new float3(1f), Material(4, 0.01f));
            FractureReport big = large.FractureImmediate(Vector3.zero, s_Down, 1f);
            foreach (Fragment f in big.Fragments)
                Assert.That(f.TryGetComponent(out Destructible again) && again.Material != null, Is.True, "large enough to break again");
        }

        // Cooking fails: the error is logged, the object is intact again (not marked broken while it still
        // stands there), nothing is left running or allocated, and it can break later.
        [Test]
        public void BakingFails_LogsTheError_LeavesTheObjectIntact_AndItCanBreakLater()
        {
            PhysicsStandIn.CookingFails = true;
            Destructible d = MakeBox(new float3(1f), Material(3, 0.01f));
            var reports = new List<FractureReport>();
            d.Fractured += reports.Add;
            Assert.That(d.Fracture(Vector3.zero, s_Down, 20f), Is.True);
            List<string> states = RunToEnd(d);
            Assert.That(states, Is.EqualTo(new[] { "Fracturing", "Writing", "Baking", "Intact" }));
            Assert.That(reports, Is.Empty, "no fragments");
            Assert.That(d.gameObject.activeSelf, Is.True, "the original stays");
            Assert.That(StandInLog.Entries, Has.Some.Matches<StandInLog.Entry>(e => e.Level == StandInLog.Level.Error || e.Level == StandInLog.Level.Exception),
                "the failure is logged");
            JobSystemStandIn.TakeUnobservedExceptions();

            StandInLog.Clear();
            PhysicsStandIn.CookingFails = false;
            Assert.That(d.Fracture(Vector3.zero, s_Down, 20f), Is.True, "it can break later");
            RunToEnd(d);
            Assert.That(d.IsFractured, Is.True);
            Assert.That(reports, Has.Count.EqualTo(1));
        }

        [Test]
        public void UnreadableOrMissingMesh_IsRefused_WithOneErrorPerObject()
        {
            Destructible d = MakeBox(new float3(1f), Material(3, 0.01f), readable: false);
            Assert.That(d.Fracture(Vector3.zero, s_Down, 20f), Is.False);
            Assert.That(d.Fracture(Vector3.zero, s_Down, 20f), Is.False);
            Assert.That(System.Linq.Enumerable.ToList(System.Linq.Enumerable.Where(StandInLog.Entries, e => e.Level == StandInLog.Level.Error)), Has.Count.EqualTo(1), "one error for the object");
            Assert.That(StateOf(d), Is.EqualTo("Intact"));

            Destructible empty = MakeBox(new float3(1f), Material(3, 0.01f));
            empty.GetComponent<MeshFilter>().sharedMesh = null;
            Assert.That(empty.FractureImmediate(Vector3.zero, s_Down, 20f), Is.Null);
            Assert.That(StateOf(empty), Is.EqualTo("Intact"));
        }

        // A fracture that makes no cut (every piece below the minimum size) breaks nothing: no report, no fragment, no
        // cooked mesh, the original stays active and intact, scheduled or immediate, and can be asked again.
        [Test]
        public void AFractureThatCutsNothing_LeavesTheObjectIntact_WithoutFragments()
        {
            // Pieces below 10 m are not cut: the 1 m box stays one piece.
            Destructible d = MakeBox(new float3(1f), Material(3, 10f));
            var reports = new List<FractureReport>();
            d.Fractured += reports.Add;
            Assert.That(d.FractureImmediate(Vector3.zero, s_Down, 20f), Is.Null, "immediate: nothing broke");
            Assert.That(StateOf(d), Is.EqualTo("Intact"));

            Assert.That(d.Fracture(Vector3.zero, s_Down, 20f), Is.True, "scheduled: the fracture starts");
            List<string> states = RunToEnd(d);
            Assert.That(states, Is.EqualTo(new[] { "Fracturing", "Intact" }), "back to intact once the jobs end");
            Assert.That(d.IsFractured, Is.False);
            Assert.That(d.gameObject.activeSelf, Is.True, "the original stays");
            Assert.That(reports, Is.Empty, "no Fractured event");
            Assert.That(PhysicsStandIn.BakedMeshes, Is.EqualTo(0), "no fragment mesh cooked");
        }

        // Fragments take the original's place in its hierarchy: the same parent and local position, rotation and
        // scale, so their meshes (in the original's local space) cover the original's world bounds; their masses add up
        // to density x the world volume (the scale's determinant), and each body's centre of mass is its piece's.
        [Test]
        public void Fragments_TakeTheOriginalsParentAndTransform_WorldVolume_AndCentresOfMass()
        {
            var parent = new GameObject("parent");
            m_Created.Add(parent);
            parent.transform.localPosition = new Vector3(-1f, 0.5f, 2f);
            parent.transform.localRotation = Quaternion.Euler(0f, 30f, 0f);
            Destructible d = MakeBox(new float3(1f), Material(2, 0.01f));
            Transform t = d.transform;
            t.SetParent(parent.transform, false);
            t.localPosition = new Vector3(3f, 1f, -2f);
            t.localRotation = Quaternion.Euler(20f, 0f, 45f);
            t.localScale = new Vector3(2f, 0.5f, 1.5f);
            float density = d.Material.Properties.Density;

            FractureReport report = d.FractureImmediate(t.position, s_Down, 20f);
            Assert.That(report, Is.Not.Null);
            Assert.That(report.Fragments.Count, Is.GreaterThanOrEqualTo(2));
            float mass = 0f;
            float3 min = new float3(float.MaxValue), max = new float3(float.MinValue);
            foreach (Fragment fragment in report.Fragments)
            {
                Transform f = fragment.transform;
                Assert.That(f.parent, Is.SameAs(parent.transform), "the original's parent");
                Assert.That(f.localPosition, Is.EqualTo(t.localPosition), "local position");
                Assert.That(f.localRotation, Is.EqualTo(t.localRotation), "local rotation");
                Assert.That(f.localScale, Is.EqualTo(t.localScale), "local scale");
                MeshBuffers piece = MeshBridge.Read(fragment.GetComponent<MeshFilter>().sharedMesh, Allocator.Temp);
                for (int v = 0; v < piece.VertexCount; v++)
                {
                    float3 w = (float3)f.TransformPoint((Vector3)piece.Positions[v]);
                    min = math.min(min, w);
                    max = math.max(max, w);
                }
                piece.Dispose();
                var body = fragment.GetComponent<Rigidbody>();
                mass += body.mass;
                // The body's centre of mass is the piece's, in the body's frame (position and rotation, no scale).
                float3 centre = (float3)f.TransformPoint((Vector3)fragment.Piece.Mass.CenterOfMass);
                Assert.That(math.distance((float3)body.worldCenterOfMass, centre), Is.LessThan(1e-4f), "centre of mass in the world");
            }
            Assert.That(mass, Is.EqualTo(density * 2f * 0.5f * 1.5f).Within(1e-3f * mass), "density x world volume");
            Assert.That(report.TotalMass, Is.EqualTo(mass).Within(1e-3f * mass));
            // The original's own world bounds: its eight corners through its transform.
            float3 expectedMin = new float3(float.MaxValue), expectedMax = new float3(float.MinValue);
            for (int c = 0; c < 8; c++)
            {
                float3 w = (float3)t.TransformPoint(new Vector3((c & 1) != 0 ? 0.5f : -0.5f, (c & 2) != 0 ? 0.5f : -0.5f,
                    (c & 4) != 0 ? 0.5f : -0.5f));
                expectedMin = math.min(expectedMin, w);
                expectedMax = math.max(expectedMax, w);
            }
            Assert.That(math.distance(min, expectedMin) + math.distance(max, expectedMax), Is.LessThan(1e-4f),
                "the fragments cover the original's world bounds, no more");
        }

        // A material for the renderer: the stand-in Material has only Unity's copy constructor (no shaders here), so the
        // first one is made without a constructor and given empty property tables.
        static Material NewMaterial(string name)
        {
            var material = (Material)System.Runtime.CompilerServices.RuntimeHelpers.GetUninitializedObject(typeof(Material));
            foreach (FieldInfo field in typeof(Material).GetFields(BindingFlags.Instance | BindingFlags.NonPublic))
                if (field.FieldType.IsGenericType && field.FieldType.GetGenericTypeDefinition() == typeof(Dictionary<,>))
                    field.SetValue(material, Activator.CreateInstance(field.FieldType));
            material.name = name;
            return material;
        }

        // A fragment's submeshes are the original's, then the cut faces: each original submesh keeps its own material
        // and the cut faces get the interior one (a tinted copy of the first, the material naming none).
        [Test]
        public void Fragments_KeepEachSubMeshsMaterial_AndTheInteriorOneLast()
        {
            Destructible d = MakeBox(new float3(1f), Material(2, 0.01f));
            var mesh = new Mesh { name = "two-material box" };
            m_Created.Add(mesh);
            MeshBuffers box = BoxShape.CreateWithAlternatingSubMeshes(new float3(1f), Allocator.Temp);
            MeshBridge.Write(box, mesh);
            box.Dispose();
            d.GetComponent<MeshFilter>().sharedMesh = mesh;
            Material first = NewMaterial("first"), second = NewMaterial("second");
            d.GetComponent<MeshRenderer>().sharedMaterials = new[] { first, second };

            FractureReport report = d.FractureImmediate(Vector3.zero, s_Down, 20f);
            Assert.That(report, Is.Not.Null);
            foreach (Fragment fragment in report.Fragments)
            {
                Material[] materials = fragment.GetComponent<MeshRenderer>().sharedMaterials;
                Assert.That(fragment.GetComponent<MeshFilter>().sharedMesh.subMeshCount, Is.EqualTo(3), "two submeshes and the cut faces");
                Assert.That(materials.Length, Is.EqualTo(3), "one material per submesh");
                Assert.That(materials[0], Is.SameAs(first), "submesh 0");
                Assert.That(materials[1], Is.SameAs(second), "submesh 1");
                Assert.That(materials[2], Is.Not.Null.And.Not.SameAs(first).And.Not.SameAs(second), "the interior material");
                Assert.That(materials[2].name, Is.EqualTo("first (interior)"));
            }
        }

        // Disabling the component mid-fracture drops the fracture (jobs completed, memory freed): intact again.
        [Test]
        public void DisabledWhileFracturing_DropsTheFracture_AndIsIntactAgain()
        {
            Destructible d = MakeBox(new float3(1f), Material(3, 0.01f));
            Assert.That(d.Fracture(Vector3.zero, s_Down, 20f), Is.True);
            typeof(Destructible).GetMethod("OnDisable", BindingFlags.Instance | BindingFlags.NonPublic).Invoke(d, null);
            Assert.That(StateOf(d), Is.EqualTo("Intact"));
            Assert.That(d.IsFracturing, Is.False);
            Assert.That(d.Fracture(Vector3.zero, s_Down, 20f), Is.True, "can start again");
            RunToEnd(d);
            Assert.That(d.IsFractured, Is.True);
        }
    }
}
