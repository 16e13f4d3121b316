using NUnit.Framework;
using UnityEngine.Rendering.Universal;

namespace SailingPlus.ARWater.Tests
{
    // Which texture the refraction samples for a camera, and the keywords that follow.
    public class RefractionSourceTests
    {
        [TestCase(false, CameraOverrideOption.Off, true, true)]
        [TestCase(false, CameraOverrideOption.Off, false, false)]
        [TestCase(true, CameraOverrideOption.UsePipelineSettings, true, true)]
        [TestCase(true, CameraOverrideOption.UsePipelineSettings, false, false)]
        [TestCase(true, CameraOverrideOption.On, false, true)]
        [TestCase(true, CameraOverrideOption.Off, true, false)]
        public void OpaqueTextureFollowsTheCameraOverrideElseThePipeline(bool hasData, CameraOverrideOption option, bool pipeline, bool expected)
        {
            Assert.That(CameraOverride.Resolve(hasData, option, pipeline), Is.EqualTo(expected));
        }

        [Test]
        public void TheOpaqueTextureWinsOverTheFeed()
        {
            Assert.That(RefractionRules.Choose(true, true, true), Is.EqualTo(RefractionSource.OpaqueTexture));
            Assert.That(RefractionRules.Choose(true, true, false), Is.EqualTo(RefractionSource.OpaqueTexture));
        }

        [Test]
        public void WithoutTheOpaqueTextureTheFeedIsTheFallback()
        {
            Assert.That(RefractionRules.Choose(true, false, true), Is.EqualTo(RefractionSource.CameraFeed));
        }

        [Test]
        public void WithNeitherOrRefractionOffThereIsNoSource()
        {
            Assert.That(RefractionRules.Choose(true, false, false), Is.EqualTo(RefractionSource.None));
            Assert.That(RefractionRules.Choose(false, true, true), Is.EqualTo(RefractionSource.None));
        }

        static WaterEffects Everything() => WaterEffects.Resolve(WaterQuality.High, new WaterEffectToggles(true, true, ReflectionMode.Planar, true), WaterProblems.None);

        [Test]
        public void TheFeedSourceTurnsOnTheFeedKeyword()
        {
            WaterKeywords k = WaterKeywords.For(Everything(), RefractionSource.CameraFeed);
            Assert.That(k.IsEnabled(ShaderIDs.KeywordRefraction), Is.True);
            Assert.That(k.IsEnabled(ShaderIDs.KeywordRefractionFeed), Is.True);
        }

        [Test]
        public void TheOpaqueSourceLeavesTheFeedKeywordOff()
        {
            WaterKeywords k = WaterKeywords.For(Everything(), RefractionSource.OpaqueTexture);
            Assert.That(k.IsEnabled(ShaderIDs.KeywordRefraction), Is.True);
            Assert.That(k.IsEnabled(ShaderIDs.KeywordRefractionFeed), Is.False);
        }

        [Test]
        public void NoSourceTurnsRefractionOff()
        {
            WaterKeywords k = WaterKeywords.For(Everything(), RefractionSource.None);
            Assert.That(k.IsEnabled(ShaderIDs.KeywordRefraction), Is.False);
            Assert.That(k.IsEnabled(ShaderIDs.KeywordRefractionFeed), Is.False);
        }

        [Test]
        public void EachSourceHasItsOwnMessage()
        {
            string none = RefractionRules.Describe(RefractionSource.None);
            string opaque = RefractionRules.Describe(RefractionSource.OpaqueTexture);
            string feed = RefractionRules.Describe(RefractionSource.CameraFeed);
            Assert.That(opaque, Does.Contain("opaque texture"));
            Assert.That(feed, Does.Contain("camera-feed"));
            Assert.That(none, Does.Contain("off"));
            Assert.That(new[] { none, opaque, feed }, Is.Unique);
        }
    }
}
