using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Tests.Shaders
{
    public class ShaderCompileTests
    {
        const string Water = "Sailing+/AR Water/Water";
        const string Caustics = "Sailing+/AR Water/Caustics";
        const string Background = "Sailing+/AR Water/Background Plane";
        const string Ripples = "Hidden/Sailing+/AR Water/Ripples";

        [Test]
        public void EveryVariantOfEveryPassCompilesForVulkanAndGles3()
        {
            var run = CompiledShaders.Run;
            Assert.That(run.Errors, Is.Empty, string.Join("\n\n", run.Errors.Select(e => e.Message)));
            int expected = ShaderCompiler.LoadPackageShaders().SelectMany(s => s.AllPasses()).Sum(p => ShaderVariant.All(p).Count);
            Assert.That(run.Variants.Count, Is.EqualTo(expected));
            foreach (var v in run.Variants)
            {
                foreach (var stage in new[] { v.Vertex, v.Fragment })
                {
                    Assert.That(stage.OptimizedSpirv.Length, Is.GreaterThan(20), $"{v} {stage.Stage}");
                    Assert.That(File.Exists(stage.SpirvPath) && File.Exists(stage.OptimizedSpirvPath) && File.Exists(stage.ReflectionPath), $"{v} {stage.Stage}");
                    Assert.That(stage.Gles, Does.StartWith("#version 300 es"), $"{v} {stage.Stage}");
                    Assert.That(File.Exists(stage.GlesPath), $"{v} {stage.Stage}");
                }
            }
        }

        [Test]
        public void VariantsAreTheCrossProductOfTheKeywordLines()
        {
            // DESIGN.md: _DISTORTION, _REFRACTION, the reflection enum (3), _CAUSTICS and the C#-set refraction source
            // (none, _REFRACTION_FEED, _REFRACTION_DEPTH), _DEPTH and _RIPPLES (WaterRipples).
            Assert.That(CompiledShaders.Of(Water).Count, Is.EqualTo(2 * 2 * 3 * 2 * 3 * 2 * 2));
            // The ripple simulation: one variant for each of its two passes.
            Assert.That(CompiledShaders.Of(Ripples).Count, Is.EqualTo(2));
            // _DISTORTION, _CAUSTICS and the mode enum (baked, sun map).
            Assert.That(CompiledShaders.Of(Caustics).Count, Is.EqualTo(2 * 2 * 2));
            Assert.That(CompiledShaders.Of(Background).Count, Is.EqualTo(1));
            Assert.That(CompiledShaders.Of(Water).Any(v => v.Keywords.SequenceEqual(new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_ANALYTIC", "_REFRACTION_FEED" })));
            Assert.That(CompiledShaders.Of(Water).All(v => v.Keywords.Count(k => k.StartsWith("_REFLECTION_", StringComparison.Ordinal)) == 1),
                "the reflection enum has no off-less variant");
        }

        // DESIGN.md's per-effect samples of the water: flow map 1 and normal map 2 (_DISTORTION, or _CAUSTICS, which lights
        // what refraction shows, so only with _REFRACTION: the caustics are the normal map's B), scene 1
        // (_REFRACTION), URP's depth texture at the refracted UV 1 (_REFRACTION_DEPTH, with _REFRACTION), reflection 1,
        // the depth tier's depth texture and depth image 2 (_DEPTH), the ripple simulation's state 1 (_RIPPLES).
        static int WaterSamples(IReadOnlyCollection<string> k)
        {
            bool distortion = k.Contains("_DISTORTION"), refraction = k.Contains("_REFRACTION"), caustics = k.Contains("_CAUSTICS") && refraction;
            return (distortion || caustics ? 3 : 0) + (refraction ? 1 : 0)
                   + (refraction && k.Contains("_REFRACTION_DEPTH") ? 1 : 0) + (k.Contains("_REFLECTION_OFF") ? 0 : 1) + (k.Contains("_DEPTH") ? 2 : 0)
                   + (k.Contains("_RIPPLES") ? 1 : 0);
        }

        [Test]
        public void EveryWaterVariantTakesExactlyTheSamplesOfItsEffects()
        {
            foreach (var v in CompiledShaders.Of(Water))
                Assert.That(v.Fragment.Stats.TextureSamples, Is.EqualTo(WaterSamples(v.Keywords)), v.ToString());
        }

        // DESIGN.md's budget: 5 for the effects (every variant without the optional tiers), 6 with the refraction's
        // leak test (_REFRACTION_DEPTH), 8 with the depth tier too (the depth texture and the depth image), one more
        // with the ripples (_RIPPLES).
        [Test]
        public void WaterWithEveryEffectOnTakesAtMostFiveSamplesOneMoreForTheLeakTestAndTwoForTheDepthTier()
        {
            var water = CompiledShaders.Of(Water);
            var all = water.Where(v => v.Keywords.Contains("_DISTORTION") && v.Keywords.Contains("_REFRACTION") && v.Keywords.Contains("_CAUSTICS")
                                       && !v.Keywords.Contains("_REFLECTION_OFF")).ToList();
            Assert.That(all.Count, Is.EqualTo(2 * 3 * 2 * 2));
            foreach (var v in all)
                Assert.That(v.Fragment.Stats.TextureSamples, Is.EqualTo(5 + (v.Keywords.Contains("_REFRACTION_DEPTH") ? 1 : 0) + (v.Keywords.Contains("_DEPTH") ? 2 : 0)
                                                                        + (v.Keywords.Contains("_RIPPLES") ? 1 : 0)), v.ToString());
            Assert.That(water.Where(v => !v.Keywords.Contains("_DEPTH") && !v.Keywords.Contains("_REFRACTION_DEPTH") && !v.Keywords.Contains("_RIPPLES"))
                .Max(v => v.Fragment.Stats.TextureSamples), Is.EqualTo(5));
            Assert.That(water.Max(v => v.Fragment.Stats.TextureSamples), Is.EqualTo(9));
        }

        // The budget check allows each optional tier its samples on top of the effects' 5 (the leak test 1, the depth
        // tier 2), and nothing more: the same variants fail when a tier may add one less, and a tier keyword of another
        // shader adds nothing here.
        [Test]
        public void TheBudgetAllowsExactlyTheSamplesOfEachOptionalTier()
        {
            var water = CompiledShaders.Of(Water);
            foreach (var v in water)
                Assert.That(ShaderBudgets.Budget(v, ShaderBudgets.FragmentSamples[Water]),
                    Is.EqualTo(5 + (v.Keywords.Contains("_REFRACTION_DEPTH") ? 1 : 0) + (v.Keywords.Contains("_DEPTH") ? 2 : 0) + (v.Keywords.Contains("_RIPPLES") ? 1 : 0)), v.ToString());
            Assert.That(ShaderBudgets.Violations(water), Is.Empty);

            // The variants at their full budget with _DEPTH: refraction and a reflection on, the flow's samples (distortion,
            // caustics or both: 3), 2 reflections x 3 refraction sources x with or without _RIPPLES.
            var noTier = new Dictionary<string, IReadOnlyDictionary<string, int>> { [Water] = new Dictionary<string, int> { ["_DEPTH"] = 1, ["_REFRACTION_DEPTH"] = 1, ["_RIPPLES"] = 1 } };
            var failing = ShaderBudgets.Violations(water, null, noTier);
            Assert.That(failing, Has.Count.EqualTo(3 * 2 * 3 * 2), string.Join("\n", failing));
            Assert.That(failing, Has.All.Contain("_DEPTH").And.All.Contain("_REFRACTION").And.None.Contain("_REFLECTION_OFF"));
            var noLeakTest = new Dictionary<string, IReadOnlyDictionary<string, int>> { [Water] = new Dictionary<string, int> { ["_DEPTH"] = 2, ["_REFRACTION_DEPTH"] = 0, ["_RIPPLES"] = 1 } };
            failing = ShaderBudgets.Violations(water, null, noLeakTest);
            // With _REFRACTION_DEPTH at its full budget: the flow's 3, 2 reflections x with or without _DEPTH x _RIPPLES.
            Assert.That(failing, Has.Count.EqualTo(3 * 2 * 2 * 2), string.Join("\n", failing));
            Assert.That(failing, Has.All.Contain("_REFRACTION_DEPTH"));
            var noRipples = new Dictionary<string, IReadOnlyDictionary<string, int>> { [Water] = new Dictionary<string, int> { ["_DEPTH"] = 2, ["_REFRACTION_DEPTH"] = 1, ["_RIPPLES"] = 0 } };
            failing = ShaderBudgets.Violations(water, null, noRipples);
            // With _RIPPLES at its full budget: the flow's 3, 2 reflections x 3 refraction sources x with or without _DEPTH.
            Assert.That(failing, Has.Count.EqualTo(3 * 2 * 3 * 2), string.Join("\n", failing));
            Assert.That(failing, Has.All.Contain("_RIPPLES"));
            var otherShader = new Dictionary<string, IReadOnlyDictionary<string, int>> { [Caustics] = new Dictionary<string, int> { ["_DEPTH"] = 1, ["_REFRACTION_DEPTH"] = 1 } };
            // Then no tier adds to the water's 5: every variant above it fails.
            Assert.That(ShaderBudgets.Violations(water, null, otherShader), Has.Count.EqualTo(water.Count(v => WaterSamples(v.Keywords) > 5)).And.Count.GreaterThan(6));
        }

        [Test]
        public void CausticsWithEveryEffectOnTakesAtMostFourSamples()
        {
            Assert.That(CompiledShaders.Of(Caustics).Max(v => v.Fragment.Stats.TextureSamples), Is.EqualTo(4));
        }

        [Test]
        public void NoVertexStageSamplesTextures()
        {
            foreach (var v in CompiledShaders.Run.Variants) Assert.That(v.Vertex.Stats.TextureSamples, Is.Zero, v.ToString());
        }

        [Test]
        public void EveryEffectOnIsFlowOneNormalsTwoRefractionOneReflectionOneAndTheCausticsNone()
        {
            var water = CompiledShaders.Of(Water);
            foreach (string reflection in new[] { "_REFLECTION_PLANAR", "_REFLECTION_ANALYTIC" })
            {
                var all = water.Single(v => v.Keywords.SequenceEqual(new[] { "_DISTORTION", "_REFRACTION", reflection, "_CAUSTICS" }));
                Assert.That(all.Fragment.Stats.TextureSamples, Is.EqualTo(5), all.ToString());
                Assert.That(CompiledShaders.Swap(water, all, "_CAUSTICS", null).Fragment.Stats.TextureSamples, Is.EqualTo(5), "the caustics ride on the normal map's samples");
                Assert.That(CompiledShaders.Swap(water, all, "_REFRACTION", null).Fragment.Stats.TextureSamples, Is.EqualTo(4), "refraction 1");
                Assert.That(CompiledShaders.Swap(water, all, reflection, "_REFLECTION_OFF").Fragment.Stats.TextureSamples, Is.EqualTo(4));
                Assert.That(CompiledShaders.Swap(water, all, "_DISTORTION", null).Fragment.Stats.TextureSamples, Is.EqualTo(5), "the caustics keep the flow and normal maps");
                var noFlow = CompiledShaders.Swap(water, CompiledShaders.Swap(water, all, "_DISTORTION", null), "_CAUSTICS", null);
                Assert.That(noFlow.Fragment.Stats.TextureSamples, Is.EqualTo(2), "neither: refraction and reflection alone");
                Assert.That(CompiledShaders.Swap(water, all, null, "_REFRACTION_DEPTH").Fragment.Stats.TextureSamples, Is.EqualTo(6), "the leak test's depth sample");
            }
        }

        [Test]
        public void TurningACausticsEffectOffRemovesExactlyItsSamples()
        {
            var caustics = CompiledShaders.Of(Caustics);
            var sun = caustics.Single(v => v.Keywords.SequenceEqual(new[] { "_DISTORTION", "_CAUSTICS", "_CAUSTICSMODE_SUNMAP" }));
            var baked = CompiledShaders.Swap(caustics, sun, "_CAUSTICSMODE_SUNMAP", "_CAUSTICSMODE_BAKED");
            Assert.That(sun.Fragment.Stats.TextureSamples, Is.EqualTo(4), "flow map 1 + normal map 2 + sun map 1");
            Assert.That(CompiledShaders.Swap(caustics, sun, "_DISTORTION", null).Fragment.Stats.TextureSamples, Is.EqualTo(1), "sun map");
            Assert.That(baked.Fragment.Stats.TextureSamples, Is.EqualTo(3), "flow map 1 + normal map 2 (the caustics in B)");
            Assert.That(CompiledShaders.Swap(caustics, baked, "_DISTORTION", null).Fragment.Stats.TextureSamples, Is.EqualTo(3), "the baked map flows in either case");
            foreach (var off in caustics.Where(v => !v.Keywords.Contains("_CAUSTICS")))
                Assert.That(off.Fragment.Stats.TextureSamples, Is.Zero, "_CAUSTICS off: adds nothing, with no sample");
        }

        [Test]
        public void UnityPerMaterialIsIdenticalInEveryPassVariantAndStage()
        {
            var layouts = CbufferLayout.Compare(CompiledShaders.Run.Variants);
            Assert.That(layouts.Select(l => l.ShaderName), Is.EquivalentTo(new[] { Water, Caustics, Background, Ripples }));
            foreach (var l in layouts) Assert.That(l.Identical, l.ShaderName + ":\n" + string.Join("\n", l.Differences));
        }

        [Test]
        public void UnityPerMaterialHoldsEveryNonTexturePropertyAndNothingElse()
        {
            foreach (var shader in ShaderCompiler.LoadPackageShaders())
            {
                var v = CompiledShaders.Run.Variants.First(c => c.ShaderName == shader.Name);
                var block = v.Fragment.DeclaredReflection.Block(CbufferLayout.MaterialBlock);
                Assert.That(block, Is.Not.Null, shader.Name);
                var properties = shader.Properties.Where(p => !p.IsTexture).Select(p => p.Name);
                Assert.That(block.Members.Where(m => m.ArrayLength == 0).Select(m => m.Name), Is.EquivalentTo(properties), shader.Name);
                // Arrays cannot be ShaderLab properties (Material.SetVectorArray sets them): only the ripples' sources.
                Assert.That(block.Members.Where(m => m.ArrayLength > 0).Select(m => m.Name),
                    Is.EquivalentTo(shader.Name == Ripples ? new[] { "_RippleSources" } : new string[0]), shader.Name);
            }
        }

        [Test]
        public void NoLoopsBranchesOrDiscardsInAnyVariant()
        {
            foreach (var v in CompiledShaders.Run.Variants)
                foreach (var s in new[] { v.Vertex, v.Fragment })
                {
                    Assert.That(s.Stats.Loops, Is.Zero, $"{v} {s.Stage}: loop");
                    Assert.That(s.Stats.Branches, Is.Zero, $"{v} {s.Stage}: dynamic branch");
                    Assert.That(s.Stats.Discards, Is.Zero, $"{v} {s.Stage}: discard");
                }
        }

        [Test]
        public void HalfMathIsMediumPrecisionOnGles3()
        {
            foreach (var v in CompiledShaders.Run.Variants.Where(c => c.Fragment.Stats.TextureSamples > 0))
            {
                Assert.That(v.Fragment.Gles, Does.Contain("precision mediump float;"), v.ToString());
                // The ripple simulation is float on purpose (RipplesStep.hlsl: neighbouring heights differ by little).
                if (v.ShaderName == Ripples) continue;
                Assert.That(v.Fragment.Stats.RelaxedPrecision, Is.GreaterThan(0), v + ": no RelaxedPrecision in the fragment SPIR-V");
            }
        }

        [Test]
        public void BothStagesShareOneBindingTablePerVariant()
        {
            foreach (var v in CompiledShaders.Run.Variants)
            {
                Assert.That(v.Bindings.Values.Distinct().Count(), Is.EqualTo(v.Bindings.Count), v.ToString());
                foreach (var s in new[] { v.Vertex, v.Fragment })
                    foreach (var r in s.Reflection.AllBindings().Concat(s.DeclaredReflection.AllBindings()))
                    {
                        Assert.That(r.Set, Is.Zero, $"{v} {s.Stage} {r.Name}");
                        Assert.That(v.Bindings.TryGetValue(r.Name, out int b) && b == r.Binding, $"{v} {s.Stage}: {r.Name} at {r.Binding}");
                    }
            }
        }

        [Test]
        public void CompileApiReturnsTheRequestedVariantWithReflection()
        {
            var v = ShaderCompiler.Compile("Water", "ARWaterForward", "_DISTORTION", "_REFRACTION", "_REFLECTION_PLANAR");
            Assert.That(v.Keywords, Is.EqualTo(new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_PLANAR" }));
            Assert.That(v.ShaderName, Is.EqualTo(Water));
            var block = v.Fragment.Reflection.Block(CbufferLayout.MaterialBlock);
            Assert.That(block, Is.Not.Null);
            Assert.That(block.Member("_FlowPhase").Offset, Is.EqualTo(0));
            Assert.That(block.Member("_WaterColor").Offset, Is.EqualTo(16));
            Assert.That(block.Member("_WaterColor").Type, Is.EqualTo("vec4"));
            Assert.That(v.Fragment.Reflection.Textures.Select(t => t.Name), Is.EquivalentTo(new[] { "_FlowMap", "_NormalMap", "_CameraOpaqueTexture", "_ReflectionTex" }));
            var perDraw = v.Vertex.Reflection.Block("UnityPerDraw");
            Assert.That(perDraw.Member("unity_ObjectToWorld").Type, Is.EqualTo("mat4"));
            Assert.That(v.Vertex.Reflection.Inputs.Select(i => i.Location).Distinct().Count(), Is.EqualTo(v.Vertex.Reflection.Inputs.Count));

            // Same keywords, any order, named by path: the same variant (and folder).
            var again = ShaderCompiler.Compile("Shaders/Water.shader", "UniversalForward", "_REFLECTION_PLANAR", "_REFRACTION", "_DISTORTION");
            Assert.That(again.Directory, Is.EqualTo(v.Directory));
            // The enum defaults to its first keyword, toggles to off.
            Assert.That(ShaderCompiler.Compile("Water", null).Keywords, Is.EqualTo(new[] { "_REFLECTION_OFF" }));
            Assert.Throws<ArgumentException>(() => ShaderCompiler.Compile("Water", null, "_NO_SUCH_KEYWORD"));
            Assert.Throws<ArgumentException>(() => ShaderCompiler.Compile("Water", null, "_REFLECTION_PLANAR", "_REFLECTION_ANALYTIC"));
        }

        [Test]
        public void CompileHlslRunsFreeStandingShaderLibraryCode()
        {
            const string source = "#include \"Packages/com.sailingplus.arwater/ShaderLibrary/Flow.hlsl\"\n" +
                                  "RWStructuredBuffer<float4> Result;\n" +
                                  "[numthreads(1, 1, 1)] void Main() { Result[0] = float4(ARWaterFlowUVW(0.5, ARWaterDecodeFlow(0.75), 0.2, 0.1, -0.5, 3.0, 0.3, 0.0, 0.5), 1.0); }\n";
            var compute = ShaderCompiler.CompileCompute(source, "Main");
            Assert.That(compute.OptimizedSpirv.Length, Is.GreaterThan(20));
            Assert.That(compute.ReflectionJson, Does.Contain("Result"));
        }

        [Test]
        public void APlantedCompileErrorNamesShaderPassVariantAndLine()
        {
            var shader = ShaderLabParser.ParseFile(CompiledShaders.Fixture("Broken.shader"));
            var pass = ShaderCompiler.FindPass(shader, "BrokenPass");
            string[] lines = File.ReadAllLines(shader.Path);
            int line = Array.FindIndex(lines, l => l.Contains("plantedUndeclaredIdentifier")) + 1;

            Assert.DoesNotThrow(() => ShaderCompiler.Compile(ShaderVariant.Select(pass, null), CompiledShaders.FixtureOptions()));
            var e = Assert.Throws<ShaderCompileException>(() => ShaderCompiler.Compile(ShaderVariant.Select(pass, new[] { "_PLANTED" }), CompiledShaders.FixtureOptions()));
            Assert.That(e.Shader, Is.EqualTo("Tools~/Fixtures/Shaders/Broken.shader"));
            Assert.That(e.Pass, Is.EqualTo("BrokenPass"));
            Assert.That(e.Keywords, Is.EqualTo(new[] { "_PLANTED" }));
            Assert.That(e.Stage, Is.EqualTo(ShaderStage.Fragment));
            Assert.That(e.File, Is.EqualTo("Tools~/Fixtures/Shaders/Broken.shader"));
            Assert.That(e.Line, Is.EqualTo(line));
            Assert.That(e.Message, Does.Contain("Tools~/Fixtures/Shaders/Broken.shader").And.Contain("BrokenPass").And.Contain("[_PLANTED]")
                                      .And.Contain($"Broken.shader({line})").And.Contain("plantedUndeclaredIdentifier"));
        }

        [Test]
        public void APlantedSampleBudgetViolationFailsTheBudgetCheck()
        {
            var shader = ShaderLabParser.ParseFile(CompiledShaders.Fixture("OverBudget.shader"));
            var run = ShaderCompiler.CompileAll(new[] { shader }, CompiledShaders.FixtureOptions());
            Assert.That(run.Errors, Is.Empty);
            var v = run.Variants.Single();
            Assert.That(v.Fragment.Stats.TextureSamples, Is.EqualTo(6));
            var violations = ShaderBudgets.Violations(run.Variants, new Dictionary<string, int> { [shader.Name] = 5 });
            Assert.That(violations, Has.Count.EqualTo(1));
            Assert.That(violations[0], Does.Contain("6 texture samples").And.Contain("budget 5"));
            Assert.That(ShaderBudgets.Violations(run.Variants, new Dictionary<string, int> { [shader.Name] = 6 }), Is.Empty);
            Assert.That(ShaderBudgets.Violations(run.Variants), Has.Count.EqualTo(1).And.Some.Contains("no texture-sample budget"));
        }

        [Test]
        public void APlantedKeywordDependentCbufferFailsTheLayoutCheck()
        {
            var shader = ShaderLabParser.ParseFile(CompiledShaders.Fixture("KeywordCbuffer.shader"));
            var run = ShaderCompiler.CompileAll(new[] { shader }, CompiledShaders.FixtureOptions());
            Assert.That(run.Errors, Is.Empty);
            var layout = CbufferLayout.Compare(run.Variants).Single();
            Assert.That(layout.Identical, Is.False);
            Assert.That(string.Join("\n", layout.Differences), Does.Contain("_ExtraVector"));
        }

        [Test]
        public void ReportListsEveryVariantWithSamplesArithmeticAndTheChecks()
        {
            string report = ShaderReport.Format(CompiledShaders.Run.Variants);
            foreach (var v in CompiledShaders.Run.Variants)
                Assert.That(report, Does.Contain(string.Join(" ", v.Keywords.Count == 0 ? new[] { "(no keywords)" } : v.Keywords)));
            Assert.That(report, Does.Contain("frag-samples").And.Contain("frag-arith"));
            Assert.That(report, Does.Contain("UnityPerMaterial of " + Water + ": identical"));
            Assert.That(report, Does.Contain("texture-sample budgets").And.Contain(": ok"));
            Assert.That(report, Does.Contain(Water + " <= 5 (+1 with _REFRACTION_DEPTH, +2 with _DEPTH, +1 with _RIPPLES)"));
            Assert.That(CompiledShaders.Run.Variants.All(v => v.Fragment.Stats.Arithmetic > 0 || v.Fragment.Stats.TextureSamples == 0));
        }
    }
}
