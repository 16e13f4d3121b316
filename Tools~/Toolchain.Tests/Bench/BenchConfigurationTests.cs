using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Bench;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Tests.Bench
{
    public class BenchConfigurationTests
    {
        // What each configuration must draw: water keywords, caustics keywords (null = plane not drawn), reflection pass.
        static readonly Dictionary<string, (string[] water, string[] caustics, bool pass)> s_Expected = new Dictionary<string, (string[], string[], bool)>
        {
            ["base"] = (new[] { "_REFLECTION_OFF" }, null, false),
            ["distortion"] = (new[] { "_DISTORTION", "_REFLECTION_OFF" }, null, false),
            ["refraction"] = (new[] { "_REFRACTION", "_REFLECTION_OFF", "_REFRACTION_DEPTH" }, null, false),
            ["reflection"] = (new[] { "_REFLECTION_PLANAR" }, null, true),
            // Table 1's caustics row: the paper's plane (sun-map mode); with refraction the water draws its own caustics.
            ["caustics"] = (new[] { "_REFLECTION_OFF" }, new[] { "_CAUSTICS", "_CAUSTICSMODE_SUNMAP" }, false),
            ["all"] = (new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_PLANAR", "_CAUSTICS", "_REFRACTION_DEPTH" }, null, true),
            ["low"] = (new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_ANALYTIC", "_REFRACTION_DEPTH" }, null, false),
            ["refr-refl"] = (new[] { "_REFRACTION", "_REFLECTION_PLANAR", "_REFRACTION_DEPTH" }, null, true),
            ["refr-refl-dist"] = (new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_PLANAR", "_REFRACTION_DEPTH" }, null, true),
            ["depth"] = (new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_PLANAR", "_CAUSTICS", "_REFRACTION_DEPTH", "_DEPTH" }, null, true),
            ["ripples"] = (new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_PLANAR", "_CAUSTICS", "_REFRACTION_DEPTH", "_RIPPLES" }, null, true),
            // The full stack with URP's opaque texture at the camera's size: the same shaders.
            ["all-opaque-full"] = (new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_PLANAR", "_CAUSTICS", "_REFRACTION_DEPTH" }, null, true),
        };

        [Test]
        public void TheConfigurationsAreThePaperRowsTheFullStackTheLowTierTheDistortionPairAndTheDepthTier()
        {
            Assert.That(BenchConfiguration.All.Select(c => c.Id), Is.EquivalentTo(s_Expected.Keys));
            Assert.That(BenchConfiguration.All.Select(c => c.Id).Distinct().Count(), Is.EqualTo(BenchConfiguration.All.Count), "ids are unique");
            Assert.That(BenchConfiguration.All[0].Id, Is.EqualTo(BenchConfiguration.BaseId), "the base shader comes first: every ratio is to it");
            var paperRows = BenchConfiguration.All.Where(c => c.PaperRow != null).Select(c => c.PaperRow);
            Assert.That(paperRows, Is.SupersetOf(PaperTable1.Table.Select(r => r.Effect)), "every row of Table 1 has its configuration");
            foreach (var row in PaperTable1.Table.Append(PaperTable1.AllEffects).Append(PaperTable1.Before))
                Assert.That(BenchConfiguration.Find(row.ConfigurationId), Is.Not.Null);
        }

        [TestCaseSource(nameof(Ids))]
        public void EachConfigurationSelectsTheKeywordsItNames(string id)
        {
            var c = BenchConfiguration.Find(id);
            var (water, caustics, pass) = s_Expected[id];
            Assert.That(c.WaterKeywords, Is.EquivalentTo(water), "water keywords");
            if (caustics == null) Assert.That(c.CausticsKeywords, Is.Null, "the caustics plane is not drawn");
            else Assert.That(c.CausticsKeywords, Is.EquivalentTo(caustics), "caustics keywords");
            Assert.That(c.ReflectionPass, Is.EqualTo(pass), "reflection pass (second camera)");
        }

        // The compile API resolves the keywords to exactly that variant: no directive falls back to another option.
        [TestCaseSource(nameof(Ids))]
        public void TheCompileApiSelectsExactlyThatVariant(string id)
        {
            var c = BenchConfiguration.Find(id);
            foreach (var (role, shader, pass, keywords) in ShaderCosts.ShadersOf(c))
            {
                var variant = ShaderVariant.Select(ShaderCompiler.FindPass(ShaderCompiler.Load(shader), pass), keywords);
                Assert.That(variant.Keywords, Is.EquivalentTo(keywords), $"{id}, {role}");
                Assert.That(variant.Keywords, Has.None.EqualTo("_REFRACTION_FEED"), "URP's opaque texture is on");
            }
        }

        [Test]
        public void ThePaperRowsTurnOnOnlyTheirOwnEffect()
        {
            var b = BenchConfiguration.Base;
            Assert.That(b.Distortion || b.Refraction || b.Caustics || b.Reflection != ReflectionMode.Off, Is.False, "base: nothing on");
            void Only(string id, bool distortion, bool refraction, ReflectionMode reflection, bool caustics)
            {
                var c = BenchConfiguration.Find(id);
                Assert.That((c.Distortion, c.Refraction, c.Reflection, c.Caustics), Is.EqualTo((distortion, refraction, reflection, caustics)), id);
            }
            Only("distortion", true, false, ReflectionMode.Off, false);
            Only("refraction", false, true, ReflectionMode.Off, false);
            Only("reflection", false, false, ReflectionMode.Planar, false);
            Only("caustics", false, false, ReflectionMode.Off, true);
            Only("all", true, true, ReflectionMode.Planar, true);
            // WaterQuality.Low: planar becomes analytic and caustics go off; nothing else changes.
            Only("low", true, true, ReflectionMode.Analytic, false);
        }

        [Test]
        public void TheDistortionPairDiffersOnlyInDistortion()
        {
            var off = BenchConfiguration.Find("refr-refl");
            var on = BenchConfiguration.Find("refr-refl-dist");
            Assert.That(off.Supplementary && on.Supplementary, Is.True);
            Assert.That(on.WaterKeywords.Except(off.WaterKeywords), Is.EqualTo(new[] { "_DISTORTION" }));
            Assert.That(off.WaterKeywords.Except(on.WaterKeywords), Is.Empty);
            Assert.That((off.ReflectionPass, off.CausticsKeywords), Is.EqualTo((on.ReflectionPass, on.CausticsKeywords)));
        }

        // The depth tier is the full stack on a phone with depth: _DEPTH on the water and nothing else changed.
        [Test]
        public void TheDepthConfigurationIsTheFullStackWithTheDepthTier()
        {
            var all = BenchConfiguration.Find("all");
            var depth = BenchConfiguration.Find("depth");
            Assert.That(depth.Depth, Is.True);
            Assert.That(BenchConfiguration.All.Where(c => c.Depth).Select(c => c.Id), Is.EqualTo(new[] { "depth" }), "the only one");
            Assert.That(depth.WaterKeywords.Except(all.WaterKeywords), Is.EqualTo(new[] { "_DEPTH" }));
            Assert.That(all.WaterKeywords.Except(depth.WaterKeywords), Is.Empty);
            Assert.That((depth.ReflectionPass, depth.CausticsKeywords), Is.EqualTo((all.ReflectionPass, all.CausticsKeywords)));
            Assert.That(depth.EffectsText, Is.EqualTo(all.EffectsText + " + depth tier"));
            Assert.That(depth.PaperRow, Is.Null, "not in the paper");
            Assert.That(PerformanceMarkdown.ConfigurationTable(new BenchResult()), Does.Contain("(added: the depth tier)"));
        }

        // The ripples are the full stack with WaterRipples: _RIPPLES on the water, and its two simulation passes drawn.
        [Test]
        public void TheRipplesConfigurationIsTheFullStackWithTheSimulationAndTheWatersOneMoreSample()
        {
            var all = BenchConfiguration.Find("all");
            var ripples = BenchConfiguration.Find("ripples");
            Assert.That(BenchConfiguration.All.Where(c => c.Ripples).Select(c => c.Id), Is.EqualTo(new[] { "ripples" }), "the only one");
            Assert.That(ripples.WaterKeywords.Except(all.WaterKeywords), Is.EqualTo(new[] { "_RIPPLES" }));
            Assert.That(all.WaterKeywords.Except(ripples.WaterKeywords), Is.Empty);
            Assert.That(ripples.EffectsText, Is.EqualTo(all.EffectsText + " + ripples"));
            var roles = ShaderCosts.ShadersOf(ripples).Select(s => (s.role, s.shader, s.pass)).ToList();
            Assert.That(roles, Does.Contain((ShaderCosts.RippleStepRole, "WaterRipples", "ARWaterRippleStep")));
            Assert.That(roles, Does.Contain((ShaderCosts.RippleSourcesRole, "WaterRipples", "ARWaterRippleSources")));
            Assert.That(ShaderCosts.ShadersOf(all).Any(s => s.shader == "WaterRipples"), Is.False);
            var costs = ShaderCosts.Measure(new[] { ripples }, null);
            Assert.That(costs.Single(s => s.Role == ShaderCosts.WaterRole).Spirv.TextureSamples, Is.EqualTo(7), "the full stack's 6 and the ripples' state");
            Assert.That(costs.Single(s => s.Role == ShaderCosts.RippleStepRole).Spirv.TextureSamples, Is.EqualTo(5), "the cell and its 4 neighbours");
            Assert.That(FrameBench.SettingsOf(ripples, 64, 128, 0.5).Ripples, Is.Not.Null);
            Assert.That(FrameBench.SettingsOf(all, 64, 128, 0.5).Ripples, Is.Null);
        }

        [Test]
        public void ShadersOfNamesTheCausticsPlaneOnlyWithCausticsAndTheBackgroundPlaneOnlyWithTheReflectionPass()
        {
            foreach (var c in BenchConfiguration.All)
            {
                var roles = ShaderCosts.ShadersOf(c).Select(s => s.role).ToList();
                Assert.That(roles[0], Is.EqualTo(ShaderCosts.WaterRole), c.Id);
                Assert.That(roles.Contains(ShaderCosts.CausticsRole), Is.EqualTo(c.CausticsOnPlane), c.Id);
                Assert.That(roles.Contains(ShaderCosts.BackgroundPlaneRole), Is.EqualTo(c.ReflectionPass), c.Id);
            }
        }

        // The compiled statistics behave as DESIGN.md says for the configurations the bench names.
        [Test]
        public void TheBaseShaderSamplesNothingAndTheFullStackHitsTheSampleBudget()
        {
            var costs = ShaderCosts.Measure(new[] { BenchConfiguration.Base, BenchConfiguration.Find("all"), BenchConfiguration.Find("distortion"), BenchConfiguration.Find("depth") }, null);
            int Samples(string id, string role) => costs.Single(s => s.Configuration.Id == id && s.Role == role).Spirv.TextureSamples;
            Assert.That(Samples("base", ShaderCosts.WaterRole), Is.EqualTo(0));
            Assert.That(Samples("all", ShaderCosts.WaterRole), Is.EqualTo(6), "flow 1, normal 2 (the caustics in B), refraction 1, its leak test's depth 1, reflection 1");
            Assert.That(costs.Any(s => s.Configuration.Id == "all" && s.Role == ShaderCosts.CausticsRole), Is.False, "no caustics plane: the water draws them");
            Assert.That(Samples("distortion", ShaderCosts.WaterRole), Is.EqualTo(3), "flow 1, normal 2: the glint reads the normals in every variant");
            Assert.That(Samples("depth", ShaderCosts.WaterRole), Is.EqualTo(8), "and URP's depth texture and the real world's depth image at the fragment: the depth tier's budget");
            Assert.That(costs.All(s => s.Adreno == null), "no Adreno compiler given, no Adreno statistics");
        }

        static IEnumerable<string> Ids() => s_Expected.Keys;
    }
}
