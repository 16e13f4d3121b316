using System;
using NUnit.Framework;
using SailingPlus.ARWater.Samples.ARWaterDemo;
using SailingPlus.ARWater.Tests;

namespace SailingPlus.ARWater.Tools.Tests.Sample
{
    public class FrameTimeStatsTests
    {
        // Adds `frames` frames of equal duration 1 / fps.
        static void AddSteady(FrameTimeStats stats, float fps, int frames)
        {
            for (int i = 0; i < frames; i++) Assert.That(stats.Add(1f / fps), Is.True);
        }

        [Test]
        public void SteadyThirtyFpsReadsThirtyInEveryColumn()
        {
            var stats = new FrameTimeStats(5f, 1f);
            AddSteady(stats, 30f, 300);
            FrameTimeSummary s = stats.Summarize();

            Assert.That(s.averageFps, Is.EqualTo(30f).Within(0.01f));
            Assert.That(s.minFps, Is.EqualTo(30f).Within(0.01f));
            Assert.That(s.maxFps, Is.EqualTo(30f).Within(0.01f));
            Assert.That(s.averageMs, Is.EqualTo(1000f / 30f).Within(0.01f));
            Assert.That(s.minMs, Is.EqualTo(1000f / 30f).Within(0.01f));
            Assert.That(s.maxMs, Is.EqualTo(1000f / 30f).Within(0.01f));
            Assert.That(s.intervalCount, Is.EqualTo(5));
        }

        [Test]
        public void ReproducesAPaperTableOneRowFromPerSecondRates()
        {
            // Table 1, "Reflection": min 24, max 30, average 27 fps. Five seconds at 30, 24, 27, 30 and 24 fps
            // are 135 frames in 5 s.
            var stats = new FrameTimeStats(5f, 1f);
            foreach (int fps in new[] { 30, 24, 27, 30, 24 }) AddSteady(stats, fps, fps);
            FrameTimeSummary s = stats.Summarize();

            Assert.That(s.frameCount, Is.EqualTo(135));
            Assert.That(s.intervalCount, Is.EqualTo(5));
            Assert.That(s.minFps, Is.EqualTo(24f).Within(0.01f));
            Assert.That(s.maxFps, Is.EqualTo(30f).Within(0.01f));
            Assert.That(s.averageFps, Is.EqualTo(27f).Within(0.01f));
            Assert.That(s.minMs, Is.EqualTo(1000f / 30f).Within(0.01f));
            Assert.That(s.maxMs, Is.EqualTo(1000f / 24f).Within(0.01f));
        }

        [Test]
        public void OneHitchShowsInFrameTimesMoreThanInPerSecondFps()
        {
            var stats = new FrameTimeStats(5f, 1f);
            AddSteady(stats, 30f, 30);
            stats.Add(0.1f);
            AddSteady(stats, 30f, 60);
            FrameTimeSummary s = stats.Summarize();

            Assert.That(s.maxMs, Is.EqualTo(100f).Within(0.01f));
            Assert.That(1000f / s.maxMs, Is.EqualTo(10f).Within(0.01f));
            // The interval holding the hitch still counts ~28 frames in its second.
            Assert.That(s.minFps, Is.GreaterThan(25f).And.LessThan(30f));
            Assert.That(s.maxFps, Is.EqualTo(30f).Within(0.01f));
        }

        [Test]
        public void OldFramesLeaveTheWindow()
        {
            var stats = new FrameTimeStats(2f, 1f);
            AddSteady(stats, 60f, 600);
            AddSteady(stats, 20f, 60);
            FrameTimeSummary s = stats.Summarize();

            Assert.That(s.averageFps, Is.EqualTo(20f).Within(0.01f));
            Assert.That(s.minMs, Is.EqualTo(50f).Within(0.01f));
            Assert.That(s.seconds, Is.GreaterThanOrEqualTo(2f - 1e-4f));
            Assert.That(s.seconds, Is.LessThan(2f + 0.05f));
        }

        [Test]
        public void TheWindowSpansAtLeastItsLengthOnceThatMuchTimeIsRecorded()
        {
            var stats = new FrameTimeStats(1f, 0.5f);
            AddSteady(stats, 8f, 20);
            // 1/8 s frames: the newest 8 cover exactly 1 s, a ninth would be surplus.
            Assert.That(stats.count, Is.EqualTo(8));
            Assert.That(stats.Summarize().seconds, Is.EqualTo(1f));
        }

        [Test]
        public void AFullBufferDropsItsOldestFrame()
        {
            var stats = new FrameTimeStats(5f, 1f, capacity: 10);
            AddSteady(stats, 60f, 15);
            stats.Add(0.5f);
            FrameTimeSummary s = stats.Summarize();

            Assert.That(stats.count, Is.EqualTo(10));
            Assert.That(s.frameCount, Is.EqualTo(10));
            Assert.That(s.seconds, Is.EqualTo(9f / 60f + 0.5f).Within(1e-5f));
            Assert.That(s.maxMs, Is.EqualTo(500f).Within(0.01f));
        }

        [Test]
        public void RejectsDurationsThatAreNotPositiveFiniteNumbers()
        {
            var stats = new FrameTimeStats();
            AddSteady(stats, 30f, 3);
            foreach (float bad in new[] { float.NaN, float.PositiveInfinity, float.NegativeInfinity, 0f, -0.016f })
                Assert.That(stats.Add(bad), Is.False, bad.ToString());

            FrameTimeSummary s = stats.Summarize();
            Assert.That(stats.rejectedCount, Is.EqualTo(5));
            Assert.That(s.frameCount, Is.EqualTo(3));
            Assert.That(s.averageFps, Is.EqualTo(30f).Within(0.01f));
            Assert.That(float.IsNaN(s.maxMs) || float.IsNaN(s.minMs), Is.False);
        }

        [Test]
        public void AnEmptyWindowReportsZerosNotNaN()
        {
            FrameTimeSummary s = new FrameTimeStats().Summarize();
            Assert.That(s.frameCount, Is.EqualTo(0));
            Assert.That(s.averageFps, Is.EqualTo(0f));
            Assert.That(s.averageMs, Is.EqualTo(0f));
            Assert.That(s.minMs, Is.EqualTo(0f));
            Assert.That(s.maxMs, Is.EqualTo(0f));
            Assert.That(s.minFps, Is.EqualTo(0f));
            Assert.That(s.maxFps, Is.EqualTo(0f));
        }

        [Test]
        public void FpsRangeWaitsForOneCompleteInterval()
        {
            var stats = new FrameTimeStats(5f, 1f);
            AddSteady(stats, 60f, 59);
            FrameTimeSummary s = stats.Summarize();

            Assert.That(s.intervalCount, Is.EqualTo(0));
            Assert.That(s.minFps, Is.EqualTo(0f));
            Assert.That(s.maxFps, Is.EqualTo(0f));
            Assert.That(s.averageFps, Is.EqualTo(60f).Within(0.01f));

            stats.Add(1f / 60f);
            stats.Add(1f / 60f);
            Assert.That(stats.Summarize().intervalCount, Is.EqualTo(1));
        }

        [Test]
        public void ClearEmptiesTheWindow()
        {
            var stats = new FrameTimeStats();
            AddSteady(stats, 30f, 100);
            stats.Add(float.NaN);
            stats.Clear();

            Assert.That(stats.count, Is.EqualTo(0));
            Assert.That(stats.rejectedCount, Is.EqualTo(0));
            Assert.That(stats.Summarize().frameCount, Is.EqualTo(0));
            AddSteady(stats, 10f, 5);
            Assert.That(stats.Summarize().averageFps, Is.EqualTo(10f).Within(0.01f));
        }

        [Test]
        public void RefusesASettingThatCannotWork()
        {
            Assert.Throws<ArgumentOutOfRangeException>(() => new FrameTimeStats(0f));
            Assert.Throws<ArgumentOutOfRangeException>(() => new FrameTimeStats(float.NaN));
            Assert.Throws<ArgumentOutOfRangeException>(() => new FrameTimeStats(float.PositiveInfinity));
            Assert.Throws<ArgumentOutOfRangeException>(() => new FrameTimeStats(5f, 0f));
            Assert.Throws<ArgumentOutOfRangeException>(() => new FrameTimeStats(5f, 6f));
            Assert.Throws<ArgumentOutOfRangeException>(() => new FrameTimeStats(5f, 1f, 0));
        }

        [Test]
        public void AddingAndSummarizingDoNotAllocate()
        {
            var stats = new FrameTimeStats(5f, 1f, 600);
            long bytes = Allocations.OfSecondRun(() =>
            {
                for (int i = 0; i < 5000; i++)
                {
                    stats.Add(i % 7 == 0 ? 0.05f : 1f / 60f);
                    if (i % 15 == 0) stats.Summarize();
                }
            });
            Assert.That(stats.count, Is.GreaterThan(100));
            Assert.That(bytes, Is.EqualTo(0));
        }
    }
}
