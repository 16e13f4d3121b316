using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Samples.ARWaterDemo;
using SailingPlus.ARWater.Tools.Emulation;
using UnityEngine;
using UnityEngine.InputSystem.EnhancedTouch;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Tools.Tests.Sample
{
    // The sample's AR planes: its plane prefab shows each found surface while placing; TapToPlace hides them once the
    // water is placed (detection keeps running) and shows them again to place it again (touch and hold).
    [NonParallelizable]
    public class SamplePlanesTests
    {
        PlayingSample _sample;
        GameObject _water;
        TapToPlace _tap;
        ARPlaneManager _planes;
        Vector2 _centre;

        [SetUp]
        public void SetUp()
        {
            _sample = new PlayingSample();
            AssetLoader.LoadedScene scene = _sample.Load();
            _water = scene.Find("AR Water");
            _tap = Object.FindAnyObjectByType<TapToPlace>();
            _planes = Object.FindAnyObjectByType<ARPlaneManager>();
            // Below the effects panel (which covers the middle of the screen while expanded).
            _centre = new Vector2(Screen.width * 0.5f, Screen.height * 0.3f);
            PlayingSample.Frames(30);
        }

        [TearDown]
        public void TearDown() => _sample.Dispose();

        ARPlane Floor()
        {
            Assert.That(_planes.trackables.count, Is.EqualTo(1), "the floor was found");
            foreach (ARPlane plane in _planes.trackables) return plane;
            return null;
        }

        static bool Shown(ARPlane plane) => plane.gameObject.activeInHierarchy && plane.GetComponent<MeshRenderer>().enabled;

        [Test]
        public void TheFoundFloorShowsAsTheSamplesPlanePrefabWithItsMaterial()
        {
            ARPlane floor = Floor();
            Assert.That(floor.name, Does.StartWith("ARPlane "));
            Assert.That(floor.GetComponent<ARPlaneMeshVisualizer>(), Is.Not.Null, "the sample's AR Plane prefab");
            var renderer = floor.GetComponent<MeshRenderer>();
            Assert.That(Shown(floor), Is.True);
            Assert.That(renderer.sharedMaterial.name, Is.EqualTo("ARPlane"));
            Assert.That(renderer.sharedMaterial.renderQueue, Is.EqualTo(3000), "transparent");
            Assert.That(renderer.sharedMaterial.GetColor(Shader.PropertyToID("_BaseColor")).a, Is.InRange(0.1f, 0.6f), "see-through");
            Assert.That(floor.GetComponent<MeshFilter>().sharedMesh.vertexCount, Is.EqualTo(4), "the floor's rectangle");
        }

        [Test]
        public void PlacingHidesThePlanesAndAHoldShowsThemUntilTheNextTapPlacesTheWaterAgain()
        {
            ARPlane floor = Floor();
            PlayingSample.Tap(_centre);
            Assert.That(_tap.isPlaced, Is.True);
            Assert.That(floor.gameObject.activeSelf, Is.False, "hidden once placed");
            Assert.That(_planes.enabled, Is.True, "detection keeps running");

            // A tap beside the water still moves it: the raycast hits the hidden plane.
            Vector3 placed = _water.transform.position;
            PlayingSample.Tap(new Vector2(Screen.width * 0.5f, Screen.height * 0.05f));
            Assert.That(_water.transform.position, Is.Not.EqualTo(placed));
            Assert.That(floor.gameObject.activeSelf, Is.False, "still hidden");

            // Touch and hold: the planes show; the water stays where it is until the next tap.
            placed = _water.transform.position;
            SimulatedTouchscreen.BeginTouch(0, _centre);
            PlayingSample.Frames(10);
            Assert.That(_tap.isPlacingAgain, Is.False, "not yet: a third of a second");
            PlayingSample.Frames(12);
            Assert.That(_tap.isPlacingAgain, Is.True, "held for 0.7 s");
            SimulatedTouchscreen.EndTouch(0);
            PlayingSample.Frames(2);
            Assert.That(Shown(floor), Is.True, "shown again to place the water again");
            Assert.That(_water.transform.position, Is.EqualTo(placed), "the hold moved nothing");
            PlayingSample.Tap(_centre);
            Assert.That(_water.transform.position, Is.Not.EqualTo(placed), "the next tap places it");
            Assert.That(_tap.isPlacingAgain, Is.False);
            Assert.That(floor.gameObject.activeSelf, Is.False, "hidden again");
            Assert.That(_sample.Logs.Where(l => l.type != LogType.Log), Is.Empty);
        }

        [Test]
        public void ADragIsNoHoldAndDisablingTapToPlaceShowsThePlanes()
        {
            ARPlane floor = Floor();
            PlayingSample.Tap(_centre);
            SimulatedTouchscreen.BeginTouch(0, _centre);
            for (int i = 1; i <= 20; i++)
            {
                SimulatedTouchscreen.MoveTouch(0, _centre + new Vector2(3f * i, 0f));
                PlayingSample.Frames(1);
            }
            SimulatedTouchscreen.EndTouch(0);
            PlayingSample.Frames(2);
            Assert.That(_tap.isPlacingAgain, Is.False, "a finger that moved 60 px is not held still");
            Assert.That(floor.gameObject.activeSelf, Is.False);

            _tap.enabled = false;
            Assert.That(floor.gameObject.activeSelf, Is.True, "the planes are given back as the plane manager made them");
        }
    }
}
