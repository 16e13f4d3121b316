using System.Collections;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;
using UnityEngine.TestTools;

namespace SailingPlus.ARWater.Tests
{
    // Frames rendered by URP with a water under a camera. Global render state is saved in SetUp and put back
    // in TearDown, as URP's own Tests/Runtime/RuntimeTests.cs does with the pipeline assets.
    public class ReflectionRenderTests
    {
        bool _fog;
        bool _invertCulling;
        WaterScene _scene;
        Shader _shader;
        readonly TestPipeline _pipeline = new TestPipeline();

        [SetUp]
        public void SetUp()
        {
            _fog = RenderSettings.fog;
            _invertCulling = GL.invertCulling;
            if (!_pipeline.Activate())
                Assert.Ignore("URP could not be made the active render pipeline (a player build of the tests).");
            _shader = WaterScene.LoadWaterShader();
            if (_shader == null) Assert.Ignore("The water shader is not in the project (" + WaterScene.WaterShaderPath + ").");
        }

        [TearDown]
        public void TearDown()
        {
            _scene?.Destroy();
            _scene = null;
            _pipeline.Restore();
            RenderSettings.fog = _fog;
            GL.invertCulling = _invertCulling;
        }

        static IEnumerator Frames(int count)
        {
            for (int i = 0; i < count; i++) yield return new WaitForEndOfFrame();
        }

        [UnityTest]
        public IEnumerator ACameraAboveTheWaterRendersWithTheReflectionBound()
        {
            _scene = WaterScene.Create(_shader, new Vector3(0f, 1.5f, -2f));
            WaterScene.ExpectRefractionSourceLine();
            yield return Frames(3);

            Material material = _scene.water.runtimeMaterial;
            Assert.That(material, Is.Not.Null);
            Assert.That(material, Is.Not.SameAs(_scene.material), "the water renders with its own copy");
            Texture reflection = material.GetTexture(ShaderIDs.ReflectionTex);
            Assert.That(reflection, Is.InstanceOf<RenderTexture>());
            // The part of the full texture the water reads, found in it by the water's UV remap.
            Vector2Int full = ReflectionTextureSize.Compute(_scene.camera.pixelWidth, _scene.camera.pixelHeight, _scene.reflection.textureScale);
            ReflectionViewport.Part part = ExpectedPart(full);
            Assert.That(new Vector2Int(reflection.width, reflection.height), Is.EqualTo(part.size));
            Assert.That(material.GetVector(ShaderIDs.ReflectionUVTransform), Is.EqualTo(ReflectionViewport.UVTransform(part.viewport)));
            Assert.That(_scene.reflection.lastDecision, Is.EqualTo(ReflectionDecision.Render));
            Assert.That(_scene.reflection.reflectionCamera.gameObject.hideFlags, Is.EqualTo(HideFlags.HideAndDontSave));
            LogAssert.NoUnexpectedReceived();
        }

        // What the water covers of this camera's view (the package's ScreenBounds, grown by the reflection distortion)
        // as the part of the full reflection texture to render.
        ReflectionViewport.Part ExpectedPart(Vector2Int full)
        {
            _scene.water.GetCorners(out Vector3 c0, out Vector3 c1, out Vector3 c2, out Vector3 c3);
            Camera camera = _scene.camera;
            float margin = Mathf.Abs(_scene.water.runtimeMaterial.GetFloat(ShaderIDs.ReflectionDistortion));
            Assert.That(ScreenBounds.TryCompute(camera.projectionMatrix * camera.worldToCameraMatrix, c0, c1, c2, c3, margin, out Rect bounds), Is.True);
            return ReflectionViewport.Choose(bounds, full, Vector2Int.zero);
        }

        // A water far below a camera covers a small part of its view: the reflection renders that part alone, into a
        // texture of its size, with the mirrored projection cropped to it; disabled, the water gets the whole-texture
        // remap back. Planted: rendering the full texture, or not setting the remap, fails here.
        [UnityTest]
        public IEnumerator AWaterSmallInViewGetsAReflectionOfItsPartOnly()
        {
            _scene = WaterScene.Create(_shader, new Vector3(0f, 6f, -6f));
            WaterScene.ExpectRefractionSourceLine();
            yield return Frames(3);
            Assert.That(_scene.reflection.lastDecision, Is.EqualTo(ReflectionDecision.Render));
            Material material = _scene.water.runtimeMaterial;
            Texture reflection = material.GetTexture(ShaderIDs.ReflectionTex);
            Vector2Int full = ReflectionTextureSize.Compute(_scene.camera.pixelWidth, _scene.camera.pixelHeight, _scene.reflection.textureScale);
            ReflectionViewport.Part part = ExpectedPart(full);
            Assert.That(reflection.width * reflection.height, Is.LessThan(full.x * full.y / 4), "a small part of the full texture");
            Assert.That(new Vector2Int(reflection.width, reflection.height), Is.EqualTo(part.size));
            // At most the bounds' texels at the full texture's density.
            Assert.That(part.size.x, Is.LessThanOrEqualTo(part.viewport.width * full.x));
            Assert.That(part.size.y, Is.LessThanOrEqualTo(part.viewport.height * full.y));
            Vector4 transform = material.GetVector(ShaderIDs.ReflectionUVTransform);
            Assert.That(transform, Is.EqualTo(ReflectionViewport.UVTransform(part.viewport)));
            // The mirror camera's projection draws into that part what the full one draws there.
            Camera mirror = _scene.reflection.reflectionCamera;
            Assert.That(mirror.targetTexture, Is.SameAs(reflection));
            Assert.That(ReflectionSetup.TryCompute(_scene.camera.worldToCameraMatrix, _scene.camera.projectionMatrix, _scene.water.center,
                _scene.water.up, _scene.reflection.clipPlaneOffset, out ReflectionView reflected), Is.True);
            Matrix4x4 expected = ReflectionViewport.Crop(reflected.projection, part.viewport);
            for (int i = 0; i < 16; i++)
                Assert.That(mirror.projectionMatrix[i], Is.EqualTo(expected[i]).Within(1e-5f), "projection element " + i);

            _scene.reflection.enabled = false;
            Assert.That(material.GetVector(ShaderIDs.ReflectionUVTransform), Is.EqualTo(ReflectionViewport.Whole));
            Assert.That(material.GetTexture(ShaderIDs.ReflectionTex), Is.SameAs(Texture2D.blackTexture));
            LogAssert.NoUnexpectedReceived();
        }

        // A camera moving back and forth across a step of the texture's size keeps its reflection texture: the size
        // rendered stays while it still fits the bounds and is at most a step under the snapped one. Planted: no
        // hysteresis (always the snapped size) creates a texture at every move.
        [UnityTest]
        public IEnumerator APoseMovingBackAndForthKeepsItsReflectionTexture()
        {
            _scene = WaterScene.Create(_shader, new Vector3(0f, 6f, -6f));
            WaterScene.ExpectRefractionSourceLine();
            yield return Frames(3);
            Material material = _scene.water.runtimeMaterial;
            Texture first = material.GetTexture(ShaderIDs.ReflectionTex);
            Assert.That(first, Is.InstanceOf<RenderTexture>());
            Vector2Int full = ReflectionTextureSize.Compute(_scene.camera.pixelWidth, _scene.camera.pixelHeight, _scene.reflection.textureScale);
            Vector2Int size = new Vector2Int(first.width, first.height);
            Assert.That(size, Is.EqualTo(ExpectedPart(full).size));

            // The smallest move closer that the snapped size steps up for (the current size still fits those bounds).
            Transform t = _scene.camera.transform;
            Vector3 here = t.position, closer = here;
            for (int i = 1; i <= 200; i++)
            {
                t.position = here + t.forward * (0.002f * i);
                ReflectionViewport.Part fresh = ExpectedPart(full);
                if (fresh.size != size)
                {
                    bool fits = size.x <= fresh.viewport.width * full.x && size.y <= fresh.viewport.height * full.y;
                    if (fits) closer = t.position;
                    break;
                }
            }
            t.position = here;
            Assert.That(closer, Is.Not.EqualTo(here), "no pose a step away found: the check would mean nothing");

            for (int i = 0; i < 4; i++)
            {
                t.position = i % 2 == 0 ? closer : here;
                yield return Frames(1);
                Assert.That(material.GetTexture(ShaderIDs.ReflectionTex), Is.SameAs(first), "move " + i);
            }
            LogAssert.NoUnexpectedReceived();
        }

        // By default the reflection texture has alpha (RGBA8, sRGB in a linear project): where nothing was mirrored the
        // water shows what is behind it (R11G11B10 has no alpha and would reflect black there).
        [UnityTest]
        public IEnumerator TheDefaultReflectionTextureKeepsItsAlpha()
        {
            _scene = WaterScene.Create(_shader, new Vector3(0f, 1.5f, -2f));
            yield return Frames(2);
            Assert.That(_scene.reflection.allowHdr, Is.False);
            Assert.That(_scene.reflection.textureFormat, Is.EqualTo(UnityEngine.Experimental.Rendering.GraphicsFormat.R8G8B8A8_SRGB));
        }

        [UnityTest]
        public IEnumerator ACameraBelowTheWaterGetsABlackReflectionAndNoError()
        {
            _scene = WaterScene.Create(_shader, new Vector3(0f, -1.5f, -2f));
            WaterScene.ExpectRefractionSourceLine();
            yield return Frames(3);
            Assert.That(_scene.reflection.lastDecision, Is.EqualTo(ReflectionDecision.SkipBelowWater));
            Assert.That(_scene.water.runtimeMaterial.GetTexture(ShaderIDs.ReflectionTex), Is.SameAs(Texture2D.blackTexture));
            Assert.That(_scene.water.runtimeMaterial.GetVector(ShaderIDs.ReflectionUVTransform), Is.EqualTo(ReflectionViewport.Whole));
            LogAssert.NoUnexpectedReceived();
        }

        [UnityTest]
        public IEnumerator FogAndInvertCullingAreRestoredAfterTheReflection([Values(true, false)] bool fog)
        {
            RenderSettings.fog = fog;
            GL.invertCulling = false;
            _scene = WaterScene.Create(_shader, new Vector3(0f, 1.5f, -2f));
            yield return Frames(3);
            Assert.That(_scene.reflection.lastDecision, Is.EqualTo(ReflectionDecision.Render), "the reflection must have rendered for the check to mean anything");
            Assert.That(RenderSettings.fog, Is.EqualTo(fog));
            Assert.That(GL.invertCulling, Is.False);
        }

        // The water is enabled before its PlanarReflection registers (both on one GameObject, the water added
        // first, as the menu does): no "no PlanarReflection" warning may be logged for that moment.
        [UnityTest]
        public IEnumerator EnablingAWaterWithItsReflectionLogsNoMissingReflectionWarning()
        {
            string missing = WaterValidation.Describe(WaterProblems.MissingPlanarReflection);
            int warnings = 0;
            Application.LogCallback count = (message, stackTrace, type) =>
            {
                if (type == LogType.Warning && message.Contains(missing)) warnings++;
            };
            Application.logMessageReceived += count;
            try
            {
                _scene = WaterScene.Create(_shader, new Vector3(0f, 1.5f, -2f));
                yield return Frames(2);
                _scene.water.gameObject.SetActive(false);
                _scene.water.gameObject.SetActive(true);
                yield return Frames(2);
                Assert.That(_scene.reflection.lastDecision, Is.EqualTo(ReflectionDecision.Render), "the reflection must be registered and rendering");
                Assert.That(warnings, Is.Zero);
            }
            finally
            {
                Application.logMessageReceived -= count;
            }
        }

        // The analytic tier's background plane is per material: a second water further away keeps its own plane.
        [UnityTest]
        public IEnumerator EachWaterKeepsItsOwnAnalyticBackground()
        {
            _scene = WaterScene.Create(_shader, new Vector3(0f, 1.5f, -2f));
            var other = new GameObject("Second Water", typeof(MeshFilter), typeof(MeshRenderer));
            other.transform.position = new Vector3(0f, 0f, 3f);
            var otherMaterial = new Material(_shader);
            other.GetComponent<MeshRenderer>().sharedMaterial = otherMaterial;
            var otherWater = other.AddComponent<WaterSurface>();
            otherWater.size = new Vector2(2f, 2f);
            other.AddComponent<PlanarReflection>();
            try
            {
                yield return Frames(3);
                Vector4 near = _scene.water.runtimeMaterial.GetVector(ShaderIDs.BackgroundPlane);
                Vector4 far = otherWater.runtimeMaterial.GetVector(ShaderIDs.BackgroundPlane);
                Assert.That(near, Is.Not.EqualTo(Vector4.zero), "the reflection must have set the plane for the check to mean anything");
                Assert.That(far, Is.Not.EqualTo(near));
                Assert.That(otherWater.runtimeMaterial.GetVector(ShaderIDs.BackgroundU), Is.Not.EqualTo(_scene.water.runtimeMaterial.GetVector(ShaderIDs.BackgroundU)));
            }
            finally
            {
                Object.Destroy(other);
                Object.Destroy(otherMaterial);
            }
        }

        [UnityTest]
        public IEnumerator DisablingTheWaterPutsTheOriginalMaterialBack()
        {
            _scene = WaterScene.Create(_shader, new Vector3(0f, 1.5f, -2f));
            yield return Frames(1);
            var renderer = _scene.water.GetComponent<MeshRenderer>();
            Assert.That(renderer.sharedMaterial, Is.SameAs(_scene.water.runtimeMaterial));
            _scene.water.enabled = false;
            Assert.That(renderer.sharedMaterial, Is.SameAs(_scene.material));
        }
    }
}
