using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Bench;
using SailingPlus.ARWater.Tools.Preview;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Tests.Bench
{
    public class PerformanceMarkdownTests
    {
        // A run with made-up numbers: every configuration, shader statistics and frame times.
        static BenchResult Synthetic(bool timings = true, bool adreno = true)
        {
            var r = new BenchResult
            {
                CommandLine = "Tools~/bench --frames 5",
                GeneratedUtc = new DateTime(2025, 1, 2, 3, 4, 0, DateTimeKind.Utc),
                ElapsedSeconds = 123,
                Width = 1080,
                Height = 2400,
                Frames = 5,
                WarmupFrames = 1,
                Machine = new MachineInfo { Cpu = "Test CPU 9000", LogicalCores = 2, Os = "TestOS", Runtime = "10.0", VulkanDevice = "llvmpipe (test)", VulkanDriverPackage = "mesa-vulkan-drivers 1.2.3" },
            };
            var shaders = new List<ShaderCost>();
            int n = 0;
            foreach (var c in BenchConfiguration.All)
                foreach (var (role, shader, pass, keywords) in ShaderCosts.ShadersOf(c))
                {
                    n++;
                    shaders.Add(new ShaderCost
                    {
                        Configuration = c, Role = role, Shader = shader, Pass = pass, Keywords = keywords,
                        Spirv = new SpirvStats { TextureSamples = keywords.Count, Arithmetic = 10 * n },
                        Adreno = adreno ? AdrenoResult.FromToolOutput(shader, 0, $"file=x gpu=619 instr={1000 + n} non_nops={900 + n} tex_total={keywords.Count} full_regs=6 max_waves=16", "") : null,
                    });
                }
            r.Shaders = shaders;
            if (timings)
            {
                var list = new List<FrameTiming>();
                double ms = 10;
                foreach (var c in BenchConfiguration.All)
                {
                    list.Add(new FrameTiming
                    {
                        Configuration = c,
                        Frame = FrameStatistics.Of(new[] { ms, ms, ms + 1, ms, ms + 5 }),
                        Passes = c.ReflectionPass
                            ? new[] { ("planar reflection (mirrored camera)", 1.5), ("main camera (test)", ms - 3.5), ("water (transparent)", 2.0) }
                            : new[] { ("main camera (test)", ms - 2), ("water (transparent)", 2.0) },
                        ReflectionWidth = c.ReflectionPass ? 540 : 0,
                        ReflectionHeight = c.ReflectionPass ? 1200 : 0,
                        ReflectionPixelsDrawn = c.ReflectionPass ? 64800 : 0,
                    });
                    ms += 2.5;
                }
                r.Timings = list;
                r.TimingMethod = "Frame time = the passes a phone runs.";
                r.LeftOutPasses = new[] { ("camera image (simulated phone camera)", 40.24), ("readback", 12.5) };
            }
            else
            {
                r.TimingNote = "no renderer in this test.";
            }
            return r;
        }

        [Test]
        public void QuotesTable1InFullAndTheTextsFullStackFigures()
        {
            string md = PerformanceMarkdown.Write(Synthetic());
            foreach (var (effect, min, max, avg) in new[] { ("Reflection", 24, 30, 27), ("Refraction", 26, 30, 29), ("Caustics", 28, 30, 30), ("Texture Distortion", 27, 30, 29), ("All effects", 24, 30, 26) })
                Assert.That(md, Does.Match($@"\| {Regex.Escape(effect)} +\| +{min} \| +{max} \| +{avg} \|"), effect);
            Assert.That(md, Does.Contain("OPPO A54 5G").And.Contain("Adreno 619").And.Contain("30 fps"));
        }

        [Test]
        public void HasARowForEveryConfigurationInEachTable()
        {
            var r = Synthetic();
            foreach (var c in BenchConfiguration.All)
            {
                Assert.That(PerformanceMarkdown.TimingSection(r), Does.Contain($"| `{c.Id}` "), "timing row of " + c.Id);
                Assert.That(PerformanceMarkdown.ConfigurationTable(r), Does.Contain($"| `{c.Id}` "), "configuration row of " + c.Id);
                Assert.That(Regex.Matches(PerformanceMarkdown.ShaderTable(r), $@"\| `{Regex.Escape(c.Id)}` +\|").Count, Is.EqualTo(ShaderCosts.ShadersOf(c).Count()), "shader rows of " + c.Id);
            }
            string md = PerformanceMarkdown.Write(r);
            Assert.That(md, Does.StartWith(PerformanceMarkdown.GeneratedMarker));
            Assert.That(md, Does.Contain(PerformanceMarkdown.ConfigurationsMarker + " " + string.Join(" ", BenchConfiguration.All.Select(c => c.Id)) + " -->"));
        }

        [Test]
        public void ReportsRatiosToTheBaseOfTheSameRun()
        {
            var r = Synthetic();
            // base median 10 ms; "all" is the sixth configuration: 10 + 5 * 2.5 = 22.5 ms -> 2.25x.
            Assert.That(r.RatioToBase(BenchConfiguration.Find("all")), Is.EqualTo(2.25).Within(1e-12));
            string md = PerformanceMarkdown.Write(r);
            Assert.That(md, Does.Contain("**2.25×** the base shader's frame time"));
            Assert.That(PerformanceMarkdown.TimingSection(r), Does.Match(@"\| `all` +\| +22\.5 \| +26\.7 \| +2\.25× \| +– \| +2\.0 \| +1\.5 \| 540x1200 +\| +64800 \(10\.0 %\) \| main camera 19\.0 +\|"));
            Assert.That(PerformanceMarkdown.TimingSection(r), Does.Match(@"\| `base` +\| +10\.0 \| +14\.2 \| +1\.00× \| +– \| +2\.0 \| +– \| none +\| +– \| main camera 8\.0 +\|"));
            // The Adreno 619 estimate stands next to the lavapipe times, labelled as one.
            r.TimingOf(BenchConfiguration.Find("all")).Estimate = new List<PassEstimate> { new PassEstimate { Pass = "water", Bytes = 17e6 } };
            Assert.That(PerformanceMarkdown.TimingSection(r), Does.Match(@"\| `all` +\| +22\.5 \| +26\.7 \| +2\.25× \| +estimate 1\.0 \|"));
            Assert.That(PerformanceMarkdown.TimingSection(r), Does.Contain("Frame time = the passes a phone runs. Left out (median ms over all configurations): camera image (simulated phone camera) 40.2, readback 12.5."));
            Assert.That(PerformanceMarkdown.ComparisonTable(r), Does.Match(@"\| Reflection +\| +27 \| +1\.11× \| `reflection` +\| +17\.5 \| +1\.75×"));
        }

        [Test]
        public void SaysPlainlyWhatTheNumbersAreNot()
        {
            string md = PerformanceMarkdown.Write(Synthetic());
            Assert.That(md, Does.Contain("lavapipe times are a CPU proxy, not phone times"));
            Assert.That(md, Does.Contain("not Qualcomm's driver"));
            Assert.That(md, Does.Contain("compare variants"));
            Assert.That(md, Does.Contain("Test CPU 9000").And.Contain("mesa-vulkan-drivers 1.2.3").And.Contain("llvmpipe (test)"));
        }

        [Test]
        public void ExplainsDistortionWithTheLiteralRowAndTheInContextPair()
        {
            var r = Synthetic();
            string section = PerformanceMarkdown.DistortionSection(r);
            Assert.That(section, Does.Contain("literal: base → `distortion`").And.Contain("in context: `refr-refl` → `refr-refl-dist`"));
            // refr-refl is the eighth configuration (27.5 ms), refr-refl-dist the ninth (30 ms).
            Assert.That(section, Does.Contain("27.5 → 30.0").And.Contain("1.09×"));
        }

        [Test]
        public void TheLiteralDistortionRowGivesTheNoiseFloorWhenItCompilesToTheBaseShader()
        {
            var r = Synthetic();
            // Synthetic: base 10 ms, distortion 12.5 ms -> 25 %; their water variants differ in keyword count, so make them equal.
            var bw = r.ShaderOf(BenchConfiguration.Base, ShaderCosts.WaterRole);
            var dw = r.ShaderOf(BenchConfiguration.Find("distortion"), ShaderCosts.WaterRole);
            Assert.That(PerformanceMarkdown.TimingSection(r), Does.Not.Contain("this run's noise"), "different code: no noise floor");
            dw.Spirv = bw.Spirv;
            Assert.That(PerformanceMarkdown.TimingSection(r), Does.Contain("(25 %) is this run's noise"));
        }

        [Test]
        public void WithoutTimingsOrAdrenoItSaysWhyInsteadOfNumbers()
        {
            var r = Synthetic(timings: false, adreno: false);
            r.AdrenoNote = "Adreno statistics skipped: no ir3_compiler (test).";
            string md = PerformanceMarkdown.Write(r);
            Assert.That(md, Does.Contain("No frame times in this run: no renderer in this test."));
            Assert.That(md, Does.Contain("Adreno statistics skipped: no ir3_compiler (test)."));
            Assert.That(md, Does.Contain("No frame times in this run, so no ratio"));
            Assert.That(PerformanceMarkdown.ShaderTable(r), Does.Not.Contain("1001"), "no Adreno figures");
        }

        [Test]
        public void AFailedAdrenoCompileIsListedUnderTheShaderTable()
        {
            var r = Synthetic();
            var s = r.Shaders[0];
            s.Adreno = AdrenoResult.FromToolOutput("Water [x]", 1, "", "boom");
            string table = PerformanceMarkdown.ShaderTable(r);
            Assert.That(table, Does.Contain("ir3_compiler failed for Water [x] (exit 1): boom"));
        }

        [Test]
        public void MarkdownTableEscapesPipesPadsCellsAndAlignsNumbersRight()
        {
            var t = new MarkdownTable("name", "ms>").Add("a|b", "1.5").Add("long name", "12.25");
            string[] lines = t.ToString().TrimEnd('\n').Split('\n');
            Assert.That(lines[0], Is.EqualTo("| name      |    ms |"));
            Assert.That(lines[1], Is.EqualTo("| --------- | ----: |"));
            Assert.That(lines[2], Is.EqualTo("| a\\|b      |   1.5 |"));
            Assert.That(lines[3], Is.EqualTo("| long name | 12.25 |"));
            Assert.Throws<ArgumentException>(() => t.Add("one cell"));
        }

        [Test]
        public void ParsesTheCommandLine()
        {
            var o = BenchCommand.Parse(new[] { "--frames", "12", "--warmup", "0", "--size", "540x1200", "--only", "reflection,all", "--no-write" });
            Assert.That((o.Frames, o.Warmup, o.Width, o.Height, o.Write), Is.EqualTo((12, 0, 540, 1200, false)));
            Assert.That(o.Only, Is.EqualTo(new[] { "reflection", "all" }));
            Assert.That(BenchCommand.Parse(new[] { "--help" }), Is.Null);
            Assert.Throws<ArgumentException>(() => BenchCommand.Parse(new[] { "--frames", "0" }));
            Assert.Throws<ArgumentException>(() => BenchCommand.Parse(new[] { "--size", "1080" }));
            Assert.Throws<ArgumentException>(() => BenchCommand.Parse(new[] { "--size", "tablet" }));
            Assert.Throws<ArgumentException>(() => BenchCommand.Parse(new[] { "--size", "2x2" }));
        }

        // The bench's --size names mean what the preview's do, so a bench frame can be the preview's.
        [TestCase("small", 270, 600)]
        [TestCase("phone", 1080, 2400)]
        [TestCase("540x1200", 540, 1200)]
        public void SizeNamesAreThePreviews(string size, int width, int height)
        {
            var o = BenchCommand.Parse(new[] { "--size", size });
            Assert.That((o.Width, o.Height), Is.EqualTo((width, height)));
            Assert.That(PreviewCommand.ParseSize(size), Is.EqualTo((width, height)));
        }

        [Test]
        public void DefaultSizeIsThePhone()
        {
            var o = BenchCommand.Parse(Array.Empty<string>());
            Assert.That((o.Width, o.Height), Is.EqualTo(PreviewCommand.ParseSize("phone")));
            Assert.Throws<ArgumentException>(() => BenchCommand.Parse(new[] { "--only", "bloom" }));
            Assert.Throws<ArgumentException>(() => BenchCommand.Parse(new[] { "--frames" }));
            Assert.Throws<ArgumentException>(() => BenchCommand.Parse(new[] { "--fast" }));
        }
    }

    // Documentation~/performance.md is the command's output, checked in: it carries the generated-by line, the
    // configuration set of the code, and the paper table the current writer produces.
    public class CommittedPerformanceDocTests
    {
        static string Doc()
        {
            string path = Path.Combine(RepoPaths.Root, PerformanceMarkdown.RelativePath);
            Assert.That(File.Exists(path), Is.True, $"{PerformanceMarkdown.RelativePath} is missing: run Tools~/bench");
            return File.ReadAllText(path);
        }

        [Test]
        public void WasWrittenByTheBenchCommand()
        {
            string doc = Doc();
            Assert.That(doc, Does.StartWith(PerformanceMarkdown.GeneratedMarker + "\n"));
            Assert.That(doc, Does.Match(@"Generated by `Tools~/bench[^`]*` on \d{4}-\d\d-\d\d \d\d:\d\d UTC"));
        }

        [Test]
        public void ItsConfigurationsAreTheCodes()
        {
            var m = Regex.Match(Doc(), Regex.Escape(PerformanceMarkdown.ConfigurationsMarker) + " (.*?) -->");
            Assert.That(m.Success, Is.True, "no configuration marker: regenerate with Tools~/bench");
            Assert.That(m.Groups[1].Value.Split(' '), Is.EqualTo(BenchConfiguration.All.Select(c => c.Id)), "regenerate with Tools~/bench");
            foreach (var c in BenchConfiguration.All)
                Assert.That(Doc(), Does.Contain($"| `{c.Id}` "), c.Id);
        }

        [Test]
        public void ItsPaperTableIsTheCurrentWritersAndItsShaderVariantsTheCurrentKeywords()
        {
            string doc = Doc();
            Assert.That(doc, Does.Contain(PerformanceMarkdown.PaperTable()), "regenerate with Tools~/bench");
            var configurationTable = PerformanceMarkdown.ConfigurationTable(new BenchResult());
            Assert.That(doc, Does.Contain(configurationTable), "configuration keywords changed: regenerate with Tools~/bench");
        }

        // The downsampling section: both rows from the run, the look, the verdict from the numbers, the sample's setting.
        [Test]
        public void TheOpaqueDownsamplingSectionComparesBothCopiesAndSaysWhichTradeWins()
        {
            FrameTiming Timing(string id, double frame, double copy) => new FrameTiming
            {
                Configuration = BenchConfiguration.Find(id),
                Frame = FrameStatistics.Of(new[] { frame, frame, frame }),
                Passes = new[] { ("opaque texture copy", copy), ("water", 50.0) },
            };
            var r = new BenchResult { Timings = new[] { Timing("all", 140, 10), Timing(BenchConfiguration.OpaqueFullId, 170, 30) } };
            r.OpaqueFullAgainstDownsampled = new FrameDifference { Mean = 0.2, ShareOverTwo = 0.005, OverSixteen = 600 };
            string section = PerformanceMarkdown.OpaqueDownsamplingSection(r);
            StringAssert.Contains("| 2x Bilinear    | `all`", section);
            StringAssert.Contains("| None           | `all-opaque-full` | 170.0", section);
            StringAssert.Contains("a mean of 0.20/255, 0.50 % of its pixels by more than 2/255 and 600 pixels", section);
            StringAssert.Contains("2x Bilinear is the better trade", section);
            StringAssert.Contains("uses 2x Bilinear.", section, "the sample's URP asset: m_OpaqueDownsampling 1");
            // A full-size copy that costs nothing more leaves the trade open; without `all-opaque-full` there is no section.
            r.Timings = new[] { Timing("all", 140, 10), Timing(BenchConfiguration.OpaqueFullId, 139, 10) };
            StringAssert.Contains("the trade is open", PerformanceMarkdown.OpaqueDownsamplingSection(r));
            r.OpaqueFullAgainstDownsampled = new FrameDifference { Mean = 3.0 };
            r.Timings = new[] { Timing("all", 140, 10), Timing(BenchConfiguration.OpaqueFullId, 170, 30) };
            StringAssert.Contains("the trade is open", PerformanceMarkdown.OpaqueDownsamplingSection(r), "a look change over a byte");
            r.Timings = new[] { Timing("all", 140, 10) };
            Assert.That(PerformanceMarkdown.OpaqueDownsamplingSection(r), Is.Null);
        }

        [Test]
        public void AFrameDifferenceIsEachPixelsLargestChannelDifference()
        {
            var a = new SailingPlus.ARWater.Tools.Images.Image(2, 2);
            var b = new SailingPlus.ARWater.Tools.Images.Image(2, 2);
            b.SetPixel(0, 0, 20f / 255f, 0f, 0f, 1f);   // 20/255 in red
            b.SetPixel(1, 0, 0f, 3f / 255f, 1f / 255f, 1f); // 3/255 in green
            var d = FrameDifference.Of(a, b);
            Assert.That(d.Mean, Is.EqualTo((20.0 + 3.0) / 4).Within(1e-4));
            Assert.That(d.ShareOverTwo, Is.EqualTo(0.5));
            Assert.That(d.OverSixteen, Is.EqualTo(1));
            Assert.Throws<ArgumentException>(() => FrameDifference.Of(a, new SailingPlus.ARWater.Tools.Images.Image(2, 3)));
        }
    }
}
