using System.Collections;
using NUnit.Framework;
using SailingPlus.ARWater.AR;
using UnityEngine;
using UnityEngine.TestTools;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Tests
{
    // ARLightEstimation in a running player loop, without AR (no frames can be faked here): it says what is missing,
    // once per change, and leaves the scene's light as authored. The mapping is tested in EstimatedLightTests;
    // estimates reaching the light and put back on disable, on the emulated AR phone (Toolchain.Tests/Emulation).
    public class LightEstimationTests
    {
        GameObject _camera;
        GameObject _light;
        int _reports;

        void Count(string message, string stackTrace, LogType type)
        {
            if (message.StartsWith("[Sailing+ AR Water] Camera: ")) _reports++;
        }

        [TearDown]
        public void TearDown()
        {
            if (_camera != null) Object.Destroy(_camera);
            if (_light != null) Object.Destroy(_light);
        }

        [UnityTest]
        public IEnumerator WithoutACameraManagerItReportsOnceAndLeavesTheLightAlone()
        {
            _light = new GameObject("Light");
            Light light = _light.AddComponent<Light>();
            light.type = LightType.Directional;
            light.intensity = 1.3f;
            Quaternion rotation = Quaternion.Euler(50f, -30f, 0f);
            _light.transform.rotation = rotation;

            _camera = new GameObject("Camera");
            var estimation = _camera.AddComponent<ARLightEstimation>();
            estimation.targetLight = light;
            Application.logMessageReceived += Count;
            try
            {
                for (int i = 0; i < 5; i++) yield return null;
            }
            finally
            {
                Application.logMessageReceived -= Count;
            }

            Assert.That(estimation.problems, Is.EqualTo(LightEstimationProblems.NoCameraManager));
            Assert.That(_reports, Is.EqualTo(1), "reported once, not every frame");
            Assert.That(estimation.boundLight, Is.SameAs(light));
            Assert.That(light.intensity, Is.EqualTo(1.3f));
            Assert.That(Quaternion.Angle(_light.transform.rotation, rotation), Is.LessThan(1e-3f));

            light.type = LightType.Point;
            yield return null;
            Assert.That(estimation.problems, Is.EqualTo(LightEstimationProblems.NoCameraManager | LightEstimationProblems.NotDirectional));

            estimation.enabled = false;
            yield return null;
            Assert.That(light.intensity, Is.EqualTo(1.3f));
        }

        [UnityTest]
        public IEnumerator ACameraManagerThatRequestsNothingIsReported()
        {
            _camera = new GameObject("Camera", typeof(Camera));
            var manager = _camera.AddComponent<ARCameraManager>();
            manager.requestedLightEstimation = LightEstimation.None;
            var estimation = _camera.AddComponent<ARLightEstimation>();
            yield return null;
            yield return null;
            Assert.That(estimation.boundCameraManager, Is.SameAs(manager));
            Assert.That(estimation.problems & LightEstimationProblems.NotRequested, Is.EqualTo(LightEstimationProblems.NotRequested));
        }
    }
}
