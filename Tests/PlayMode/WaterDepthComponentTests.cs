using System.Collections;
using NUnit.Framework;
using SailingPlus.ARWater.AR;
using UnityEngine;
using UnityEngine.TestTools;

namespace SailingPlus.ARWater.Tests
{
    // ARWaterDepth running (Play Mode: it is no [ExecuteAlways] script, so in Edit Mode it never binds): without an
    // AROcclusionManager it says so and publishes no depth for its camera, also once destroyed.
    public class WaterDepthComponentTests
    {
        GameObject _camera;

        [TearDown]
        public void TearDown()
        {
            if (_camera != null) Object.Destroy(_camera);
        }

        [UnityTest]
        public IEnumerator WithoutAnOcclusionManagerItReportsItAndPublishesNoDepth()
        {
            _camera = new GameObject("Depth Camera", typeof(Camera));
            var depth = _camera.AddComponent<ARWaterDepth>();
            yield return null;
            yield return null;
            Assert.That(depth.problems & WaterDepthProblems.NoOcclusionManager, Is.EqualTo(WaterDepthProblems.NoOcclusionManager));
            Assert.That(depth.boundOcclusionManager, Is.Null);
            Assert.That(depth.level, Is.EqualTo(EnvironmentDepthLevel.None));
            Camera camera = _camera.GetComponent<Camera>();
            Assert.That(EnvironmentDepth.For(camera), Is.EqualTo(EnvironmentDepthLevel.None));
            Assert.That(depth.publishesDepthImage, Is.False, "no depth image without depth");
            Assert.That(EnvironmentDepthImage.isAvailable, Is.False);
            Object.Destroy(depth);
            yield return null;
            Assert.That(EnvironmentDepth.For(camera), Is.EqualTo(EnvironmentDepthLevel.None));
        }
    }
}
