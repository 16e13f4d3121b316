using NUnit.Framework;
using SailingPlus.ARWater.AR;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Tests
{
    public class LightEstimationRulesTests
    {
        const LightEstimation Hdr = EstimatedLight.EnvironmentalHdr;
        const int Judged = LightEstimationRules.FramesBeforeJudgingSupport;

        static LightEstimationProblems Check(bool manager = true, LightEstimation requested = Hdr, LightEstimation current = Hdr,
            ARSessionState state = ARSessionState.SessionTracking, int frames = Judged, bool light = true, bool directional = true)
            => LightEstimationRules.Check(manager, requested, current, state, frames, light, directional);

        [Test]
        public void ACameraManagerThatGetsWhatItRequestsAndADirectionalLightHaveNoProblems()
        {
            Assert.That(Check(), Is.EqualTo(LightEstimationProblems.None));
            Assert.That(LightEstimationRules.Describe(LightEstimationProblems.None, Hdr, Hdr), Is.Empty);
            Assert.That(Hdr, Is.EqualTo(LightEstimation.MainLightDirection | LightEstimation.MainLightIntensity | LightEstimation.AmbientSphericalHarmonics));
        }

        [Test]
        public void NoCameraManagerIsReportedAndNothingAboutItsRequest()
        {
            var p = Check(manager: false, requested: LightEstimation.None, current: LightEstimation.None);
            Assert.That(p, Is.EqualTo(LightEstimationProblems.NoCameraManager));
            Assert.That(p & LightEstimationProblems.Blocking, Is.Not.EqualTo(LightEstimationProblems.None));
            Assert.That(LightEstimationRules.Describe(p, LightEstimation.None, LightEstimation.None), Does.Contain("No ARCameraManager"));
        }

        [Test]
        public void NoRequestedLightEstimationIsReported()
        {
            var p = Check(requested: LightEstimation.None, current: LightEstimation.None);
            Assert.That(p, Is.EqualTo(LightEstimationProblems.NotRequested));
            Assert.That(LightEstimationRules.IsWarning(p), Is.True);
            Assert.That(LightEstimationRules.Describe(p, LightEstimation.None, LightEstimation.None), Does.Contain("requests no light estimation"));
        }

        [Test]
        public void SupportIsJudgedOnlyAfterFramesHaveArrived()
        {
            Assert.That(Check(current: LightEstimation.None, frames: 0), Is.EqualTo(LightEstimationProblems.None), "the provider may start its mode late");
            Assert.That(Check(current: LightEstimation.None, frames: Judged - 1), Is.EqualTo(LightEstimationProblems.None));
            var p = Check(current: LightEstimation.None, frames: Judged);
            Assert.That(p, Is.EqualTo(LightEstimationProblems.NotSupported));
            Assert.That(LightEstimationRules.Describe(p, Hdr, LightEstimation.None), Does.Contain("estimates none"));
        }

        [Test]
        public void ADeviceWithoutARIsNotSupportedAtOnce()
        {
            Assert.That(Check(state: ARSessionState.Unsupported, current: LightEstimation.None, frames: 0), Is.EqualTo(LightEstimationProblems.NotSupported));
        }

        [Test]
        public void PartOfTheRequestIsOnlyANote()
        {
            // ARCore runs one mode: asking for both gives one of them.
            var everything = Hdr | LightEstimation.AmbientIntensity | LightEstimation.AmbientColor;
            var p = Check(requested: everything, current: Hdr);
            Assert.That(p, Is.EqualTo(LightEstimationProblems.PartlySupported));
            Assert.That(LightEstimationRules.IsWarning(p), Is.False);
            Assert.That(p & LightEstimationProblems.Blocking, Is.EqualTo(LightEstimationProblems.None));
            Assert.That(LightEstimationRules.Describe(p, everything, Hdr), Does.Contain("of the requested"));
        }

        [Test]
        public void NoLightOrALightThatIsNotDirectionalIsReported()
        {
            Assert.That(Check(light: false, directional: false), Is.EqualTo(LightEstimationProblems.NoTargetLight));
            Assert.That(Check(directional: false), Is.EqualTo(LightEstimationProblems.NotDirectional));
            Assert.That(LightEstimationRules.Describe(LightEstimationProblems.NoTargetLight, Hdr, Hdr), Does.Contain("No target light"));
            Assert.That(LightEstimationRules.Describe(LightEstimationProblems.NotDirectional, Hdr, Hdr), Does.Contain("not directional"));
            // Without a light the ambient probe still follows: not blocking.
            Assert.That(LightEstimationProblems.NoTargetLight & LightEstimationProblems.Blocking, Is.EqualTo(LightEstimationProblems.None));
        }

        [Test]
        public void SeveralProblemsGiveOneLineEach()
        {
            var p = Check(requested: LightEstimation.None, light: false);
            Assert.That(p, Is.EqualTo(LightEstimationProblems.NotRequested | LightEstimationProblems.NoTargetLight));
            Assert.That(LightEstimationRules.Describe(p, LightEstimation.None, LightEstimation.None).Split('\n'), Has.Length.EqualTo(2));
        }
    }
}
