using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Bench;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Tests.Bench
{
    // performance.md's targets section, from a made-up run: each row says what the run measured and whether it meets
    // the target, and the budget line puts the water pass against what the full-stack ratio leaves.
    public class PerformanceTargetsTests
    {
        static FrameTiming Timing(string id, double frameMs, double waterMs = double.NaN, double estimateMs = double.NaN)
            => new FrameTiming
            {
                Configuration = BenchConfiguration.Find(id),
                Frame = FrameStatistics.Of(new[] { frameMs }),
                Passes = double.IsNaN(waterMs) ? new (string, double)[0] : new[] { ("water (Water.shader)", waterMs) },
                Estimate = double.IsNaN(estimateMs) ? null : new() { new PassEstimate { Pass = "water", Fragments = 1_000_000, CyclesPerFragment = 83.2 * estimateMs } },
            };

        static BenchResult Run(double allMs = 100, double lowMs = 90, int instr = 254, int samples = 6, long outside = 0)
        {
            var all = BenchConfiguration.Find("all");
            return new BenchResult
            {
                Timings = new[] { Timing("base", 70, 15, 2.6), Timing("all", allMs, 40, 6.7), Timing("low", lowMs), Timing("refr-refl-dist", 105) },
                Shaders = new[]
                {
                    new ShaderCost
                    {
                        Configuration = all, Role = ShaderCosts.WaterRole, Spirv = new SpirvStats { TextureSamples = samples },
                        Adreno = AdrenoResult.FromToolOutput("x", 0, $"file=x gpu=619 instr={instr} non_nops=200 tex_total={samples} full_regs=8 max_waves=12", ""),
                    },
                },
                ReflectionByPose = new[] { "default", "close", "far", "down" }
                    .Select((p, i) => new ReflectionAtPose { Pose = p, TextureWidth = 540, TextureHeight = 1200, WaterInView = true, PixelsDrawnOutsideBounds = i == 2 ? outside : 0 })
                    .ToArray(),
            };
        }

        static bool?[] Met(BenchResult r) => PerformanceTargets.Check(r).Select(x => x.Met).ToArray();

        [Test]
        public void EachTargetIsCheckedAgainstWhatTheRunMeasured()
        {
            var rows = PerformanceTargets.Check(Run());
            Assert.That(rows.Select(x => x.Measured), Is.EqualTo(new[]
            {
                "1.43×", "0.86×", "254 instructions, 6 samples", "0 pixels outside the bounds over 4 poses", "estimate +4.10 ms",
            }));
            Assert.That(Met(Run()), Is.EqualTo(new bool?[] { false, true, true, true, true }));
            // Each the other way (planted: a comparison inverted or a bound off by one fails one of these).
            Assert.That(Met(Run(allMs: 94.5))[0], Is.True, "1.35x exactly is met");
            Assert.That(Met(Run(lowMs: 95))[1], Is.False, "0.905x");
            Assert.That(Met(Run(instr: 261))[2], Is.False);
            Assert.That(Met(Run(instr: 260))[2], Is.True);
            Assert.That(Met(Run(samples: 7))[2], Is.False);
            Assert.That(Met(Run(outside: 1))[3], Is.False);
        }

        [Test]
        public void WhatIsNotMeasuredIsNeitherMetNorMissed()
        {
            var rows = PerformanceTargets.Check(new BenchResult());
            Assert.That(rows.Select(x => x.Met), Is.All.Null);
            Assert.That(PerformanceTargets.Section(new BenchResult()), Does.Not.Contain("leaves"));
        }

        [Test]
        public void TheBudgetLinePutsTheWaterPassAgainstWhatTheRatioLeaves()
        {
            string section = PerformanceTargets.Section(Run());
            Assert.That(section, Does.Contain("1.35× leaves 24.5 ms over the base's 70.0 ms; the water pass alone takes 25.0 ms more than the base's with its 6 texture samples"));
            Assert.That(section, Does.Contain("the depth and camera-feed copies) 5.0 ms."));
            Assert.That(section, Does.Contain("| **no** |"));
        }
    }
}
