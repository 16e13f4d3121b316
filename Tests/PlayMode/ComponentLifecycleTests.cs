using System.Collections;
using NUnit.Framework;
using SailingPlus.ARWater.AR;
using UnityEngine;
using UnityEngine.TestTools;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Tests
{
    // Every component enabled and disabled 100 times in a running player loop leaves no object behind, and a
    // disabled component does no work: it answers no camera, no frame and no flow update.
    public class ComponentLifecycleTests
    {
        WaterScene _scene;
        Shader _water, _caustics, _background;
        readonly TestPipeline _pipeline = new TestPipeline();

        [SetUp]
        public void SetUp()
        {
            if (!_pipeline.Activate()) Assert.Ignore("URP could not be made the active render pipeline (a player build of the tests).");
            _water = WaterScene.LoadWaterShader();
            _caustics = WaterScene.LoadShader(WaterScene.CausticsShaderPath);
            _background = WaterScene.LoadShader(WaterScene.BackgroundShaderPath);
            if (_water == null || _caustics == null || _background == null) Assert.Ignore("The package's shaders are not in the project.");
        }

        [TearDown]
        public void TearDown()
        {
            _scene?.Destroy();
            _scene = null;
            _pipeline.Restore();
        }

        static int Objects() => Resources.FindObjectsOfTypeAll<Object>().Length;

        // Subscribers of one of the package's own (field-like) events: what a component forgot to unsubscribe.
        static int Handlers(object owner, string eventName)
        {
            var field = owner.GetType().GetField(eventName, System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.NonPublic);
            Assert.That(field, Is.Not.Null, eventName);
            return (field.GetValue(owner) as System.Delegate)?.GetInvocationList().Length ?? 0;
        }

        static IEnumerator Cycle(Behaviour component, int times)
        {
            for (int i = 0; i < times; i++)
            {
                component.enabled = true;
                yield return new WaitForEndOfFrame();
                component.enabled = false;
            }
            // The destroys of the last disable happen at the end of the frame.
            yield return null;
        }

        GameObject Child(string name, Shader shader, out Material material)
        {
            var go = new GameObject(name, typeof(MeshFilter), typeof(MeshRenderer));
            go.transform.SetParent(_scene.water.transform, false);
            material = new Material(shader);
            go.GetComponent<MeshRenderer>().sharedMaterial = material;
            return go;
        }

        // The water caches each camera's URP data; a disabled water forgets it, so a camera's settings changed meanwhile
        // count once it is enabled again. Planted: without the cache's Clear in OnDisable the water keeps refracting the
        // opaque texture the camera no longer has.
        [UnityTest]
        public IEnumerator ACameraChangedWhileTheWaterIsDisabledIsSeenAgain()
        {
            _scene = WaterScene.Create(_water, new Vector3(0f, 1.5f, -2f));
            yield return new WaitForEndOfFrame();
            Assert.That(_scene.water.refractionSource, Is.EqualTo(RefractionSource.OpaqueTexture), "no camera data: the pipeline's opaque texture");
            _scene.water.enabled = false;
            var data = _scene.camera.gameObject.AddComponent<UnityEngine.Rendering.Universal.UniversalAdditionalCameraData>();
            data.requiresColorOption = UnityEngine.Rendering.Universal.CameraOverrideOption.Off;
            yield return null;
            _scene.water.enabled = true;
            yield return new WaitForEndOfFrame();
            Assert.That(_scene.water.refractionSource, Is.Not.EqualTo(RefractionSource.OpaqueTexture), "the camera turned its opaque texture off");
        }

        [UnityTest]
        public IEnumerator WaterSurfaceCyclesLeaveNothing()
        {
            _scene = WaterScene.Create(_water, new Vector3(0f, 1.5f, -2f));
            yield return new WaitForEndOfFrame();
            _scene.reflection.enabled = false;
            _scene.water.enabled = false;
            yield return null;
            int before = Objects();
            yield return Cycle(_scene.water, 100);
            Assert.That(Objects(), Is.EqualTo(before));
            Assert.That(_scene.water.GetComponent<MeshRenderer>().sharedMaterial, Is.SameAs(_scene.material));
            Assert.That(_scene.water.GetComponent<MeshFilter>().sharedMesh, Is.Null, "the MeshFilter's own (empty) mesh is back");
        }

        [UnityTest]
        public IEnumerator PlanarReflectionCyclesLeaveNothingAndTheWaterKeepsNoStaleTexture()
        {
            _scene = WaterScene.Create(_water, new Vector3(0f, 1.5f, -2f));
            yield return new WaitForEndOfFrame();
            _scene.reflection.enabled = false;
            yield return null;
            int before = Objects();
            yield return Cycle(_scene.reflection, 100);
            Assert.That(Objects(), Is.EqualTo(before));
            Assert.That(Resources.FindObjectsOfTypeAll<RenderTexture>(), Is.Empty, "the reflection textures are released");
            Assert.That(_scene.reflection.reflectionCamera, Is.Null);
            yield return null;
            Assert.That(_scene.water.effects.needsReflectionCamera, Is.False, "without its PlanarReflection the water falls back to the analytic reflection");
            Assert.That(_scene.water.runtimeMaterial.GetTexture(ShaderIDs.ReflectionTex), Is.Not.InstanceOf<RenderTexture>(),
                "a disabled reflection must not leave its released texture bound");
        }

        [UnityTest]
        public IEnumerator CausticsPlaneCyclesLeaveNothingAndADisabledPlaneCopiesNoFlow()
        {
            _scene = WaterScene.Create(_water, new Vector3(0f, 1.5f, -2f));
            // The plane mode: the plane builds its mesh and draws (the water draws its own caustics otherwise).
            _scene.water.causticsTarget = CausticsTarget.Plane;
            GameObject go = Child("Caustics", _caustics, out Material material);
            var caustics = go.AddComponent<CausticsPlane>();
            yield return new WaitForEndOfFrame();
            Assert.That(caustics.isActive, Is.True, "the plane draws in the plane mode");
            Assert.That(go.GetComponent<MeshFilter>().sharedMesh, Is.Not.Null, "with its own mesh");
            caustics.enabled = false;
            yield return null;
            int before = Objects();
            var renderer = go.GetComponent<MeshRenderer>();
            Assert.That(renderer.enabled, Is.True);
            yield return Cycle(caustics, 100);
            Assert.That(Objects(), Is.EqualTo(before));
            Assert.That(renderer.sharedMaterial, Is.SameAs(material));
            Assert.That(renderer.enabled, Is.True, "the renderer's own enabled state is back (the plane hides it while the water draws its caustics)");
            Assert.That(go.GetComponent<MeshFilter>().sharedMesh, Is.Null, "the MeshFilter's own (empty) mesh is back");
            Assert.That(Handlers(_scene.water, "flowUpdated"), Is.Zero, "a disabled plane is no longer told the flow");
            Object.Destroy(material);
        }

        [UnityTest]
        public IEnumerator BackgroundPlaneCyclesLeaveNothingAndPutTheCameraMaskBack()
        {
            _scene = WaterScene.Create(_water, new Vector3(0f, 1.5f, -2f));
            _scene.camera.gameObject.tag = "MainCamera";
            int mask = _scene.camera.cullingMask;
            GameObject go = Child("Background", _background, out Material material);
            go.layer = 8;
            var plane = go.AddComponent<BackgroundPlane>();
            yield return new WaitForEndOfFrame();
            Assert.That(_scene.camera.cullingMask & (1 << 8), Is.Zero, "the plane is hidden from the main camera while enabled");
            plane.enabled = false;
            yield return null;
            Assert.That(_scene.camera.cullingMask, Is.EqualTo(mask));
            int before = Objects();
            yield return Cycle(plane, 100);
            Assert.That(Objects(), Is.EqualTo(before));
            Assert.That(go.GetComponent<MeshFilter>().sharedMesh, Is.Null, "the MeshFilter's own (empty) mesh is back");
            Assert.That(Handlers(_scene.reflection, "beforeReflectionRender"), Is.Zero, "a disabled plane is no longer moved by the reflection");
            Assert.That(_scene.camera.cullingMask, Is.EqualTo(mask), "the main camera's mask as it was");
            Assert.That(_scene.reflection.backgroundLayer, Is.EqualTo(-1), "a disabled plane is no longer the reflection's background");
            Object.Destroy(material);
        }

        [UnityTest]
        public IEnumerator ARComponentCyclesLeaveNothing()
        {
            var cameraObject = new GameObject("AR Camera", typeof(Camera), typeof(ARCameraManager), typeof(ARCameraBackground));
            var feed = cameraObject.AddComponent<ARCameraFeed>();
            var estimation = cameraObject.AddComponent<ARLightEstimation>();
            var depth = cameraObject.AddComponent<ARWaterDepth>();
            try
            {
                yield return new WaitForEndOfFrame();
                foreach (Behaviour component in new Behaviour[] { feed, estimation, depth })
                {
                    component.enabled = false;
                    yield return null;
                    int before = Objects();
                    yield return Cycle(component, 100);
                    Assert.That(Objects(), Is.EqualTo(before), component.GetType().Name);
                }
                Assert.That(CameraFeedTexture.isAvailable, Is.False, "a disabled feed publishes no texture");
                Assert.That(EnvironmentDepth.For(cameraObject.GetComponent<Camera>()), Is.EqualTo(EnvironmentDepthLevel.None), "a disabled depth tier publishes no level");
            }
            finally
            {
                Object.Destroy(cameraObject);
            }
        }

        [UnityTest]
        public IEnumerator DisablingAndEnablingInOneFrameKeepsOneReflectionCamera()
        {
            _scene = WaterScene.Create(_water, new Vector3(0f, 1.5f, -2f));
            yield return new WaitForEndOfFrame();
            _scene.water.gameObject.SetActive(false);
            _scene.water.gameObject.SetActive(true);
            yield return new WaitForEndOfFrame();
            yield return new WaitForEndOfFrame();
            Assert.That(_scene.reflection.lastDecision, Is.EqualTo(ReflectionDecision.Render));
            Assert.That(Resources.FindObjectsOfTypeAll<Camera>().Length, Is.EqualTo(2), "the test camera and one reflection camera");
            Assert.That(_scene.water.runtimeMaterial.GetTexture(ShaderIDs.ReflectionTex), Is.InstanceOf<RenderTexture>());
        }

        [UnityTest]
        public IEnumerator TwoWatersAndTwoCamerasEachGetTheirOwnReflection()
        {
            _scene = WaterScene.Create(_water, new Vector3(0f, 1.5f, -2f));
            var second = WaterScene.Create(_water, new Vector3(2f, 1f, -3f));
            second.water.transform.position = new Vector3(0f, 0f, 4f);
            try
            {
                yield return new WaitForEndOfFrame();
                yield return new WaitForEndOfFrame();
                Assert.That(_scene.reflection.reflectionCamera, Is.Not.Null);
                Assert.That(second.reflection.reflectionCamera, Is.Not.Null);
                Assert.That(second.reflection.reflectionCamera, Is.Not.SameAs(_scene.reflection.reflectionCamera));
                Assert.That(PlanarReflection.IsReflectionCamera(_scene.camera), Is.False);
                Assert.That(PlanarReflection.IsReflectionCamera(second.reflection.reflectionCamera), Is.True);
                Texture a = _scene.water.runtimeMaterial.GetTexture(ShaderIDs.ReflectionTex);
                Texture b = second.water.runtimeMaterial.GetTexture(ShaderIDs.ReflectionTex);
                Assert.That(a, Is.InstanceOf<RenderTexture>());
                Assert.That(b, Is.InstanceOf<RenderTexture>());
                Assert.That(a, Is.Not.SameAs(b), "each water has its own textures");
                Assert.That(Resources.FindObjectsOfTypeAll<Camera>().Length, Is.EqualTo(4), "two test cameras, two reflection cameras");
            }
            finally
            {
                second.Destroy();
            }
        }

        [UnityTest]
        public IEnumerator ADestroyedSourceCameraGivesItsReflectionTextureBack()
        {
            _scene = WaterScene.Create(_water, new Vector3(0f, 1.5f, -2f));
            var other = new GameObject("Second Camera", typeof(Camera));
            other.transform.SetPositionAndRotation(new Vector3(1f, 2f, -2f), Quaternion.LookRotation(new Vector3(-1f, -2f, 2f)));
            yield return new WaitForEndOfFrame();
            int withTwo = Resources.FindObjectsOfTypeAll<RenderTexture>().Length;
            Object.Destroy(other);
            yield return new WaitForEndOfFrame();
            yield return new WaitForEndOfFrame();
            Assert.That(Resources.FindObjectsOfTypeAll<RenderTexture>().Length, Is.EqualTo(withTwo - 1));
        }

        // The water is at y = 0. On it, within ReflectionRules.MinimumHeight of it and below it nothing is mirrored
        // (a black reflection, no pass); just above it, inside the 0.01 clip offset too, the mirror renders: its oblique
        // near plane lies above the mirrored camera.
        [UnityTest]
        public IEnumerator ACameraOnJustAboveAndBelowTheWater([Values(0f, 0.0005f, -0.5f, 0.005f, 0.05f)] float height)
        {
            _scene = WaterScene.Create(_water, new Vector3(0f, height, -2f));
            _scene.camera.transform.rotation = Quaternion.LookRotation(new Vector3(0f, -0.3f, 1f));
            WaterScene.ExpectRefractionSourceLine();
            yield return new WaitForEndOfFrame();
            yield return new WaitForEndOfFrame();
            ReflectionDecision expected = height <= ReflectionRules.MinimumHeight ? ReflectionDecision.SkipBelowWater : ReflectionDecision.Render;
            Assert.That(_scene.reflection.lastDecision, Is.EqualTo(expected));
            Texture bound = _scene.water.runtimeMaterial.GetTexture(ShaderIDs.ReflectionTex);
            if (expected == ReflectionDecision.Render) Assert.That(bound, Is.InstanceOf<RenderTexture>());
            else Assert.That(bound, Is.SameAs(Texture2D.blackTexture));
            LogAssert.NoUnexpectedReceived();
        }

        [UnityTest]
        public IEnumerator AReflectionCameraDestroyedBySomeoneElseIsMadeAgain()
        {
            _scene = WaterScene.Create(_water, new Vector3(0f, 1.5f, -2f));
            yield return new WaitForEndOfFrame();
            Camera first = _scene.reflection.reflectionCamera;
            Assert.That(first, Is.Not.Null);
            Object.Destroy(first.gameObject);
            yield return new WaitForEndOfFrame();
            yield return new WaitForEndOfFrame();
            Assert.That(first == null, Is.True);
            Assert.That(PlanarReflection.IsReflectionCamera(first), Is.False, "the destroyed camera left the list");
            Assert.That(_scene.reflection.reflectionCamera, Is.Not.Null);
            Assert.That(_scene.reflection.lastDecision, Is.EqualTo(ReflectionDecision.Render));
            Assert.That(_scene.water.runtimeMaterial.GetTexture(ShaderIDs.ReflectionTex), Is.InstanceOf<RenderTexture>());
        }
    }
}
