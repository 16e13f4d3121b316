using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using static SailingPlus.ARWater.Tools.Bench.MarkdownTable;

namespace SailingPlus.ARWater.Tools.Bench
{
    // The performance targets the package is held to, checked against one bench run: each row says what this run
    // measured and whether it meets the target. "–": not measured in this run.
    public static class PerformanceTargets
    {
        public const double FullStackRatio = 1.35;          // `all` over `base`, lavapipe medians
        public const double LowRatio = 0.9;                 // `low` over `refr-refl-dist`, lavapipe medians
        public const int PixelInstructions = 260;           // ir3 instr per water pixel, `all`
        public const int PixelSamples = 6;                  // texture samples per water pixel, `all`
        public const string PaperAllEffects = "+5.1 ms";

        public sealed class Row
        {
            public string Target, Measured;
            public bool? Met;                               // null: not measured
        }

        public static List<Row> Check(BenchResult r)
        {
            var rows = new List<Row>();
            var all = BenchConfiguration.Find("all");
            double full = r.RatioToBase(all);
            rows.Add(new Row
            {
                Target = $"full stack at most {Ratio(FullStackRatio)} the base on lavapipe (`all` over `base`)",
                Measured = Ratio(full), Met = double.IsFinite(full) ? full <= FullStackRatio : null,
            });

            var low = r.TimingOf(BenchConfiguration.Find("low"));
            var planar = r.TimingOf(BenchConfiguration.Find("refr-refl-dist"));
            double lowRatio = low == null || planar == null ? double.NaN : FrameStatistics.Ratio(low.Frame.Median, planar.Frame.Median);
            rows.Add(new Row
            {
                Target = $"the low tier at most {Ratio(LowRatio)} the same effects with planar reflection on lavapipe (`low` over `refr-refl-dist`)",
                Measured = Ratio(lowRatio), Met = double.IsFinite(lowRatio) ? lowRatio <= LowRatio : null,
            });

            var under = new[] { r.ShaderOf(all, ShaderCosts.WaterRole), r.ShaderOf(all, ShaderCosts.CausticsRole) }.Where(x => x != null).ToList();
            int? instr = under.Count == 0 || under.Any(x => x.Adreno?.Stats?["instr"] == null) ? null : under.Sum(x => x.Adreno.Stats["instr"].Value);
            int? samples = under.Count == 0 || under.Any(x => x.Spirv == null) ? null : under.Sum(x => x.Spirv.TextureSamples);
            rows.Add(new Row
            {
                Target = $"per water pixel with every paper effect on (`all`): at most {PixelInstructions} ir3 instructions and {PixelSamples} texture samples",
                Measured = $"{I(instr)} instructions, {I(samples)} samples",
                Met = instr.HasValue && samples.HasValue ? instr <= PixelInstructions && samples <= PixelSamples : null,
            });

            var poses = r.ReflectionByPose;
            bool measured = poses.Count > 0 && poses.All(p => p.TextureWidth > 0 && p.WaterInView);
            long outside = poses.Sum(p => p.PixelsDrawnOutsideBounds);
            rows.Add(new Row
            {
                Target = "the reflection pass draws at most the water's screen bounds at every pose",
                Measured = measured ? $"{I(outside)} pixels outside the bounds over {poses.Count} poses" : None,
                Met = measured ? outside == 0 : null,
            });

            var baseTiming = r.BaseTiming;
            var allTiming = r.TimingOf(all);
            double delta = allTiming?.EstimateMs - baseTiming?.EstimateMs ?? double.NaN;
            rows.Add(new Row
            {
                Target = $"the Adreno 619 estimate of the full stack's overhead, next to the paper's {PaperAllEffects}",
                Measured = double.IsFinite(delta) ? $"estimate +{F(delta, 2)} ms" : None, Met = double.IsFinite(delta) ? true : null,
            });
            return rows;
        }

        public static string Section(BenchResult r)
        {
            var t = new MarkdownTable("target", "this run", "met");
            foreach (var row in Check(r)) t.Add(row.Target, row.Measured, row.Met == null ? None : row.Met.Value ? "yes" : "**no**");
            var sb = new StringBuilder(t.ToString());
            string budget = FullStackBudget(r);
            if (budget != null) sb.Append('\n').Append(budget).Append('\n');
            return sb.ToString();
        }

        // What the full-stack ratio leaves over the base, against what the water pass alone adds with every effect on.
        static string FullStackBudget(BenchResult r)
        {
            var b = r.BaseTiming;
            var a = r.TimingOf(BenchConfiguration.Find("all"));
            if (b == null || a == null) return null;
            double budget = (FullStackRatio - 1.0) * b.Frame.Median;
            double water = a.PassMedian(PerformanceMarkdown.WaterPass) - b.PassMedian(PerformanceMarkdown.WaterPass);
            if (!double.IsFinite(budget) || !double.IsFinite(water)) return null;
            double rest = a.Frame.Median - b.Frame.Median - water;
            var allWater = r.ShaderOf(BenchConfiguration.Find("all"), ShaderCosts.WaterRole);
            string samples = allWater?.Spirv != null ? $"with its {allWater.Spirv.TextureSamples} texture samples" : "with every effect";
            return $"On lavapipe {Ratio(FullStackRatio)} leaves {F(budget, 1)} ms over the base's {F(b.Frame.Median, 1)} ms; the water pass alone " +
                   $"takes {F(water, 1)} ms more than the base's {samples}, and everything else the full stack adds (the reflection pass, " +
                   $"the depth and camera-feed copies) {F(rest, 1)} ms.";
        }
    }
}
