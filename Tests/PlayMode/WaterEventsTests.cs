using System.Collections;
using NUnit.Framework;
using SailingPlus.ARWater.AR;
using UnityEngine;
using UnityEngine.TestTools;

namespace SailingPlus.ARWater.Tests
{
    // The water says when what it runs changes: its problems, its effects (a toggle, the quality tier), the real
    // world's depth it renders with; the governor when it steps the tier. Each event fires once per change.
    public class WaterEventsTests
    {
        WaterScene _scene;
        Shader _shader;
        readonly TestPipeline _pipeline = new TestPipeline();
        int _problems, _effects, _depth;

        [SetUp]
        public void SetUp()
        {
            if (!_pipeline.Activate()) Assert.Ignore("URP could not be made the active render pipeline (a player build of the tests).");
            _shader = WaterScene.LoadWaterShader();
            if (_shader == null) Assert.Ignore("The water shader is not in the project (" + WaterScene.WaterShaderPath + ").");
            _problems = _effects = _depth = 0;
        }

        [TearDown]
        public void TearDown()
        {
            if (_scene != null && _scene.camera != null) EnvironmentDepth.Withdraw(_scene.camera.gameObject);
            _scene?.Destroy();
            _scene = null;
            _pipeline.Restore();
        }

        void Subscribe(WaterSurface water)
        {
            water.problemsChanged += w => _problems++;
            water.effectsChanged += w => _effects++;
            water.environmentDepthChanged += w => _depth++;
        }

        static IEnumerator Frames(int count)
        {
            for (int i = 0; i < count; i++) yield return new WaitForEndOfFrame();
        }

        [UnityTest]
        public IEnumerator EffectsChangedFiresOncePerChangeOfTheEffects()
        {
            _scene = WaterScene.Create(_shader, new Vector3(0f, 1.5f, -2f));
            Subscribe(_scene.water);
            yield return Frames(2);
            int start = _effects;
            Assert.That(start, Is.EqualTo(1), "the first effects the water resolved");
            _scene.water.quality = WaterQuality.Low;
            yield return Frames(3);
            Assert.That(_effects, Is.EqualTo(start + 1));
            Assert.That(_scene.water.effects.reflection, Is.EqualTo(ReflectionMode.Analytic));
            // The same tier again changes nothing.
            _scene.water.quality = WaterQuality.Low;
            yield return Frames(2);
            Assert.That(_effects, Is.EqualTo(start + 1));
        }

        [UnityTest]
        public IEnumerator ProblemsChangedFiresWhenTheWaterLosesAndRegainsItsPlane()
        {
            _scene = WaterScene.Create(_shader, new Vector3(0f, 1.5f, -2f));
            Subscribe(_scene.water);
            yield return Frames(2);
            int start = _problems;
            _scene.water.transform.rotation = Quaternion.Euler(30f, 0f, 0f);
            yield return Frames(2);
            Assert.That(_problems, Is.EqualTo(start + 1));
            Assert.That(_scene.water.problems & WaterProblems.NotHorizontal, Is.Not.EqualTo(WaterProblems.None));
            _scene.water.transform.rotation = Quaternion.identity;
            yield return Frames(2);
            Assert.That(_problems, Is.EqualTo(start + 2));
        }

        [UnityTest]
        public IEnumerator EnvironmentDepthChangedFiresWhenTheGameCameraGetsDepth()
        {
            _scene = WaterScene.Create(_shader, new Vector3(0f, 1.5f, -2f));
            Subscribe(_scene.water);
            yield return Frames(2);
            Assert.That(_depth, Is.Zero, "no depth: nothing changed");
            EnvironmentDepth.Publish(_scene.camera.gameObject, _scene.camera, EnvironmentDepthLevel.DepthTexture);
            yield return Frames(2);
            Assert.That(_scene.water.environmentDepth, Is.EqualTo(EnvironmentDepthLevel.DepthTexture));
            Assert.That(_depth, Is.EqualTo(1));
            EnvironmentDepth.Withdraw(_scene.camera.gameObject);
            yield return Frames(2);
            Assert.That(_depth, Is.EqualTo(2));
        }
    }
}
