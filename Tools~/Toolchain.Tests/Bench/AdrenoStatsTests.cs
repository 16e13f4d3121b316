using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Bench;

namespace SailingPlus.ARWater.Tools.Tests.Bench
{
    public class AdrenoStatsTests
    {
        // A line as stats.sh prints it for the all-effects water (Mesa 22.3.6, --gpu 619).
        const string Sample = "file=fragment.gles.frag gpu=619 instr=192 nops=41 non_nops=151 mov=2 cov=12 dwords=352 full_regs=6 half_regs=0 " +
                              "max_waves=16 threadsize=128 constlen=16 last_baryf=69 cat0=42 cat1=14 cat2=78 cat3=50 cat4=4 cat5=4 cat6=0 cat7=0 " +
                              "tex_sample=4 tex_prefetch=1 tex_total=5 deriv=0 sstall=27 ss=5 systall=76 sy=4 loops=0 preamble_instr=11";

        string _temp;

        [SetUp]
        public void CreateTemp()
        {
            _temp = Path.Combine(Path.GetTempPath(), "arwater-adreno-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(_temp);
        }

        [TearDown]
        public void DeleteTemp() => Directory.Delete(_temp, true);

        [Test]
        public void ParsesEveryKeyOfAStatsLine()
        {
            var s = AdrenoStats.Parse(Sample);
            Assert.That(s.Gpu, Is.EqualTo("619"));
            Assert.That(s["instr"], Is.EqualTo(192));
            Assert.That(s["non_nops"], Is.EqualTo(151));
            Assert.That(s["tex_total"], Is.EqualTo(5));
            Assert.That(s["full_regs"], Is.EqualTo(6));
            Assert.That(s["max_waves"], Is.EqualTo(16));
            Assert.That(s["preamble_instr"], Is.EqualTo(11));
            Assert.That(s.Values.ContainsKey("file"), Is.False, "the file name is not a statistic");
            Assert.That(s["no_such_key"], Is.Null);
            foreach (string key in AdrenoStats.ReportedKeys) Assert.That(s[key], Is.Not.Null, key);
        }

        [Test]
        public void NaValuesAreAbsentNotZero()
        {
            var s = AdrenoStats.Parse("file=a.frag gpu=619 instr=5 nops=NA max_waves=NA tex_total=0");
            Assert.That(s["nops"], Is.Null);
            Assert.That(s["max_waves"], Is.Null);
            Assert.That(s["tex_total"], Is.EqualTo(0));
        }

        [TestCase("")]
        [TestCase("ir3_compiler failed for a.frag:")]
        [TestCase("file=a.frag instr=5")]
        [TestCase("file=a.frag gpu=619 nops=3")]
        [TestCase("file=a.frag gpu=619 instr=many")]
        public void RejectsWhatIsNotAStatsLine(string line)
        {
            Assert.Throws<FormatException>(() => AdrenoStats.Parse(line));
        }

        [Test]
        public void AFailedCompileGivesItsMessageNotStatistics()
        {
            var r = AdrenoResult.FromToolOutput("Water [_REFRACTION]", 1, "", "ir3_compiler failed for x.frag:\n0:12(3): error: `foo' undeclared");
            Assert.That(r.Stats, Is.Null);
            Assert.That(r.Error, Does.Contain("ir3_compiler failed for Water [_REFRACTION]").And.Contain("exit 1").And.Contain("undeclared"));
        }

        [Test]
        public void ExitZeroWithoutAStatsLineIsAFailureToo()
        {
            var r = AdrenoResult.FromToolOutput("Water", 0, "; some disassembly\n", "");
            Assert.That(r.Stats, Is.Null);
            Assert.That(r.Error, Does.Contain("ir3_compiler failed for Water").And.Contain("some disassembly"));
            var garbled = AdrenoResult.FromToolOutput("Water", 0, "file=x gpu=619 instr=?\n", "");
            Assert.That(garbled.Stats, Is.Null);
            Assert.That(garbled.Error, Does.Contain("unreadable"));
        }

        [Test]
        public void TheStatsLineIsFoundAmongOtherOutput()
        {
            var r = AdrenoResult.FromToolOutput("Water", 0, "warning: something\n" + Sample + "\n", "");
            Assert.That(r.Error, Is.Null);
            Assert.That(r.Stats["instr"], Is.EqualTo(192));
        }

        [Test]
        public void NoCompilerSkipsWithAMessageSayingHowToBuildIt()
        {
            var env = Env(("HOME", _temp));
            var compiler = AdrenoCompiler.Locate(out string message, env, _temp);
            Assert.That(compiler, Is.Null);
            Assert.That(message, Does.Contain("skipped").And.Contain("--build-adreno").And.Contain("build.sh").And.Contain("deb-src"));
            Assert.That(message, Does.Contain(Path.Combine(_temp, ".cache", "adreno-shader-stats", "bin", "ir3_compiler")), "it says where it looked");
        }

        [Test]
        public void CompilerCandidatesComeInTheDocumentedOrder()
        {
            var env = Env(("IR3_COMPILER", "/x/ir3"), ("ADRENO_STATS_DIR", "/y"), ("HOME", "/home/z"));
            Assert.That(AdrenoCompiler.CompilerCandidates(env), Is.EqualTo(new[]
            {
                "/x/ir3", Path.Combine("/y", "bin", "ir3_compiler"), Path.Combine("/home/z", ".cache", "adreno-shader-stats", "bin", "ir3_compiler"),
            }));
        }

        [Test]
        public void ACompilerWithoutStatsShSkipsNamingWhatIsMissing()
        {
            string fake = Path.Combine(_temp, "ir3_compiler");
            File.WriteAllText(fake, "");
            var compiler = AdrenoCompiler.Locate(out string message, Env(("IR3_COMPILER", fake), ("HOME", _temp)), _temp);
            Assert.That(compiler, Is.Null);
            Assert.That(message, Does.Contain("stats.sh").And.Contain(fake));
        }

        // The process plumbing end to end, with a stand-in stats.sh: its line is parsed, its failure reported.
        [Test]
        public void RunsStatsShWithTheCompilerAndGpuAndReadsItsLineAndDisassembly()
        {
            string fake = Path.Combine(_temp, "ir3_compiler");
            File.WriteAllText(fake, "");
            File.WriteAllText(Path.Combine(_temp, "stats.sh"),
                "#!/usr/bin/env bash\n" +
                "[ \"$1 $2 $3 $4 $5\" = \"--disasm --gpu 619 --bin " + fake + "\" ] || { echo \"bad args: $*\" >&2; exit 2; }\n" +
                // The file name, not the path: the random temp folder's hex may contain "bad".
                "case \"$(basename \"$6\")\" in bad*) echo \"ir3_compiler failed for $6:\" >&2; echo \"error: nope\" >&2; exit 1;; esac\n" +
                "printf 'mul.f hr1.x, hr2.x, hr3.x\\nadd.f r1.x, r1.x, r2.x\\n' >&2\n" +
                "echo \"file=$(basename \"$6\") gpu=$3 instr=42 non_nops=40 tex_total=3 full_regs=4 max_waves=16\"\n");
            var compiler = AdrenoCompiler.Locate(out string message, Env(("IR3_COMPILER", fake), ("HOME", _temp)), _temp);
            Assert.That(message, Is.Null);
            string good = Path.Combine(_temp, "good.frag"), bad = Path.Combine(_temp, "bad.frag");
            File.WriteAllText(good, "#version 300 es\n");
            File.WriteAllText(bad, "#version 300 es\n");

            var ok = compiler.Run(good, "Water [x]");
            Assert.That(ok.Error, Is.Null);
            Assert.That(ok.Stats["instr"], Is.EqualTo(42));
            Assert.That(ok.Stats["tex_total"], Is.EqualTo(3));
            Assert.That(ok.Stats.Gpu, Is.EqualTo("619"));
            Assert.That(ok.Stats["alu"], Is.EqualTo(2), "the disassembly on stderr");
            Assert.That(ok.Stats["alu_half"], Is.EqualTo(1));

            var failed = compiler.Run(bad, "Water [y]");
            Assert.That(failed.Stats, Is.Null);
            Assert.That(failed.Error, Does.Contain("Water [y]").And.Contain("error: nope"));

            var missing = compiler.Run(Path.Combine(_temp, "none.frag"));
            Assert.That(missing.Error, Does.Contain("no such GLES file"));
        }

        // With the real compiler built (Tools~/bench --build-adreno), ir3 and the SPIR-V agree on texture fetches
        // for every shader the bench measures.
        [Test]
        public void WithTheRealCompilerIr3CountsTheSameTextureFetchesAsTheSpirv()
        {
            var compiler = AdrenoCompiler.Locate(out string message);
            if (compiler == null) Assert.Ignore(message);
            var costs = ShaderCosts.Measure(BenchConfiguration.All, compiler);
            foreach (var s in costs)
            {
                Assert.That(s.Adreno.Error, Is.Null, $"{s.Configuration.Id} {s.Role}");
                Assert.That(s.Adreno.Stats["tex_total"], Is.EqualTo(s.Spirv.TextureSamples), $"{s.Configuration.Id} {s.Role} [{s.VariantLabel}]");
                Assert.That(s.Adreno.Stats["instr"], Is.GreaterThan(0));
            }
        }

        // ir3's disassembly as stats.sh --disasm prints it (Mesa 22.3.6), trimmed: a preamble with its own math, then the
        // main program with flags, half and full destinations, varyings, conversions, a texture sample and SFU ops.
        const string Disassembly = @"; FRAG: NIR compiler
Native code for unnamed FRAG shader GLSL0 with sha1 275203a7:
shps #l43
getone #l43
max.f r2.x, c10.w, (1.0)
max.f hr4.z, hc25.x, h(0.0)
(sy)(ss)shpe
(jp)bary.f r5.w, 16, r0.x
bary.f hr3.z, 0, r0.x
mad.f32 r5.y, c1.x, r4.y, r4.z
(ss)add.f r2.x, r2.x, c31.x
(rpt2)mul.f hr1.x, (r)hr2.x, hc3.y
mad.f16 hr0.y, hr1.y, hr2.y, hr3.y
cov.f32f16 hr5.x, r1.x
(sy)rsq hr6.x, hr6.x
rcp r1.z, r1.z
sam.v.base0 (f16)(xyzw)hr8.x, hr1.y, s#0, t#0
(nop3) max.f (ul)hr9.z, hc25.y, h(0.0)
end
";

        [Test]
        public void TheHalfShareCountsTheMainProgramsAluInstructionsWritingHalfRegisters()
        {
            var (alu, half) = Ir3Disassembly.CountAlu(Disassembly);
            // mad, add, mul, mad.f16, rsq, rcp, max: not the preamble's two max, the varyings, the cov or the sample.
            Assert.That(alu, Is.EqualTo(7));
            Assert.That(half, Is.EqualTo(4), "mul hr1, mad.f16 hr0, rsq hr6, max (ul)hr9");
            var stats = AdrenoStats.Parse("file=a.frag gpu=619 instr=20 non_nops=18", Disassembly);
            Assert.That(stats["alu"], Is.EqualTo(7));
            Assert.That(stats["alu_half"], Is.EqualTo(4));
            Assert.That(PerformanceMarkdown.HalfShare(stats), Is.EqualTo("57 % of 7"));
            Assert.That(PerformanceMarkdown.HalfShare(AdrenoStats.Parse("file=a.frag gpu=619 instr=20")), Is.EqualTo("–"), "no disassembly");
            Assert.That(Ir3Disassembly.CountAlu(null), Is.EqualTo((0, 0)));
        }

        static Func<string, string> Env(params (string key, string value)[] vars)
        {
            var d = vars.ToDictionary(v => v.key, v => v.value);
            return k => d.TryGetValue(k, out string v) ? v : null;
        }
    }
}
