using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Bench;
using SailingPlus.ARWater.Tools.Preview;

namespace SailingPlus.ARWater.Tools.Tests.Bench
{
    // The Adreno 619 cost model (AdrenoEstimate) and what it is fed: the preview's fragment counts and the
    // camera-feed readers. No time is asserted: the model's arithmetic and inputs are.
    public class AdrenoEstimateTests
    {
        static AdrenoStats Stats(int instr, int nonNops, int tex, int waves)
            => AdrenoStats.Parse($"file=x gpu=619 instr={instr} non_nops={nonNops} tex_total={tex} full_regs=6 max_waves={waves}");

        [Test]
        public void AFragmentCostsItsAluSlotsOrItsTextureFetchesWhicheverIsLarger()
        {
            // ALU-bound: 180 slots against 5 x 16 = 80.
            Assert.That(AdrenoEstimate.CyclesPerFragment(Stats(213, 180, 5, 16)), Is.EqualTo(180.0));
            // Texture-bound: 6 slots against 1 x 16.
            Assert.That(AdrenoEstimate.CyclesPerFragment(Stats(6, 6, 1, 16)), Is.EqualTo(16.0));
            // Enough waves hide the nops; 4 waves hide half of them (planted: instr always, or non_nops always, fails one).
            Assert.That(AdrenoEstimate.CyclesPerFragment(Stats(265, 219, 5, 8)), Is.EqualTo(219.0));
            Assert.That(AdrenoEstimate.CyclesPerFragment(Stats(265, 219, 5, 4)), Is.EqualTo(219.0 + 46 * 0.5));
            Assert.That(double.IsNaN(AdrenoEstimate.CyclesPerFragment(null)), Is.True);
        }

        [Test]
        public void ShadingAndCopiesTakeTheirTimeFromTheGpusRates()
        {
            // 128 lanes x 650 MHz = 83.2e9 fragment slots per second: a million fragments of 83.2 cycles is 1 ms.
            var shade = new PassEstimate { Fragments = 1_000_000, CyclesPerFragment = 83.2 };
            Assert.That(shade.Ms, Is.EqualTo(1.0).Within(1e-9));
            // 17 MB over 17 GB/s is 1 ms.
            var copy = new PassEstimate { Bytes = 17e6 };
            Assert.That(copy.Ms, Is.EqualTo(1.0).Within(1e-9));
        }

        // WaterRipples' passes: every cell of the grid per pass, its RGBA16F state read and written once per pass.
        [Test]
        public void TheRipplePassesShadeEveryCellOncePerPass()
        {
            var step = Stats(75, 60, 5, 16);      // texture-bound: 5 x 16 = 80 against 60
            var sources = Stats(269, 241, 1, 16);
            var passes = AdrenoEstimate.Ripples(step, sources, 256 * 256, 4, 1).ToList();
            Assert.That(passes.Select(p => p.Pass), Is.EqualTo(new[] { "ripple steps x4", "ripple sources x1" }));
            Assert.That(passes[0].Fragments, Is.EqualTo(4L * 256 * 256));
            Assert.That(passes[0].CyclesPerFragment, Is.EqualTo(80.0));
            Assert.That(passes[0].Bytes, Is.EqualTo(4 * 2.0 * 256 * 256 * AdrenoEstimate.RippleStateBytes));
            Assert.That(passes[1].CyclesPerFragment, Is.EqualTo(241.0));
            Assert.That(AdrenoEstimate.Ripples(step, sources, 256 * 256, 2, 0).Select(p => p.Pass), Is.EqualTo(new[] { "ripple steps x2" }), "no sources: no Sources pass");
        }

        [Test]
        public void ThePassesFollowWhatTheConfigurationRuns()
        {
            var water = Stats(213, 180, 5, 16);
            var caustics = Stats(191, 129, 4, 16);
            var plane = Stats(6, 6, 1, 16);
            // Everything: feed copy, reflection, caustics, depth copy, opaque copy, water.
            var all = AdrenoEstimate.Of(1080, 2400, 0.5f, true, water, 500_000, caustics, 450_000, plane, 400_000, 540, 1200, true, 2);
            Assert.That(all.Select(p => p.Pass), Is.EqualTo(new[] { "camera feed copy", "planar reflection", "caustics", "depth texture copy", "opaque texture copy", "water" }));
            var feed = all.Single(p => p.Pass == "camera feed copy");
            Assert.That(feed.Bytes, Is.EqualTo(1080 * 2400 * 4 + 540 * 1200 * 4));
            Assert.That(all.Single(p => p.Pass == "water").ShadingMs, Is.EqualTo(500_000 * 180.0 / 83.2e9 * 1000.0).Within(1e-9));

            // The base shader: no feed copy (nothing reads it), no reflection, no caustics, no depth.
            var baseline = AdrenoEstimate.Of(1080, 2400, 0.5f, false, Stats(86, 51, 0, 16), 500_000, null, -1, null, 0, 0, 0, false, 2);
            Assert.That(baseline.Select(p => p.Pass), Is.EqualTo(new[] { "opaque texture copy", "water" }));
            // URP's opaque copy: the colour stored, read and reloaded, plus the copy written at 1 / downsampling per axis.
            double Copy(int downsampling) => AdrenoEstimate.Of(1080, 2400, 0.5f, false, Stats(86, 51, 0, 16), 500_000, null, -1, null, 0, 0, 0, false, downsampling)
                .Single(p => p.Pass == "opaque texture copy").Bytes;
            Assert.That(Copy(2), Is.EqualTo(1080 * 2400 * 4 * 3.0 + 540 * 1200 * 4));
            Assert.That(Copy(1), Is.EqualTo(1080 * 2400 * 4 * 4.0), "None: the copy at the camera's size");
            Assert.That(AdrenoEstimate.Of(1080, 2400, 0.5f, false, Stats(86, 51, 0, 16), 500_000, null, -1, null, 0, 0, 0, false, 0).Select(p => p.Pass),
                Is.EqualTo(new[] { "water" }), "no opaque texture, no copy");
            Assert.That(AdrenoEstimate.Total(all), Is.GreaterThan(AdrenoEstimate.Total(baseline)));
        }

        // The estimate costs the depth copy wherever the frame made one: refraction's leak test as well as the depth tier.
        [Test]
        public void TheEstimateCostsTheDepthCopyTheFrameMade()
        {
            AdrenoResult Ir3(string line) => AdrenoResult.FromToolOutput("x", 0, line, "");
            var all = BenchConfiguration.Find("all");
            var result = new BenchResult
            {
                Shaders = new[]
                {
                    new ShaderCost { Configuration = all, Role = ShaderCosts.WaterRole, Adreno = Ir3("file=x gpu=619 instr=254 non_nops=223 tex_total=6 full_regs=6 max_waves=16") },
                    new ShaderCost { Configuration = all, Role = ShaderCosts.BackgroundPlaneRole, Adreno = Ir3("file=x gpu=619 instr=6 non_nops=6 tex_total=1 full_regs=2 max_waves=16") },
                },
            };
            var t = new FrameTiming { Configuration = all, WaterFragments = 500_000, ReflectionWidth = 540, ReflectionHeight = 512, ReflectionPixelsDrawn = 276_480, DepthCopy = true };
            Assert.That(all.Depth, Is.False, "not the depth tier");
            var passes = FrameBench.EstimateOf(result, all, t, 1080, 2400);
            Assert.That(passes.Select(p => p.Pass), Has.Member("depth texture copy"));
            Assert.That(passes.Single(p => p.Pass == "depth texture copy").Bytes, Is.EqualTo(3.0 * 1080 * 2400 * AdrenoEstimate.DepthBytes));
            t.DepthCopy = false;
            Assert.That(FrameBench.EstimateOf(result, all, t, 1080, 2400).Select(p => p.Pass), Has.No.Member("depth texture copy"));
        }

        [Test]
        public void ThePreviewCountsTheFragmentsEachSurfaceShadesAndWhatReadsTheFeed()
        {
            using var renderer = new PreviewRenderer();
            const int w = 64, h = 128;
            FrameResult Frame(string id)
            {
                var s = FrameBench.SettingsOf(BenchConfiguration.Find(id), w, h, 1.0);
                s.Capture = Captures.Coverage;
                return renderer.Render(s);
            }
            var all = Frame("all");
            Assert.That(all.WaterFragments, Is.GreaterThan(0).And.LessThan(w * h));
            Assert.That(all.CausticsFragments, Is.EqualTo(-1), "the water draws the caustics: no plane to count");
            Assert.That(Frame("caustics").CausticsFragments, Is.GreaterThan(0).And.LessThanOrEqualTo(w * h), "Table 1's caustics row: the plane draws");
            Assert.That(all.FeedReaders, Is.EqualTo(CameraFeedReaders.BackgroundPlane));
            Assert.That(all.Timings.Select(t => t.Pass), Has.Some.StartsWith("camera feed copy"));

            var baseline = Frame("base");
            Assert.That(baseline.WaterFragments, Is.EqualTo(all.WaterFragments), "the same quad from the same pose");
            Assert.That(baseline.CausticsFragments, Is.EqualTo(-1), "no caustics plane");
            Assert.That(baseline.FeedReaders, Is.EqualTo(CameraFeedReaders.None));
            Assert.That(baseline.Timings.Select(t => t.Pass), Has.None.StartsWith("camera feed copy"), "nothing reads the feed: no copy");

            Assert.That(Frame("low").FeedReaders, Is.EqualTo(CameraFeedReaders.AnalyticReflection));

            // URP's depth texture: copied for refraction's leak test, not for the base shader.
            Assert.That(all.DepthTextureCopied, Is.True, "refraction's leak test reads _CameraDepthTexture");
            Assert.That(baseline.DepthTextureCopied, Is.False);
            Assert.That(baseline.Timings.Select(t => t.Pass), Has.None.StartsWith("depth texture copy"));

            // Closer, the water covers more of the screen (planted: a count that ignores the pose fails).
            var close = FrameBench.SettingsOf(BenchConfiguration.Base, w, h, 1.0, CameraPath.Named("close"));
            close.Capture = Captures.Coverage;
            Assert.That(renderer.Render(close).WaterFragments, Is.GreaterThan(baseline.WaterFragments));
        }
    }
}

namespace SailingPlus.ARWater.Tools.Tests.Bench
{
    // The governor's section of Documentation~/performance.md: the package's FrameBudgetGovernor on the bench's traces.
    public class GovernorTracesTests
    {
        [Test]
        public void TheTracesGiveTheDecisionsThePackageTestsAssert()
        {
            GovernorTraces.Outcome Of(string name) => GovernorTraces.Run(GovernorTraces.All.Single(t => t.Name == name));
            Assert.That(Of("steady").Changes, Is.Empty);
            Assert.That(Of("capped jitter").Changes, Is.Empty);
            Assert.That(Of("spike").Changes, Is.Empty);
            Assert.That(Of("slow phone").Changes.Select(c => c.Frame), Is.EqualTo(new[] { 29, 59 }));
            Assert.That(Of("recovering").Changes.Select(c => c.Frame), Is.EqualTo(new[] { 29, 59, 214, 365 }));
            var flapping = Of("High just too slow");
            Assert.That(flapping.Changes.Count, Is.EqualTo(21));
            Assert.That(flapping.FramesAt.Sum(), Is.EqualTo(18000));
            Assert.That(GovernorTraces.Section(), Does.Contain("29 (1.0 s): High → Medium"));
        }

        // Next to the paper's rows: a configuration whose estimate holds the leak test's depth copy says how much of it that is.
        [Test]
        public void TheReadingNamesTheDepthCopyThePapersRefractionDoesWithout()
        {
            FrameTiming Timing(string id, params PassEstimate[] passes) => new FrameTiming
            {
                Configuration = BenchConfiguration.Find(id), Frame = FrameStatistics.Of(new[] { 1.0 }), Estimate = passes.ToList(),
            };
            var water = new PassEstimate { Pass = "water", Fragments = 1_000_000, CyclesPerFragment = 83.2 };
            var r = new BenchResult
            {
                Timings = new[]
                {
                    Timing("base", water),
                    Timing("refraction", water, new PassEstimate { Pass = "depth texture copy", Bytes = 17e6 }),
                    Timing("distortion", water),
                },
            };
            string Row(string effect) => PerformanceMarkdown.EstimateSection(r).Split('\n').Single(l => l.StartsWith("| " + effect + " "));
            Assert.That(Row("Refraction"), Does.Contain("1.00 ms of the estimate is URP's depth copy for refraction's leak test"));
            Assert.That(Row("Texture Distortion"), Does.Not.Contain("depth copy"));
        }

        [Test]
        public void WithoutAdrenoStatisticsTheEstimateSaysSo()
        {
            var r = new BenchResult { Timings = new[] { new FrameTiming { Configuration = BenchConfiguration.Base, Frame = FrameStatistics.Of(new[] { 1.0 }) } } };
            Assert.That(PerformanceMarkdown.EstimateSection(r), Does.Contain("No estimate in this run: it needs the Adreno statistics"));
            Assert.That(PerformanceMarkdown.EstimateSection(new BenchResult()), Does.Contain("No estimate in this run: it needs the rendered frames"));
        }
    }
}

namespace SailingPlus.ARWater.Tools.Tests.Bench
{
    public class ReflectionBoundsBenchTests
    {
        // Texels drawn outside the bounds, through the remap: a 4 x 4 texture covering the view's x 0.5..1, y 0..0.5
        // (xy 2, 2, zw -1, 0); bounds x 0.5..0.75, y 0..0.25 hold its bottom left 2 x 2 texels. Planted: rows read
        // top-down (the top texel counted as inside), or the remap applied forwards instead of backwards, fail here.
        [Test]
        public void TexelsDrawnOutsideTheBoundsAreFoundThroughTheRemap()
        {
            var image = new Images.Image(4, 4);
            void Draw(int x, int row) => image.Pixels[(row * 4 + x) * 4 + 3] = 1f;
            Draw(1, 3);   // bottom row (v 0..0.25 of the texture): inside
            Draw(0, 2);   // second row from the bottom: inside
            Draw(1, 0);   // top row: outside
            Draw(2, 3);   // third column (u 0.5..0.75 of the texture = view x 0.75..0.875): outside
            var transform = new UnityEngine.Vector4(2f, 2f, -1f, 0f);
            var full = new UnityEngine.Vector2Int(8, 8);
            Assert.That(FrameBench.CoveredOutside(image, transform, UnityEngine.Rect.MinMaxRect(0.5f, 0f, 0.75f, 0.25f), full), Is.EqualTo(2));
            Assert.That(FrameBench.CoveredOutside(image, transform, UnityEngine.Rect.MinMaxRect(0.5f, 0f, 1f, 0.5f), full), Is.EqualTo(0), "the whole texture's viewport");
            // A bounds a hundredth of a full texel smaller than a texel's edge: that texel reaches outside.
            Assert.That(FrameBench.CoveredOutside(image, transform, UnityEngine.Rect.MinMaxRect(0.5f, 0f, 1f, 0.5f - 0.01f / 8f), full), Is.EqualTo(1));
        }

        [Test]
        public void ThePreviewGivesTheWatersScreenBoundsAtEveryPose()
        {
            using var renderer = new PreviewRenderer();
            var options = new BenchCommand.Options { Width = 64, Height = 128 };
            var poses = FrameBench.ReflectionByPose(renderer, options, 1.0);
            Assert.That(poses.Select(p => p.Pose), Is.EqualTo(CameraPath.All.Select(p => p.Name)));
            foreach (var p in poses)
            {
                Assert.That(p.WaterInView, Is.True, p.Pose);
                Assert.That(p.TextureWidth, Is.EqualTo(32), p.Pose);
                // PlanarReflection drew nothing outside the water's bounds (planted: a texel of padding fails here), it
                // rendered exactly them, at most their texels.
                Assert.That(p.PixelsDrawnOutsideBounds, Is.Zero, p.Pose);
                Assert.That(p.Viewport.xMin, Is.EqualTo(p.WaterViewport.xMin).Within(1e-5f), p.Pose);
                Assert.That(p.Viewport.yMin, Is.EqualTo(p.WaterViewport.yMin).Within(1e-5f), p.Pose);
                Assert.That(p.Viewport.xMax, Is.EqualTo(p.WaterViewport.xMax).Within(1e-5f), p.Pose);
                Assert.That(p.Viewport.yMax, Is.EqualTo(p.WaterViewport.yMax).Within(1e-5f), p.Pose);
                Assert.That(p.PixelsDrawn, Is.GreaterThan(0).And.LessThanOrEqualTo(p.PartPixels), p.Pose);
                Assert.That(p.PartPixels, Is.LessThanOrEqualTo(p.BoundsTexels + 1e-3), p.Pose);
                Assert.That(p.DensityX, Is.LessThanOrEqualTo(1.0 + 1e-5).And.GreaterThan(0.5), p.Pose);
                Assert.That(p.DensityY, Is.LessThanOrEqualTo(1.0 + 1e-5).And.GreaterThan(0.5), p.Pose);
            }
            // From far away the water is a small part of the view, and only that part is rendered.
            var far = poses.Single(p => p.Pose == "far");
            Assert.That(far.BoundsTexels, Is.LessThan(32 * 64 / 2));
            Assert.That(far.PartPixels, Is.LessThan(32 * 64 / 2));
        }
    }
}

namespace SailingPlus.ARWater.Tools.Tests.Bench
{
    public class PerWaterPixelTests
    {
        [Test]
        public void TheWaterAndTheCausticsUnderItAddUp()
        {
            AdrenoResult Line(int instr, int tex) => AdrenoResult.FromToolOutput("x", 0, $"file=x gpu=619 instr={instr} non_nops={instr - 10} tex_total={tex} full_regs=6 max_waves=16", "");
            var all = BenchConfiguration.Find("all");
            var r = new BenchResult
            {
                Configurations = new[] { all },
                Shaders = new[]
                {
                    new ShaderCost { Configuration = all, Role = ShaderCosts.WaterRole, Keywords = new string[0], Spirv = new SailingPlus.ARWater.Tools.Shaders.SpirvStats { TextureSamples = 5 }, Adreno = Line(213, 5) },
                    new ShaderCost { Configuration = all, Role = ShaderCosts.CausticsRole, Keywords = new string[0], Spirv = new SailingPlus.ARWater.Tools.Shaders.SpirvStats { TextureSamples = 4 }, Adreno = Line(191, 4) },
                    // Drawn into the reflection texture, not on the water's pixels: not added.
                    new ShaderCost { Configuration = all, Role = ShaderCosts.BackgroundPlaneRole, Keywords = new string[0], Spirv = new SailingPlus.ARWater.Tools.Shaders.SpirvStats { TextureSamples = 1 }, Adreno = Line(6, 1) },
                },
            };
            Assert.That(PerformanceMarkdown.PerWaterPixelTable(r), Does.Match(@"\| `all` +\| water \+ caustics \| +9 \| +404 \| +384 \| +9 \|"));
        }
    }
}
