using NUnit.Framework;

namespace SailingPlus.ARWater.Tests
{
    // When ARCameraFeed copies the camera image, and how large (CameraFeedDemand).
    public class CameraFeedDemandTests
    {
        [Test]
        public void TheWaterReadsTheFeedOnlyForTheAnalyticTierOrRefractionWithoutTheOpaqueTexture()
        {
            Assert.That(CameraFeedDemand.WaterReaders(ReflectionMode.Planar, true, true), Is.EqualTo(CameraFeedReaders.None));
            Assert.That(CameraFeedDemand.WaterReaders(ReflectionMode.Off, false, false), Is.EqualTo(CameraFeedReaders.None));
            Assert.That(CameraFeedDemand.WaterReaders(ReflectionMode.Analytic, true, true), Is.EqualTo(CameraFeedReaders.AnalyticReflection));
            Assert.That(CameraFeedDemand.WaterReaders(ReflectionMode.Planar, true, false), Is.EqualTo(CameraFeedReaders.Refraction));
            Assert.That(CameraFeedDemand.WaterReaders(ReflectionMode.Analytic, true, false),
                Is.EqualTo(CameraFeedReaders.AnalyticReflection | CameraFeedReaders.Refraction));
        }

        [Test]
        public void NoReaderForMoreThanTheGraceFramesStopsTheCopy()
        {
            const int enabled = 10;
            // Just enabled: copies although nobody reported yet.
            Assert.That(CameraFeedDemand.IsNeeded(enabled, int.MinValue, enabled), Is.True);
            Assert.That(CameraFeedDemand.IsNeeded(enabled + CameraFeedDemand.GraceFrames, int.MinValue, enabled), Is.True);
            // Nobody ever read it: stops after the grace frames.
            Assert.That(CameraFeedDemand.IsNeeded(enabled + CameraFeedDemand.GraceFrames + 1, int.MinValue, enabled), Is.False);
            // A reader on frame 100 keeps the copy of 101..102, not 103.
            Assert.That(CameraFeedDemand.IsNeeded(101, 100, enabled), Is.True);
            Assert.That(CameraFeedDemand.IsNeeded(100 + CameraFeedDemand.GraceFrames, 100, enabled), Is.True);
            Assert.That(CameraFeedDemand.IsNeeded(101 + CameraFeedDemand.GraceFrames, 100, enabled), Is.False);
            // A frame counter that went back (a new play session without domain reload) is not a recent reader.
            Assert.That(CameraFeedDemand.IsNeeded(50, 100, enabled), Is.False);
            Assert.That(CameraFeedDemand.Recent(101, 100, CameraFeedReaders.BackgroundPlane), Is.EqualTo(CameraFeedReaders.BackgroundPlane));
            Assert.That(CameraFeedDemand.Recent(200, 100, CameraFeedReaders.BackgroundPlane), Is.EqualTo(CameraFeedReaders.None));
        }

        [Test]
        public void EachReaderGetsTheSizeItNeedsAndTheLargestWins()
        {
            // The background plane: half the reflection texture it is seen through, never more than half the configured.
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.BackgroundPlane, 0.25f), Is.EqualTo(0.125f));
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.BackgroundPlane, 0.5f), Is.EqualTo(0.25f));
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.BackgroundPlane, 1f), Is.EqualTo(0.25f));
            // The water samples the feed across its own pixels: the configured size.
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.BackgroundPlane | CameraFeedReaders.Refraction, 0.25f), Is.EqualTo(0.5f));
            // The analytic reflection alone: half the configured size; with the background plane, the larger need.
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.AnalyticReflection, 0.25f), Is.EqualTo(0.25f));
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.AnalyticReflection, 0f), Is.EqualTo(0.25f));
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.AnalyticReflection | CameraFeedReaders.BackgroundPlane, 0.4f), Is.EqualTo(0.25f));
            Assert.That(CameraFeedDemand.Scale(1f, CameraFeedReaders.AnalyticReflection | CameraFeedReaders.BackgroundPlane, 0.25f), Is.EqualTo(0.5f));
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.AnalyticReflection | CameraFeedReaders.BackgroundPlane, 0.1f), Is.EqualTo(0.25f));
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.AnalyticReflection | CameraFeedReaders.Refraction, 0f), Is.EqualTo(0.5f));
            // Nobody said (just enabled) or a bad scale: the configured size.
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.None, 0.25f), Is.EqualTo(0.5f));
            Assert.That(CameraFeedDemand.Scale(0.5f, CameraFeedReaders.BackgroundPlane, float.NaN), Is.EqualTo(0.5f));
        }

        [Test]
        public void OneFramesReportsAddUpAndTheNextFrameStartsOver()
        {
            // Frame numbers far from any other test's.
            CameraFeedDemand.Report(7_000_001, CameraFeedReaders.BackgroundPlane, 0.25f);
            CameraFeedDemand.Report(7_000_001, CameraFeedReaders.None);
            CameraFeedDemand.Report(7_000_001, CameraFeedReaders.BackgroundPlane, 0.5f);
            CameraFeedDemand.Report(7_000_001, CameraFeedReaders.Refraction);
            Assert.That(CameraFeedDemand.lastFrame, Is.EqualTo(7_000_001));
            Assert.That(CameraFeedDemand.lastReaders, Is.EqualTo(CameraFeedReaders.BackgroundPlane | CameraFeedReaders.Refraction));
            Assert.That(CameraFeedDemand.lastReflectionScale, Is.EqualTo(0.5f));

            // A frame where every camera reported None records nothing: the last reader frame stays.
            CameraFeedDemand.Report(7_000_002, CameraFeedReaders.None);
            Assert.That(CameraFeedDemand.lastFrame, Is.EqualTo(7_000_001));

            CameraFeedDemand.Report(7_000_003, CameraFeedReaders.AnalyticReflection);
            Assert.That(CameraFeedDemand.lastReaders, Is.EqualTo(CameraFeedReaders.AnalyticReflection));
            Assert.That(CameraFeedDemand.lastReflectionScale, Is.EqualTo(0f));
        }
    }
}
