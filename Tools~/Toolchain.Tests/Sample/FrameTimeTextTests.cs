using System;
using NUnit.Framework;
using SailingPlus.ARWater.Samples.ARWaterDemo;
using SailingPlus.ARWater.Tests;

namespace SailingPlus.ARWater.Tools.Tests.Sample
{
    public class FrameTimeTextTests
    {
        static string Write(FrameTimeSummary summary)
        {
            var buffer = new char[FrameTimeText.MaxLength];
            int n = FrameTimeText.Write(summary, buffer);
            return new string(buffer, 0, n);
        }

        [Test]
        public void WritesBothLinesWithOneDecimal()
        {
            // 135 frames in 5 s = 27.0 fps, 37.037... ms.
            var summary = new FrameTimeSummary(135, 5f, 33.3333f, 41.6667f, 5, 1f, 24f, 30f);
            Assert.That(Write(summary), Is.EqualTo(
                "FPS avg 27.0  min 24.0  max 30.0  (1.0 s)\n" +
                "ms  avg 37.0  min 33.3  max 41.7  (frame)"));
        }

        [Test]
        public void FpsRangeIsDashedUntilAnIntervalIsComplete()
        {
            var summary = new FrameTimeSummary(10, 10f / 60f, 16.6667f, 16.6667f, 0, 1f, 0f, 0f);
            Assert.That(Write(summary), Is.EqualTo(
                "FPS avg 60.0  min --  max --  (1.0 s)\n" +
                "ms  avg 16.7  min 16.7  max 16.7  (frame)"));
        }

        [Test]
        public void AnEmptySummaryIsAllDashes()
        {
            var summary = new FrameTimeSummary(0, 0f, 0f, 0f, 0, 0.5f, 0f, 0f);
            Assert.That(Write(summary), Is.EqualTo(
                "FPS avg --  min --  max --  (0.5 s)\n" +
                "ms  avg --  min --  max --  (frame)"));
        }

        [Test]
        public void RoundsHalfAwayFromZero()
        {
            // 0.25 and 0.75 are exact in binary, so the rounding rule is what decides.
            var summary = new FrameTimeSummary(1, 1f, 0.25f, 1000.75f, 1, 1f, 0.05f, 999.95f);
            string text = Write(summary);
            Assert.That(text, Does.Contain("min 0.3  max 1000.8"));
            Assert.That(text, Does.StartWith("FPS avg 1.0  min 0.1  max 1000.0"));
        }

        [Test]
        public void OutOfRangeValuesAreDashedAndTheLengthBoundHolds()
        {
            var huge = new FrameTimeSummary(1, 1e-9f, 1e7f, 999999.96f, 1, 1f, -999999.96f, float.NaN);
            var buffer = new char[FrameTimeText.MaxLength];
            int n = FrameTimeText.Write(huge, buffer);
            string text = new string(buffer, 0, n);

            Assert.That(n, Is.LessThanOrEqualTo(FrameTimeText.MaxLength));
            // The largest float below the limit, 999999.9375, rounds to 999999.9.
            Assert.That(text, Does.StartWith("FPS avg --  min -999999.9  max --"));
            Assert.That(text, Does.Contain("min --  max 999999.9"));
        }

        [Test]
        public void RefusesABufferThatMayBeTooShort()
        {
            var summary = new FrameTimeSummary(1, 1f, 1f, 1f, 1, 1f, 1f, 1f);
            Assert.Throws<ArgumentException>(() => FrameTimeText.Write(summary, new char[FrameTimeText.MaxLength - 1]));
            Assert.Throws<ArgumentNullException>(() => FrameTimeText.Write(summary, null));
        }

        [Test]
        public void WritingDoesNotAllocate()
        {
            var buffer = new char[FrameTimeText.MaxLength];
            var summary = new FrameTimeSummary(150, 5f, 16.2f, 41.7f, 5, 1f, 24f, 30f);
            int n = 0;
            long bytes = Allocations.OfSecondRun(() =>
            {
                for (int i = 0; i < 1000; i++) n = FrameTimeText.Write(summary, buffer);
            });
            Assert.That(n, Is.GreaterThan(0));
            Assert.That(bytes, Is.EqualTo(0));
        }
    }
}
