using NUnit.Framework;
using Unity.XR.CoreUtils;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.XR.ARFoundation;
using UnityEngine.XR.ARSubsystems;

namespace SailingPlus.ARWater.Tools.Tests.Emulation
{
    // ARPlaneManager's plane prefab and ARPlaneMeshVisualizer (AR Foundation 6.0.8): an instance per found surface
    // under the trackables' parent, its mesh triangulated from the boundary, its renderer shown while tracking.
    public class ARPlaneVisualizerTests
    {
        [SetUp]
        public void SetUp() => Engine.isPlaying = true;

        [TearDown]
        public void TearDown() => Engine.Reset();

        // The usual plane prefab: ARPlane, ARPlaneMeshVisualizer, MeshFilter, MeshRenderer (inactive, as a prefab
        // asset is not in the scene).
        static GameObject PlanePrefab()
        {
            var prefab = new GameObject("AR Plane");
            prefab.SetActive(false);
            prefab.AddComponent<ARPlane>();
            prefab.AddComponent<MeshFilter>();
            prefab.AddComponent<MeshRenderer>();
            prefab.AddComponent<ARPlaneMeshVisualizer>();
            return prefab;
        }

        static (ARPlaneManager manager, ARPlane plane) FoundPlane(SimulatedSurface surface)
        {
            XROrigin origin = ARRig.TrackingScene(out _);
            GameObject prefab = PlanePrefab();
            var manager = origin.gameObject.AddComponent<ARPlaneManager>();
            manager.planePrefab = prefab;
            ARRig.FramesUntil(() => manager.trackables.count == 1);
            ARPlane plane = null;
            foreach (ARPlane p in manager.trackables) plane = p;
            // Instantiated inactive as the stand-in prefab is; a prefab asset's instance is active.
            plane.gameObject.SetActive(true);
            // The boundary's change is raised in the plane's next Update.
            ARRig.Frames(2);
            return (manager, plane);
        }

        [Test]
        public void EachFoundSurfaceGetsThePrefabsInstanceWithItsBoundaryTriangulated()
        {
            SimulatedSurface table = ARSimulation.AddTable();
            (ARPlaneManager manager, ARPlane plane) = FoundPlane(table);
            Assert.That(plane.GetComponent<ARPlaneMeshVisualizer>(), Is.Not.Null, "the prefab's instance");
            Assert.That(plane.transform.parent, Is.EqualTo(manager.GetComponent<XROrigin>().TrackablesParent));
            Assert.That(plane.transform.position, Is.EqualTo(table.pose.position));

            Mesh mesh = plane.GetComponent<MeshFilter>().sharedMesh;
            Assert.That(mesh, Is.SameAs(plane.GetComponent<ARPlaneMeshVisualizer>().mesh));
            // The table's 1.2 x 0.8 m rectangle: corners in ARPlane.UpdateBoundary's order, ear-clipped into two
            // triangles wound clockwise seen from above (Unity's front faces).
            Assert.That(mesh.vertices, Is.EqualTo(new[]
            {
                new Vector3(-0.6f, 0f, -0.4f), new Vector3(-0.6f, 0f, 0.4f), new Vector3(0.6f, 0f, 0.4f), new Vector3(0.6f, 0f, -0.4f),
            }));
            Assert.That(mesh.triangles, Is.EqualTo(new[] { 0, 1, 3, 1, 2, 3 }));
            Assert.That(mesh.normals, Is.All.EqualTo(Vector3.up));
            Assert.That(mesh.uv[2], Is.EqualTo(new Vector2(0.6f, 0.4f)));
            Assert.That(plane.GetComponent<MeshRenderer>().enabled, Is.True, "tracking, in a tracking session");
        }

        [Test]
        public void ASurfaceThatGrowsAndMovesGetsANewMeshAndPose()
        {
            SimulatedSurface table = ARSimulation.AddTable();
            (_, ARPlane plane) = FoundPlane(table);
            // Tracking refines the surface: larger, and 2 cm further.
            table.size = new Vector2(1.5f, 1f);
            table.pose = new Pose(table.pose.position + new Vector3(0f, 0f, 0.02f), table.pose.rotation);
            ARRig.Frames(2);
            Assert.That(plane.transform.position, Is.EqualTo(table.pose.position));
            Assert.That(plane.GetComponent<MeshFilter>().sharedMesh.vertices[2], Is.EqualTo(new Vector3(0.75f, 0f, 0.5f)));
        }

        [Test]
        public void TheRendererShowsOnlyWhileTheVisualizerIsEnabledAndTheSessionTracks()
        {
            (_, ARPlane plane) = FoundPlane(ARSimulation.AddTable());
            var visualizer = plane.GetComponent<ARPlaneMeshVisualizer>();
            var renderer = plane.GetComponent<MeshRenderer>();
            visualizer.enabled = false;
            Assert.That(renderer.enabled, Is.False);
            visualizer.enabled = true;
            Assert.That(renderer.enabled, Is.True);
            // Tracking limited, below the threshold: hidden.
            plane.m_TrackingState = TrackingState.Limited;
            visualizer.trackingStateVisibilityThreshold = TrackingState.Tracking;
            Assert.That(renderer.enabled, Is.False);
            visualizer.trackingStateVisibilityThreshold = TrackingState.Limited;
            Assert.That(renderer.enabled, Is.True);
        }
    }
}
