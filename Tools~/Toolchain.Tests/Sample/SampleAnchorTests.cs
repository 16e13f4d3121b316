using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Samples.ARWaterDemo;
using SailingPlus.ARWater.Tools.Emulation;
using UnityEngine;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Tools.Tests.Sample
{
    // The sample's placed water on an ARAnchor attached to the tapped plane (the XR Origin's ARAnchorManager).
    [NonParallelizable]
    public class SampleAnchorTests
    {
        PlayingSample _sample;
        GameObject _water;
        TapToPlace _tap;

        [SetUp]
        public void SetUp()
        {
            _sample = new PlayingSample();
            AssetLoader.LoadedScene scene = _sample.Load();
            _water = scene.Find("AR Water");
            _tap = Object.FindAnyObjectByType<TapToPlace>();
            PlayingSample.Frames(30);
        }

        [TearDown]
        public void TearDown() => _sample.Dispose();

        static Vector2 Below => new Vector2(Screen.width * 0.5f, Screen.height * 0.3f);

        static int Anchors() => Object.FindObjectsByType<ARAnchor>(FindObjectsSortMode.None).Length;

        [Test]
        public void ThePlacedWaterFollowsItsAnchorWhenTrackingRefinesThePlane()
        {
            PlayingSample.Tap(Below);
            ARAnchor anchor = _tap.anchor;
            Assert.That(anchor, Is.Not.Null, "an anchor on the floor");
            Assert.That(_water.transform.parent, Is.EqualTo(anchor.transform));
            Vector3 placed = _water.transform.position;
            Assert.That(anchor.transform.position, Is.EqualTo(placed), "the anchor where the tap hit");

            // ARCore refines the floor: 3 cm lower, 10 cm to the side, turned by 5 degrees.
            Pose before = _sample.Floor.pose;
            _sample.Floor.pose = new Pose(before.position + new Vector3(0.1f, -0.03f, 0f), Quaternion.Euler(0f, 5f, 0f) * before.rotation);
            PlayingSample.Frames(2);
            Vector3 expected = _sample.Floor.pose.position + _sample.Floor.pose.rotation * (Quaternion.Inverse(before.rotation) * (placed - before.position));
            Assert.That(Vector3.Distance(_water.transform.position, expected), Is.LessThan(1e-4f), "moved with the plane");
            Assert.That(Vector3.Distance(_water.transform.position, placed), Is.GreaterThan(0.05f));
            Assert.That(_sample.Logs.Where(l => l.type != LogType.Log), Is.Empty);
        }

        [Test]
        public void PlacingAgainLeavesExactlyOneAnchor()
        {
            PlayingSample.Tap(Below);
            ARAnchor first = _tap.anchor;
            PlayingSample.Tap(new Vector2(Screen.width * 0.5f, Screen.height * 0.05f));
            PlayingSample.Frames(2);
            Assert.That(Anchors(), Is.EqualTo(1));
            Assert.That(ARSimulation.anchors.Count, Is.EqualTo(1), "the provider has one anchor too");
            Assert.That(first == null, Is.True, "the first anchor's GameObject destroyed");
            Assert.That(_water != null && _water.transform.parent == _tap.anchor.transform, Is.True, "the water survived, on the new anchor");
        }

        // ARCore dropping the anchor (a session reset): AR Foundation destroys an anchor's GameObject with its children
        // unless destroyOnRemoval is off, which the sample sets; the water stays, and the next tap anchors it again.
        [Test]
        public void AnAnchorTheProviderDropsLeavesTheWater()
        {
            PlayingSample.Tap(Below);
            Vector3 placed = _water.transform.position;
            ARSimulation.anchors.Clear();
            PlayingSample.Frames(2);
            Assert.That(_water != null && _water.activeInHierarchy, Is.True, "the water was not destroyed with its anchor");
            Assert.That(_water.transform.position, Is.EqualTo(placed));
            PlayingSample.Tap(new Vector2(Screen.width * 0.5f, Screen.height * 0.05f));
            PlayingSample.Frames(2);
            Assert.That(Anchors(), Is.EqualTo(1), "the old anchor's GameObject destroyed, the new one there");
            Assert.That(_water.transform.parent, Is.EqualTo(_tap.anchor.transform));
            Assert.That(_sample.Logs.Where(l => l.type != LogType.Log), Is.Empty);
        }

        [Test]
        public void DisablingTapToPlaceLeavesNoAnchorAndTheWaterWhereItWas()
        {
            PlayingSample.Tap(Below);
            Vector3 placed = _water.transform.position;
            _tap.enabled = false;
            PlayingSample.Frames(2);
            Assert.That(Anchors(), Is.Zero);
            Assert.That(ARSimulation.anchors, Is.Empty);
            Assert.That(_water != null && _water.activeSelf, Is.True, "the water is not destroyed with its anchor");
            Assert.That(_water.transform.parent, Is.Null, "back at the scene's root");
            Assert.That(_water.transform.position, Is.EqualTo(placed));
            Assert.That(_sample.Logs.Where(l => l.type != LogType.Log), Is.Empty);
        }
    }
}
