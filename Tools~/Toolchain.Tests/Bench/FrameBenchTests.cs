using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Bench;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Preview;
using SailingPlus.ARWater.Tools.Vulkan;
using UnityEngine.Experimental.Rendering;

namespace SailingPlus.ARWater.Tools.Tests.Bench
{
    public class FrameBenchTests
    {
        [Test]
        public void EachConfigurationTurnsOnTheSamePreviewEffectsAsItsKeywords()
        {
            foreach (var c in BenchConfiguration.All)
            {
                var e = FrameBench.EffectsOf(c);
                Assert.That(e.Water && e.VirtualObjects, Is.True, c.Id);
                Assert.That(e.Distortion, Is.EqualTo(c.WaterKeywords.Contains("_DISTORTION")), c.Id);
                Assert.That(e.Refraction, Is.EqualTo(c.WaterKeywords.Contains("_REFRACTION")), c.Id);
                Assert.That(e.Reflection == ReflectionMode.Planar, Is.EqualTo(c.WaterKeywords.Contains("_REFLECTION_PLANAR")), c.Id);
                Assert.That(e.Reflection == ReflectionMode.Analytic, Is.EqualTo(c.WaterKeywords.Contains("_REFLECTION_ANALYTIC")), c.Id);
                Assert.That(e.Reflection == ReflectionMode.Off, Is.EqualTo(c.WaterKeywords.Contains("_REFLECTION_OFF")), c.Id);
                Assert.That(e.Caustics && e.CausticsTarget == CausticsTarget.Plane, Is.EqualTo(c.CausticsKeywords != null), c.Id + ": the plane");
                Assert.That(e.Caustics && e.CausticsTarget == CausticsTarget.Water, Is.EqualTo(c.WaterKeywords.Contains("_CAUSTICS")), c.Id + ": the water's own");
                var s = FrameBench.SettingsOf(c, 1080, 2400, 0.5);
                Assert.That((s.Width, s.Height, s.Time, s.OpaqueTexture), Is.EqualTo((1080, 2400, 0.5, true)), "URP's opaque texture on: no _REFRACTION_FEED");
                Assert.That(s.DepthTexture, Is.True, "URP's depth texture on, as in the sample");
                Assert.That(c.WaterKeywords.Contains("_REFRACTION_DEPTH"), Is.EqualTo(e.Refraction), c.Id + ": refraction's leak test");
                Assert.That(s.EnvironmentDepth, Is.EqualTo(c.WaterKeywords.Contains("_DEPTH") ? SailingPlus.ARWater.EnvironmentDepthLevel.DepthTexture : SailingPlus.ARWater.EnvironmentDepthLevel.None), c.Id);
            }
        }

        [Test]
        public void CoveredPixelsCountsWhatThePassWroteOverTransparentBlack()
        {
            var image = new Image(4, 3);
            image.SetPixel(0, 0, 0f, 0f, 0f, 1f);       // black but drawn
            image.SetPixel(3, 2, 1f, 1f, 1f, 1f);
            image.SetPixel(1, 1, 1f, 1f, 1f, 0f);       // colour without alpha: never written by an opaque pass
            Assert.That(FrameBench.CoveredPixels(image), Is.EqualTo(2));
        }

        [TestCase("water (transparent)", true)]
        [TestCase("planar reflection (mirrored camera)", true)]
        [TestCase("final blit", true)]
        [TestCase("camera image (simulated phone camera)", false)]
        [TestCase("camera image (simulated phone depth)", false)]
        [TestCase("depth texture copy", true)]
        [TestCase("readback", false)]
        [TestCase("caustics layer (capture)", false)]
        [TestCase("something new", null)]
        public void ClassifiesPreviewPasses(string pass, bool? phone)
        {
            Assert.That(FrameBench.IsPhoneWork(pass), Is.EqualTo(phone));
        }

        // A small real frame with every effect and capture on: the bench knows every pass the preview times,
        // and the reflection capture is the reflection texture of ReflectionTextureSize.
        [Test]
        public void KnowsEveryPassOfARealPreviewFrame()
        {
            using var renderer = new PreviewRenderer();
            var settings = FrameBench.SettingsOf(BenchConfiguration.Find("all"), 64, 128, 1.0);
            settings.Capture = Captures.All;
            var frame = renderer.Render(settings);
            Assert.That(frame.Timings.Where(t => FrameBench.IsPhoneWork(t.Pass) == null).Select(t => t.Pass), Is.Empty, "passes the bench does not know");
            var phone = frame.Timings.Where(t => FrameBench.IsPhoneWork(t.Pass) == true).Select(t => t.Pass).ToList();
            Assert.That(phone.Any(p => p.StartsWith(PerformanceMarkdown.WaterPass)), Is.True, string.Join(", ", phone));
            Assert.That(phone.Any(p => p.StartsWith(PerformanceMarkdown.ReflectionPass)), Is.True, string.Join(", ", phone));
            Assert.That(frame.ReflectionRendered, Is.True, frame.ReflectionNote);
            Assert.That((frame.Reflection.Width, frame.Reflection.Height), Is.EqualTo((32, 64)), "half width, half height");
            long covered = FrameBench.CoveredPixels(frame.Reflection);
            Assert.That(covered, Is.GreaterThan(0).And.LessThanOrEqualTo(32 * 64));
            // In the format PlanarReflection chose: with its defaults (no HDR) 8-bit sRGB in the sample's Linear project,
            // a quarter of the bytes the preview's float layers take.
            Assert.That(frame.ReflectionTextureFormat, Is.EqualTo(TextureFormat.Rgba8Srgb));
            Assert.That(PreviewRenderer.ReflectionTargetFormat(GraphicsFormat.R8G8B8A8_UNorm), Is.EqualTo(TextureFormat.Rgba8Unorm), "a Gamma project");
            Assert.That(PreviewRenderer.ReflectionTargetFormat(GraphicsFormat.B10G11R11_UFloatPack32), Is.EqualTo(TextureFormat.Rgba16Float), "HDR");
            Assert.Throws<System.ArgumentOutOfRangeException>(() => PreviewRenderer.ReflectionTargetFormat(GraphicsFormat.None));

            // Refraction's leak test needs URP's depth copy, which a phone runs; the depth tier adds the simulated depth
            // image, which it does not.
            Assert.That(phone, Does.Contain("depth texture copy"), "refraction's leak test reads URP's depth texture");
            var depth = renderer.Render(FrameBench.SettingsOf(BenchConfiguration.Find("depth"), 64, 128, 1.0));
            Assert.That(depth.Timings.Where(t => FrameBench.IsPhoneWork(t.Pass) == null).Select(t => t.Pass), Is.Empty, "passes the bench does not know");
            Assert.That(depth.Timings.Where(t => FrameBench.IsPhoneWork(t.Pass) == true).Select(t => t.Pass), Does.Contain("depth texture copy"));
            var reflectionOnly = renderer.Render(FrameBench.SettingsOf(BenchConfiguration.Find("reflection"), 64, 128, 1.0));
            Assert.That(reflectionOnly.Timings.Select(t => t.Pass), Has.None.EqualTo("depth texture copy"), "no refraction, no depth tier: no depth copy");
        }
    }
}
