using System.Collections;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;

namespace SailingPlus.ARWater.Tests
{
    // WaterRipples in a running player loop: the water's _RIPPLES keyword follows the component, every texture and
    // material it made goes with it, drops land only on the water, and its clock runs the same fixed steps at 30 and
    // 60 fps. (Tools~/Toolchain.Tests/Ripples runs its shader on lavapipe against the C# reference.)
    public class WaterRipplesTests
    {
        const string RipplesShaderPath = "Packages/com.sailingplus.arwater/Shaders/WaterRipples.shader";

        WaterScene _scene;
        Shader _ripplesShader;
        readonly TestPipeline _pipeline = new TestPipeline();

        [SetUp]
        public void SetUp()
        {
            if (!_pipeline.Activate()) Assert.Ignore("URP could not be made the active render pipeline (a player build of the tests).");
            Shader water = WaterScene.LoadWaterShader();
            _ripplesShader = WaterScene.LoadShader(RipplesShaderPath);
            if (water == null || _ripplesShader == null) Assert.Ignore("The package's shaders are not in the project.");
            _scene = WaterScene.Create(water, new Vector3(0f, 1.5f, -2f));
            _scene.water.size = new Vector2(0.5f, 0.5f);
        }

        [TearDown]
        public void TearDown()
        {
            Time.captureDeltaTime = 0f;
            _scene?.Destroy();
            _scene = null;
            _pipeline.Restore();
        }

        WaterRipples AddRipples()
        {
            var ripples = _scene.water.gameObject.AddComponent<WaterRipples>();
            ripples.shader = _ripplesShader;
            return ripples;
        }

        static int Count<T>() where T : Object => Resources.FindObjectsOfTypeAll<T>().Length;

        [UnityTest]
        public IEnumerator TheWatersRipplesKeywordFollowsTheComponent()
        {
            WaterScene.ExpectRefractionSourceLine();
            yield return null;
            Material material = _scene.water.runtimeMaterial;
            Assert.That(material.IsKeywordEnabled(ShaderIDs.KeywordRipples), Is.False, "no WaterRipples: off");
            WaterRipples ripples = AddRipples();
            yield return null;
            Assert.That(ripples.isRunning, Is.True);
            Assert.That(ripples.resolution, Is.EqualTo(new Vector2Int(128, 128)), "0.5 m at 1/256 m");
            Assert.That(material.IsKeywordEnabled(ShaderIDs.KeywordRipples), Is.True);
            Assert.That(material.GetTexture(ShaderIDs.RippleTex), Is.SameAs(ripples.texture));
            ripples.enabled = false;
            Assert.That(material.IsKeywordEnabled(ShaderIDs.KeywordRipples), Is.False, "disabled: off at once");
            Assert.That(material.GetTexture(ShaderIDs.RippleTex), Is.Not.InstanceOf<RenderTexture>());
            Assert.That(ripples.texture, Is.Null);
        }

        [UnityTest]
        public IEnumerator EnablingAndDisabling100TimesLeavesNoTextureOrMaterial()
        {
            WaterScene.ExpectRefractionSourceLine();
            WaterRipples ripples = AddRipples();
            ripples.enabled = false;
            yield return null;
            yield return null;
            int textures = Count<RenderTexture>(), materials = Count<Material>();
            for (int i = 0; i < 100; i++)
            {
                ripples.enabled = true;
                yield return null;
                Assert.That(ripples.texture, Is.Not.Null, "iteration " + i);
                Assert.That(ripples.texture.IsCreated(), "iteration " + i);
                ripples.enabled = false;
            }
            yield return null;
            Assert.That(Count<RenderTexture>(), Is.EqualTo(textures), "render textures");
            Assert.That(Count<Material>(), Is.EqualTo(materials), "materials");
            Assert.That(FlowUpdatedHandlers(_scene.water), Is.Zero, "no handler left on the water's flowUpdated");
        }

        // Subscribers of WaterSurface.flowUpdated (a field-like event): what a disabled WaterRipples forgot to unsubscribe.
        static int FlowUpdatedHandlers(WaterSurface water)
        {
            var field = typeof(WaterSurface).GetField("flowUpdated", System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.NonPublic);
            Assert.That(field, Is.Not.Null);
            return (field.GetValue(water) as System.Delegate)?.GetInvocationList().Length ?? 0;
        }

        // A source enabled and disabled a few times counts once: moved, it queues one wake, not one per past enable.
        // Planted: without RippleSource's removal in OnDisable each enable adds it to the sources again.
        [UnityTest]
        public IEnumerator ASourceEnabledAgainCountsOnce()
        {
            WaterScene.ExpectRefractionSourceLine();
            WaterRipples ripples = AddRipples();
            var boat = new GameObject("Test Boat", typeof(RippleSource));
            var source = boat.GetComponent<RippleSource>();
            try
            {
                Time.timeScale = 0f;
                for (int i = 0; i < 3; i++)
                {
                    source.enabled = false;
                    source.enabled = true;
                }
                yield return new WaitForEndOfFrame();
                yield return new WaitForEndOfFrame();
                boat.transform.position = new Vector3(0.05f, 0f, 0f);
                yield return new WaitForEndOfFrame();
                Assert.That(ripples.pendingSources, Is.EqualTo(1));
            }
            finally
            {
                Time.timeScale = 1f;
                Object.Destroy(boat);
            }
        }

        [UnityTest]
        public IEnumerator ADropLandsOnlyOnTheWaterAndOnlyWhileRunning()
        {
            WaterScene.ExpectRefractionSourceLine();
            WaterRipples ripples = AddRipples();
            Assert.That(ripples.Drop(Vector3.zero, 2f), Is.False, "not running before its first frame");
            yield return new WaitForEndOfFrame();
            Assert.That(ripples.Drop(new Vector3(0.1f, 0f, -0.1f), 2f), Is.True);
            Assert.That(ripples.Drop(new Vector3(1f, 0f, 0f), 2f), Is.False, "beside the water");
            Assert.That(ripples.Drop(new Vector3(0f, 0.5f, 0f), 2f), Is.False, "above the water");
            Assert.That(ripples.pendingSources, Is.EqualTo(1));
            Time.captureDeltaTime = 1f / 30f;
            yield return new WaitForEndOfFrame();
            Assert.That(ripples.pendingSources, Is.EqualTo(0), "added by the next step");
            ripples.enabled = false;
            Assert.That(ripples.Drop(Vector3.zero, 2f), Is.False, "disabled");
        }

        [UnityTest]
        public IEnumerator AMovingSourceOnTheWaterQueuesAWakeAndAStillOneNone()
        {
            WaterScene.ExpectRefractionSourceLine();
            WaterRipples ripples = AddRipples();
            var boat = new GameObject("Test Boat", typeof(RippleSource));
            try
            {
                // Time stopped (timeScale 0): no step is due, so what the sources queue stays queued.
                Time.timeScale = 0f;
                yield return new WaitForEndOfFrame();
                yield return new WaitForEndOfFrame();
                Assert.That(ripples.pendingSources, Is.EqualTo(0), "a still boat makes no wave");
                boat.transform.position = new Vector3(0.05f, 0f, 0f);
                yield return new WaitForEndOfFrame();
                Assert.That(boat.GetComponent<RippleSource>().travelled, Is.EqualTo(0.05f).Within(1e-5f));
                Assert.That(ripples.pendingSources, Is.EqualTo(1), "one wake source for the frame it moved");
                boat.transform.position = new Vector3(5f, 0f, 0f);
                yield return new WaitForEndOfFrame();
                Assert.That(boat.GetComponent<RippleSource>().travelled, Is.Zero, "a teleport makes no wave");
                Assert.That(ripples.pendingSources, Is.EqualTo(1));
                boat.transform.position = new Vector3(5.05f, 0f, 0f);
                yield return new WaitForEndOfFrame();
                Assert.That(ripples.pendingSources, Is.EqualTo(1), "beside the water: no wave");
            }
            finally
            {
                Time.timeScale = 1f;
                Object.Destroy(boat);
            }
        }

        // 10 minutes of frames at 30 and at 60 fps: the same whole number of fixed steps, the same coefficients.
        [UnityTest]
        public IEnumerator TenMinutesAt30And60FpsRunTheSameFixedSteps()
        {
            WaterScene.ExpectRefractionSourceLine();
            WaterRipples ripples = AddRipples();
            long[] steps = new long[2];
            RippleCoefficients[] coefficients = new RippleCoefficients[2];
            int[] rates = { 30, 60 };
            for (int r = 0; r < 2; r++)
            {
                Time.captureDeltaTime = 1f / rates[r];
                ripples.enabled = false;
                ripples.enabled = true;
                for (int f = 0; f < 10; f++) yield return null;
                long start = ripples.stepCount;
                for (int f = 0; f < 600 * rates[r]; f++) yield return null;
                steps[r] = ripples.stepCount - start;
                coefficients[r] = ripples.coefficients;
            }
            Assert.That(steps[0], Is.EqualTo(600L * 60), "30 fps");
            Assert.That(steps[1], Is.EqualTo(600L * 60), "60 fps");
            Assert.That(coefficients[1].kx, Is.EqualTo(coefficients[0].kx));
            Assert.That(coefficients[1].damping, Is.EqualTo(coefficients[0].damping));
        }

        // A pinch resizes the water every frame: the grid stays (the cells stretch) until it is a quarter off.
        [UnityTest]
        public IEnumerator APinchKeepsTheTexturesUntilTheWaterIsAQuarterLarger()
        {
            WaterScene.ExpectRefractionSourceLine();
            WaterRipples ripples = AddRipples();
            yield return new WaitForEndOfFrame();
            RenderTexture first = ripples.texture;
            RenderTexture other = first;
            for (int i = 1; i <= 10; i++)
            {
                _scene.water.size = new Vector2(0.5f + 0.01f * i, 0.5f + 0.01f * i);
                yield return new WaitForEndOfFrame();
                if (ripples.texture != first && ripples.texture != other) other = ripples.texture;
            }
            Assert.That(ripples.resolution, Is.EqualTo(new Vector2Int(128, 128)), "0.6 m: still the 0.5 m grid");
            Assert.That(ripples.coefficients.kx, Is.LessThan(RippleSimulation.Coefficients(ripples.waveSpeed, 0f, 0f, 1f / 120f, new Vector2(0.5f / 128f, 0.5f / 128f)).kx),
                "the stretched cells: a smaller Laplacian weight");
            _scene.water.size = new Vector2(0.7f, 0.7f);
            yield return new WaitForEndOfFrame();
            Assert.That(ripples.resolution, Is.EqualTo(new Vector2Int(179, 179)), "0.7 m: a new grid");
        }

        [UnityTest]
        public IEnumerator WithoutTheShaderItSaysSoOnceAndStaysOff()
        {
            WaterScene.ExpectRefractionSourceLine();
            var ripples = _scene.water.gameObject.AddComponent<WaterRipples>();
            LogAssert.Expect(LogType.Warning, "[Sailing+ AR Water] Test Water: No ripple shader: assign the package's Shaders/WaterRipples.shader (the prefab has it). Ripples are off.");
            for (int i = 0; i < 10; i++) yield return null;
            Assert.That(ripples.isRunning, Is.False);
            Assert.That(_scene.water.runtimeMaterial.IsKeywordEnabled(ShaderIDs.KeywordRipples), Is.False);
            LogAssert.NoUnexpectedReceived();
        }
    }
}
