using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Emulation;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.InputSystem.EnhancedTouch;
using UnityEngine.XR.ARFoundation;

using SailingPlus.ARWater.Tools.Tests.Sample;

namespace SailingPlus.ARWater.Tools.Tests.Emulation
{
    // The sample scene played as a user would on a supported phone: the session starts, a tap on the floor places the
    // water, a pinch resizes it, and 10 simulated seconds pass with no error and no warning logged.
    [NonParallelizable]
    public class SamplePlayTests
    {
        PlayingSample _sample;

        [SetUp]
        public void SetUp() => _sample = new PlayingSample();

        [TearDown]
        public void TearDown() => _sample.Dispose();

        // On a phone with depth the sample's AR camera gets the depth tier; a disabled ARWaterDepth withdraws it at once.
        [Test]
        public void OnAPhoneWithDepthTheSampleRunsTheDepthTierUntilARWaterDepthIsDisabled()
        {
            ARSimulation.environmentDepthSupported = true;
            ARSimulation.environmentDepthTexture = new Texture2D(16, 16);
            _sample.Load(floor: false);
            PlayingSample.Frames(90);
            Camera camera = Camera.main;
            var depth = camera.GetComponent<SailingPlus.ARWater.AR.ARWaterDepth>();
            Assert.That(depth.level, Is.EqualTo(EnvironmentDepthLevel.DepthTexture), depth.problems.ToString());
            Assert.That(EnvironmentDepth.For(camera), Is.EqualTo(EnvironmentDepthLevel.DepthTexture));
            depth.enabled = false;
            Assert.That(EnvironmentDepth.For(camera), Is.EqualTo(EnvironmentDepthLevel.None));
            Assert.That(_sample.Logs.Where(l => l.type == LogType.Error || l.type == LogType.Exception), Is.Empty);
        }

        // A phone that takes 50 ms a frame: the sample's governor steps the water down a tier after its window and
        // says so once, through tierChanged and one log line.
        [Test]
        public void OnASlowPhoneTheGovernorStepsTheTierDownOnceAndSaysSo()
        {
            AssetLoader.LoadedScene scene = _sample.Load(floor: false);
            GameObject water = scene.Find("AR Water");
            water.SetActive(true);
            var governor = Object.FindAnyObjectByType<WaterQualityGovernor>();
            Assert.That(governor, Is.Not.Null, "the sample has a governor");
            var changes = new List<WaterQuality>();
            governor.tierChanged += g => changes.Add(g.tier);
            for (int i = 0; i < 40; i++) PlayerLoop.Frame(0.05f);
            Assert.That(changes, Is.EqualTo(new[] { WaterQuality.Medium }));
            Assert.That(water.GetComponent<WaterSurface>().quality, Is.EqualTo(WaterQuality.Medium));
            Assert.That(_sample.Logs.Count(l => l.message.Contains("quality High -> Medium")), Is.EqualTo(1));
        }

        // The first tap places the water; a tap on the placed water drops a ring (WaterRipples.Drop) and leaves it where it
        // is; a tap beside it moves it.
        [Test]
        public void ATapOnThePlacedWaterDropsARingAndATapBesideItMovesIt()
        {
            AssetLoader.LoadedScene scene = _sample.Load(floor: true);
            GameObject water = scene.Find("AR Water");
            var ripples = water.GetComponent<WaterRipples>();
            Assert.That(ripples, Is.Not.Null, "the sample's water has ripples");
            PlayingSample.Frames(30);
            var centre = new Vector2(Screen.width * 0.5f, Screen.height * 0.3f);
            void Tap(Vector2 at)
            {
                SimulatedTouchscreen.BeginTouch(0, at);
                PlayingSample.Frames(2);
                SimulatedTouchscreen.EndTouch(0, at);
                // TapToPlace sees the ended touch in the next frame's Update.
                PlayingSample.Frames(1);
            }
            Tap(centre);
            PlayingSample.Frames(5);
            Vector3 placed = water.transform.position;
            Assert.That(water.activeSelf && ripples.isRunning, Is.True, "placed, and the ripples run");
            long steps = ripples.stepCount;

            // Time stopped: no step is due, so the ring the tap queues stays queued until time runs again.
            Time.timeScale = 0f;
            Tap(centre + new Vector2(20f, 0f));
            Assert.That(ripples.pendingSources, Is.EqualTo(1), "the tap queued a ring");
            Time.timeScale = 1f;
            PlayingSample.Frames(2);
            Assert.That(ripples.pendingSources, Is.Zero, "and the next step added it");
            Assert.That(ripples.stepCount, Is.GreaterThan(steps));
            Assert.That(water.transform.position, Is.EqualTo(placed), "a tap on the water does not move it");

            Tap(new Vector2(Screen.width * 0.5f, Screen.height * 0.05f));
            PlayingSample.Frames(2);
            Assert.That(water.transform.position, Is.Not.EqualTo(placed), "a tap beside the water moves it");
            Assert.That(_sample.Logs.Where(l => l.type != LogType.Log), Is.Empty);
        }

        [Test]
        public void TenSecondsOfTheSampleWithATapAndAPinchLogNoErrorOrWarning()
        {
            AssetLoader.LoadedScene scene = _sample.Load(floor: true);
            GameObject water = scene.Find("AR Water");
            Assert.That(water.activeSelf, Is.False, "hidden until placed");

            PlayingSample.Frames(30);
            Assert.That(ARSession.state, Is.EqualTo(ARSessionState.SessionTracking));
            var centre = new Vector2(Screen.width * 0.5f, Screen.height * 0.3f);
            SimulatedTouchscreen.BeginTouch(0, centre);
            PlayingSample.Frames(2);
            SimulatedTouchscreen.EndTouch(0, centre);
            PlayingSample.Frames(5);
            Assert.That(water.activeSelf, Is.True, "the tap placed the water");
            Assert.That(water.transform.position.y, Is.EqualTo(-1.4f).Within(1e-3f), "on the floor");

            float scale = water.transform.localScale.x;
            SimulatedTouchscreen.BeginTouch(1, centre - new Vector2(100f, 0f));
            SimulatedTouchscreen.BeginTouch(2, centre + new Vector2(100f, 0f));
            PlayingSample.Frames(2);
            for (int i = 1; i <= 10; i++)
            {
                SimulatedTouchscreen.MoveTouch(1, centre - new Vector2(100f + 10f * i, 0f));
                SimulatedTouchscreen.MoveTouch(2, centre + new Vector2(100f + 10f * i, 0f));
                PlayingSample.Frames(1);
            }
            SimulatedTouchscreen.EndTouch(1);
            SimulatedTouchscreen.EndTouch(2);
            PlayingSample.Frames(2);
            Assert.That(water.transform.localScale.x, Is.GreaterThan(scale * 1.2f), "the pinch made the water larger");

            int played = Time.frameCount;
            PlayingSample.Frames(300 - played);
            Assert.That(Time.timeAsDouble, Is.EqualTo(10.0).Within(1e-6));
            var surface = water.GetComponent<WaterSurface>();
            Assert.That(surface.isReady, Is.True);
            Assert.That(surface.GetComponent<PlanarReflection>().lastDecision, Is.EqualTo(ReflectionDecision.Render));
            var bad = _sample.Logs.Where(l => l.type != LogType.Log).Select(l => l.type + ": " + l.message).ToArray();
            Assert.That(bad, Is.Empty);
        }
    }
}
