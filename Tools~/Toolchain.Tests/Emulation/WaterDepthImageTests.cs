using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.AR;
using SailingPlus.ARWater.Tools.Tests.Parity;
using UnityEngine;
using UnityEngine.Rendering.Universal;
using UnityEngine.XR.ARFoundation;

using SailingPlus.ARWater.Tools.Tests.Sample;

namespace SailingPlus.ARWater.Tools.Tests.Emulation
{
    // ARWaterDepth's depth image (EnvironmentDepthImage) on the emulated engine: the sample scene on a simulated phone
    // with depth publishes the AROcclusionManager's environmentDepthTexture and the camera background's display
    // transform as the water's globals, withdraws them when disabled and before the first depth image, and publishes
    // them again when enabled. And the display transform's rows against ARCore's row-vector product.
    [NonParallelizable]
    public class WaterDepthImageTests
    {
        PlayingSample _sample;

        [SetUp]
        public void SetUp() => _sample = new PlayingSample();

        [TearDown]
        public void TearDown() => _sample.Dispose();

        // A portrait phone: ARCore's display transform turns the landscape image a quarter (u' = 1 - v, v' = u).
        static readonly Matrix4x4 Portrait = new Matrix4x4(
            new Vector4(0f, -1f, 1f, 0f), new Vector4(1f, 0f, 0f, 0f), new Vector4(0f, 0f, 1f, 0f), new Vector4(0f, 0f, 0f, 1f));

        ARWaterDepth PlaySample(Texture2D depthImage)
        {
            ARSimulation.environmentDepthSupported = true;
            ARSimulation.environmentDepthTexture = depthImage;
            ARSimulation.displayMatrix = Portrait;
            _sample.Load(floor: false);
            PlayingSample.Frames(90);
            var depth = Camera.main.GetComponent<ARWaterDepth>();
            Assert.That(depth.level, Is.EqualTo(EnvironmentDepthLevel.DepthTexture), depth.problems.ToString());
            return depth;
        }

        static Vector4 Global(int id) => Shader.GetGlobalVector(id);

        static void AssertWithdrawn(string when)
        {
            Assert.That(EnvironmentDepthImage.isAvailable, Is.False, when);
            Assert.That(Shader.GetGlobalTexture(ShaderIDs.EnvironmentDepthTex), Is.SameAs(Texture2D.blackTexture), when + ": no texture AR Foundation may destroy stays bound");
            Assert.That(Global(ShaderIDs.EnvironmentDepthParams), Is.EqualTo(Vector4.zero), when + ": the water reads no depth image");
        }

        [Test]
        public void OnAPhoneWithDepthTheDepthImageAndDisplayTransformArePublishedUntilARWaterDepthIsDisabled()
        {
            var image = new Texture2D(16, 12) { name = "Depth image" };
            ARWaterDepth depth = PlaySample(image);
            Material background = Camera.main.GetComponent<ARCameraBackground>().material;
            Assert.That(background.GetMatrix(ShaderIDs.ARBackgroundDisplayTransform), Is.EqualTo(Portrait), "the background draws with the frame's display matrix");

            Assert.That(depth.publishesDepthImage, Is.True);
            Assert.That(EnvironmentDepthImage.isAvailable, Is.True);
            Assert.That(Shader.GetGlobalTexture(ShaderIDs.EnvironmentDepthTex), Is.SameAs(image), "the occlusion manager's environmentDepthTexture");
            // The background's (u, v, 1, 0) * M: u' = -v + 1, v' = u.
            Assert.That(Global(ShaderIDs.EnvironmentDepthU), Is.EqualTo(new Vector4(0f, -1f, 1f, 0f)));
            Assert.That(Global(ShaderIDs.EnvironmentDepthV), Is.EqualTo(new Vector4(1f, 0f, 0f, 0f)));
            Assert.That(Global(ShaderIDs.EnvironmentDepthParams), Is.EqualTo(new Vector4(1f, 1f, 0f, 0f)), "published, an unscaled camera");

            depth.enabled = false;
            AssertWithdrawn("disabled");
            Assert.That(depth.publishesDepthImage, Is.False);

            depth.enabled = true;
            PlayingSample.Frames(1);
            Assert.That(Shader.GetGlobalTexture(ShaderIDs.EnvironmentDepthTex), Is.SameAs(image), "enabled again: published again");
            Assert.That(Global(ShaderIDs.EnvironmentDepthParams).x, Is.EqualTo(1f));

            Object.Destroy(depth.gameObject);
            PlayingSample.Frames(1);
            Assert.That(EnvironmentDepthImage.isAvailable, Is.False, "destroyed with its camera");
            Assert.That(_sample.Logs.Where(l => l.type == LogType.Error || l.type == LogType.Exception), Is.Empty);
        }

        // Before the first depth image the occlusion manager has none (its environmentDepthTexture is null): the water
        // must render as before, so nothing is published, and the first image is published the frame it comes.
        [Test]
        public void BeforeTheFirstDepthImageNothingIsPublished()
        {
            ARWaterDepth depth = PlaySample(null);
            Assert.That(depth.publishesDepthImage, Is.False);
            AssertWithdrawn("no depth image yet");

            var image = new Texture2D(16, 12);
            ARSimulation.environmentDepthTexture = image;
            PlayingSample.Frames(1);
            Assert.That(depth.publishesDepthImage, Is.True);
            Assert.That(Shader.GetGlobalTexture(ShaderIDs.EnvironmentDepthTex), Is.SameAs(image));
        }

        // Occlusion without URP's depth texture (DepthBuffer): the water has no _DEPTH to read the image with.
        [Test]
        public void BelowTheDepthTextureLevelNothingIsPublished()
        {
            ARWaterDepth depth = PlaySample(new Texture2D(16, 12));
            Camera.main.GetComponent<UniversalAdditionalCameraData>().requiresDepthOption = CameraOverrideOption.Off;
            PlayingSample.Frames(1);
            Assert.That(depth.level, Is.EqualTo(EnvironmentDepthLevel.DepthBuffer), depth.problems.ToString());
            Assert.That(depth.publishesDepthImage, Is.False);
            AssertWithdrawn("depth buffer only");
        }

        // An XR Origin scaled 2x: the background multiplies the depth image by the camera's forward scale.
        [Test]
        public void AScaledCameraPublishesItsForwardScale()
        {
            ARWaterDepth depth = PlaySample(new Texture2D(16, 12));
            Transform origin = depth.transform.parent;
            Assert.That(origin, Is.Not.Null, "the AR camera sits under its XR Origin");
            origin.localScale = new Vector3(2f, 2f, 2f);
            PlayingSample.Frames(1);
            Assert.That(Global(ShaderIDs.EnvironmentDepthParams).y, Is.EqualTo(2f).Within(1e-5f));
        }

        // ---- the display transform's rows (pure) ----

        // ARCore's background: tc = (vec4(u, v, 1, 0) * _UnityDisplayTransform).xy, a row vector times the matrix,
        // which is Mᵀ (u, v, 1, 0) in Unity's column-vector terms. The rows, through DepthUV (the HLSL's C# mirror,
        // which the parity test runs on lavapipe), give the same for the parity grid's display transforms and a
        // general one.
        [Test]
        public void TheRowsGiveARCoresRowVectorProduct()
        {
            var general = new Matrix4x4(new Vector4(0.3f, -0.7f, 5f, 9f), new Vector4(0.9f, 0.2f, -4f, 8f), new Vector4(0.05f, 0.6f, 7f, 6f), new Vector4(3f, 2f, 1f, 1f));
            foreach (Matrix4x4 m in ParityCases.DisplayMatrices().Append(general))
            {
                Assert.That(EnvironmentDepthImage.TryDisplayUVRows(m, out Vector4 rowU, out Vector4 rowV), Is.True, m.ToString());
                foreach (var uv in new[] { new Vector2(0f, 0f), new Vector2(1f, 0f), new Vector2(0f, 1f), new Vector2(0.3f, 0.8f) })
                {
                    Vector4 arcore = m.transpose * new Vector4(uv.x, uv.y, 1f, 0f);
                    Vector2 ours = EnvironmentDepthImage.DepthUV(uv, rowU, rowV);
                    Assert.That(ours.x, Is.EqualTo(arcore.x).Within(1e-6f), $"u at {uv} for\n{m}");
                    Assert.That(ours.y, Is.EqualTo(arcore.y).Within(1e-6f), $"v at {uv} for\n{m}");
                }
            }
        }

        [Test]
        public void AnUnsetOrBrokenDisplayTransformPublishesNothing()
        {
            var nan = Matrix4x4.identity;
            nan.m10 = float.NaN;
            foreach (Matrix4x4 m in new[] { Matrix4x4.zero, nan })
            {
                Assert.That(EnvironmentDepthImage.TryDisplayUVRows(m, out Vector4 u, out Vector4 v), Is.False, m.ToString());
                Assert.That(u, Is.EqualTo(Vector4.zero));
                Assert.That(v, Is.EqualTo(Vector4.zero));
            }
            var owner = new GameObject("Owner");
            Assert.That(EnvironmentDepthImage.Publish(owner, new Texture2D(4, 4), Matrix4x4.identity, 1f), Is.True);
            Assert.That(EnvironmentDepthImage.Publish(owner, new Texture2D(4, 4), Matrix4x4.zero, 1f), Is.False);
            AssertWithdrawn("an unset display transform");
            Assert.That(EnvironmentDepthImage.Publish(owner, null, Matrix4x4.identity, 1f), Is.False);
            AssertWithdrawn("no image");
        }

        [Test]
        public void OnlyTheOwnerWithdrawsTheImage()
        {
            var owner = new GameObject("Owner");
            var other = new GameObject("Other");
            var image = new Texture2D(4, 4);
            EnvironmentDepthImage.Publish(owner, image, Matrix4x4.identity, 0f);
            Assert.That(Global(ShaderIDs.EnvironmentDepthParams), Is.EqualTo(new Vector4(1f, 1f, 0f, 0f)), "a forward scale of 0 multiplies by 1, as ARCore's background");
            EnvironmentDepthImage.Withdraw(other);
            Assert.That(EnvironmentDepthImage.current, Is.SameAs(image));
            EnvironmentDepthImage.Withdraw(owner);
            AssertWithdrawn("withdrawn by its owner");
        }
    }
}
