using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Tests.Shaders
{
    // The package's .shader and .hlsl sources as text and as parsed ShaderLab.
    public class ShaderSourceTests
    {
        static string Root => RepoPaths.Root;

        static IEnumerable<string> HlslFiles()
            => new[] { "ShaderLibrary", "Shaders" }.SelectMany(d => Directory.GetFiles(Path.Combine(Root, d), "*.hlsl")).OrderBy(f => f, StringComparer.Ordinal);

        static IEnumerable<string> ShaderFiles() => Directory.GetFiles(Path.Combine(Root, "Shaders"), "*.shader").OrderBy(f => f, StringComparer.Ordinal);

        static string Strip(string text) => Regex.Replace(Regex.Replace(text, @"/\*.*?\*/", "", RegexOptions.Singleline), @"//[^\n]*", "");

        [Test]
        public void TheShadersAreTheOnesDesignNames()
        {
            var names = ShaderCompiler.LoadPackageShaders().ToDictionary(s => Path.GetFileName(s.Path), s => s.Name);
            Assert.That(names, Is.EquivalentTo(new Dictionary<string, string>
            {
                ["BackgroundPlane.shader"] = "Sailing+/AR Water/Background Plane",
                ["Caustics.shader"] = "Sailing+/AR Water/Caustics",
                ["Water.shader"] = "Sailing+/AR Water/Water",
                ["WaterRipples.shader"] = "Hidden/Sailing+/AR Water/Ripples",
            }));
        }

        // The inspector's slider stops where EnvironmentDepth.TestBias clamps the depth-test pull.
        [Test]
        public void EdgeSoftnessRangesUpToTheLargestDepthTestBias()
        {
            var water = ShaderCompiler.LoadPackageShaders().Single(s => Path.GetFileName(s.Path) == "Water.shader");
            var edge = water.Properties.Single(p => p.Name == "_EdgeSoftness");
            var range = Regex.Match(edge.Type, @"^Range\(\s*([-0-9.eE]+)\s*,\s*([-0-9.eE]+)\s*\)$");
            Assert.That(range.Success, Is.True, $"_EdgeSoftness is {edge.Type}, not a Range");
            Assert.That(float.Parse(range.Groups[1].Value, CultureInfo.InvariantCulture), Is.Zero);
            Assert.That(float.Parse(range.Groups[2].Value, CultureInfo.InvariantCulture), Is.EqualTo(EnvironmentDepth.MaxTestBias));
        }

        [Test]
        public void EveryIncludeHasItsGuard()
        {
            foreach (string file in HlslFiles())
            {
                string stem = Path.GetFileNameWithoutExtension(file);
                string guard = "SAILINGPLUS_ARWATER_" + Regex.Replace(stem, "(?<=[a-z0-9])([A-Z])", "_$1").ToUpperInvariant() + "_INCLUDED";
                string text = File.ReadAllText(file);
                Assert.That(text, Does.Contain("#ifndef " + guard + "\n#define " + guard + "\n"), file);
                Assert.That(text.TrimEnd(), Does.EndWith("#endif // " + guard), file);
            }
        }

        [Test]
        public void EveryIncludeIsAFullPackagePathThatResolves()
        {
            var roots = new Dictionary<string, string>
            {
                ["Packages/com.sailingplus.arwater/"] = Root,
                ["Packages/com.unity.render-pipelines.universal/"] = Path.Combine(ShaderCompiler.StandInPackages, "com.unity.render-pipelines.universal"),
                ["Packages/com.unity.render-pipelines.core/"] = Path.Combine(ShaderCompiler.StandInPackages, "com.unity.render-pipelines.core"),
            };
            foreach (string file in HlslFiles().Concat(ShaderFiles()))
                foreach (Match m in Regex.Matches(Strip(File.ReadAllText(file)), @"#\s*include\s+""([^""]+)"""))
                {
                    string include = m.Groups[1].Value;
                    var root = roots.FirstOrDefault(r => include.StartsWith(r.Key, StringComparison.Ordinal));
                    Assert.That(root.Key, Is.Not.Null, $"{file}: '{include}' is not a full Packages/ path of the package, URP or Core");
                    Assert.That(File.Exists(Path.Combine(root.Value, include.Substring(root.Key.Length))), $"{file}: '{include}' does not exist");
                }
        }

        [Test]
        public void TimeComesOnlyFromFlowPhase()
        {
            foreach (string file in HlslFiles().Concat(ShaderFiles()))
                Assert.That(Strip(File.ReadAllText(file)), Does.Not.Match(@"\b_Time\b|\b_SinTime\b|\b_CosTime\b|\bunity_DeltaTime\b"), file);
        }

        // The math includes read no engine state (DESIGN.md): no URP include, no engine uniform.
        [Test]
        public void ShaderLibraryMathReadsNoEngineState()
        {
            var engine = new Regex(@"\b(_WorldSpaceCameraPos|_ProjectionParams|_ScreenParams|_Time|unity_\w+|UNITY_MATRIX_\w+|_CameraOpaqueTexture|GetWorldToHClipMatrix|GetObjectToWorldMatrix)\b");
            foreach (string file in Directory.GetFiles(Path.Combine(Root, "ShaderLibrary"), "*.hlsl"))
            {
                string text = Strip(File.ReadAllText(file));
                Assert.That(engine.Match(text).Success, Is.False, $"{file} reads {engine.Match(text).Value}");
                string name = Path.GetFileName(file);
                if (name == "FlowNormals.hlsl" || name == "Globals.hlsl") continue;   // need Core's texture macros
                foreach (Match m in Regex.Matches(text, @"#\s*include\s+""([^""]+)"""))
                    Assert.That(m.Groups[1].Value, Does.StartWith("Packages/com.sailingplus.arwater/ShaderLibrary/"), file);
            }
        }

        [Test]
        public void EveryPropertyHasADocComment()
        {
            foreach (var shader in ShaderCompiler.LoadPackageShaders())
                foreach (var p in shader.Properties)
                    Assert.That(p.Doc, Is.Not.Empty, $"{shader.DisplayPath}({p.Line}): {p.Name} has no // comment above it");
        }

        // Every number the material inspector shows has bounds: a Range, or a drawer that bounds it (Toggle, ToggleOff,
        // Enum, KeywordEnum: UnityCsReference MaterialPropertyDrawer.cs). A Vector gets no slider in Unity, so none
        // is shown. Colours and textures are not numbers here.
        [Test]
        public void EveryNumberTheInspectorShowsHasARange()
        {
            var bounded = new Regex(@"^(Toggle|ToggleOff|Enum|KeywordEnum)\s*\(");
            foreach (var shader in ShaderCompiler.LoadPackageShaders())
                foreach (var p in shader.Properties)
                {
                    if (p.IsTexture || p.Type == "Color" || p.Attributes.Contains("HideInInspector")) continue;
                    bool range = p.Type.StartsWith("Range(", StringComparison.Ordinal);
                    bool drawer = p.Attributes.Any(a => bounded.IsMatch(a));
                    Assert.That(range || drawer, Is.True, $"{shader.DisplayPath}({p.Line}): {p.Name} is a {p.Type} without a range or a bounding drawer");
                }
        }

        [Test]
        public void UnityPerMaterialIsDeclaredOnceAndNothingInItDependsOnTheVariant()
        {
            foreach (string file in HlslFiles().Concat(ShaderFiles()))
            {
                string text = Strip(File.ReadAllText(file));
                foreach (Match m in Regex.Matches(text, @"CBUFFER_START\s*\(\s*UnityPerMaterial\s*\)(.*?)CBUFFER_END", RegexOptions.Singleline))
                    Assert.That(m.Groups[1].Value, Does.Not.Contain("#"), file + ": preprocessor directive inside UnityPerMaterial");
            }
            foreach (var shader in ShaderCompiler.LoadPackageShaders())
            {
                var pass = shader.AllPasses().First();
                var variant = ShaderVariant.All(pass)[0];
                string source = ShaderCompiler.WrapperSource(variant, ShaderStage.Fragment);
                var included = Regex.Matches(source, @"Packages/com\.sailingplus\.arwater/(Shaders/\w+\.hlsl)").Select(m => m.Groups[1].Value);
                int count = included.Sum(f => Regex.Matches(File.ReadAllText(Path.Combine(Root, f)), @"CBUFFER_START\s*\(\s*UnityPerMaterial\s*\)").Count);
                Assert.That(count, Is.EqualTo(1), shader.Name);
            }
        }

        [Test]
        public void PassesHaveTheQueueBlendingAndTargetDesignAsksFor()
        {
            var shaders = ShaderCompiler.LoadPackageShaders().ToDictionary(s => s.FileStem);
            foreach (var shader in shaders.Values)
                foreach (var pass in shader.AllPasses())
                {
                    Assert.That(pass.Tag("RenderPipeline"), Is.EqualTo("UniversalPipeline"), shader.Name);
                    // The ripple simulation is only blitted (WaterRipples): no camera draws it, so no LightMode.
                    Assert.That(pass.Tag("LightMode"), shader.FileStem == "WaterRipples" ? Is.Null : Is.EqualTo("UniversalForward"), shader.Name);
                    Assert.That(double.Parse(pass.Target, CultureInfo.InvariantCulture), Is.LessThanOrEqualTo(3.5), shader.Name + ": beyond OpenGL ES 3.0");
                }
            foreach (var pass in shaders["WaterRipples"].AllPasses())
            {
                Assert.That(pass.State("ZTest"), Is.EqualTo("Always"), "a blit over the whole state");
                Assert.That(pass.State("ZWrite"), Is.EqualTo("Off"));
                Assert.That(pass.State("Cull"), Is.EqualTo("Off"));
                Assert.That(pass.State("Blend"), Is.Null, "each pass writes the whole state");
            }
            Assert.That(shaders["WaterRipples"].AllPasses().Select(p => p.Name), Is.EqualTo(new[] { "ARWaterRippleStep", "ARWaterRippleSources" }),
                "WaterRipples blits pass 0 (step) and pass 1 (sources)");
            var water = shaders["Water"].AllPasses().Single();
            Assert.That(water.Tag("Queue"), Is.EqualTo("Transparent"));
            Assert.That(water.State("ZWrite"), Is.EqualTo("Off"));
            Assert.That(water.State("Blend"), Is.EqualTo("One OneMinusSrcAlpha"), "premultiplied output");
            var caustics = shaders["Caustics"].AllPasses().Single();
            Assert.That(caustics.Tag("Queue"), Is.EqualTo("AlphaTest"), "2450: inside URP's opaque texture");
            Assert.That(caustics.State("Blend"), Is.EqualTo("One One"), "additive: light never darkens the ground");
            Assert.That(caustics.State("ZWrite"), Is.EqualTo("Off"));
            var background = shaders["BackgroundPlane"].AllPasses().Single();
            Assert.That(background.Tag("RenderType"), Is.EqualTo("Opaque"));
            Assert.That(background.State("Blend"), Is.Null);
        }

        // Each effect is a material toggle (DESIGN.md), so every material keyword has its drawer and back.
        [Test]
        public void MaterialKeywordsAndTheirInspectorDrawersMatch()
        {
            var expected = new Dictionary<string, string[]>
            {
                ["Water"] = new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_OFF", "_REFLECTION_PLANAR", "_REFLECTION_ANALYTIC", "_CAUSTICS" },
                ["Caustics"] = new[] { "_DISTORTION", "_CAUSTICS", "_CAUSTICSMODE_BAKED", "_CAUSTICSMODE_SUNMAP" },
                ["BackgroundPlane"] = new string[0],
            };
            // Set by a component, not a drawer: _RIPPLES while a WaterRipples simulates the water.
            var featuresSetByCSharp = new Dictionary<string, string[]> { ["Water"] = new[] { "_RIPPLES" } };
            foreach (var shader in ShaderCompiler.LoadPackageShaders())
            {
                if (shader.FileStem == "WaterRipples")
                {
                    Assert.That(shader.AllPasses().SelectMany(p => p.KeywordDirectives), Is.Empty, "the simulation has one variant per pass");
                    continue;
                }
                var pass = shader.AllPasses().Single();
                var features = pass.KeywordDirectives.Where(d => d.IsShaderFeature).ToList();
                Assert.That(features.All(d => d.IsLocal && d.Directive.EndsWith("_fragment", StringComparison.Ordinal)), shader.Name + ": effects are shader_feature_local_fragment");
                var featureKeywords = features.SelectMany(d => d.Keywords()).ToList();
                var drawerKeywords = shader.Properties.SelectMany(p => p.DrawerKeywords()).ToList();
                string[] byCSharp = featuresSetByCSharp.TryGetValue(shader.FileStem, out var k) ? k : new string[0];
                Assert.That(featureKeywords, Is.EquivalentTo(expected[shader.FileStem].Concat(byCSharp)), shader.Name);
                Assert.That(drawerKeywords, Is.EquivalentTo(featureKeywords.Except(byCSharp)), shader.Name);
            }
            // The keywords C# sets (no drawer): the refraction source (feed, or the opaque texture with the leak test) and the
            // depth tier, each always built.
            var setByCSharp = ShaderCompiler.LoadPackageShaders().Single(s => s.FileStem == "Water").AllPasses().Single()
                .KeywordDirectives.Where(d => !d.IsShaderFeature).ToList();
            Assert.That(setByCSharp.Select(d => d.Directive), Is.All.EqualTo("multi_compile_local_fragment"));
            Assert.That(setByCSharp.Select(d => d.Options), Is.EqualTo(new[] { new[] { null, "_REFRACTION_FEED", "_REFRACTION_DEPTH" }, new[] { null, "_DEPTH" } }));
        }

        [Test]
        public void FragmentOnlyKeywordsAreNotDefinedInTheVertexStage()
        {
            var pass = ShaderCompiler.Load("Water").AllPasses().Single();
            var variant = ShaderVariant.Select(pass, new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_PLANAR" });
            Assert.That(variant.DefinesFor(ShaderStage.Vertex), Is.Empty);
            Assert.That(variant.DefinesFor(ShaderStage.Fragment), Is.EqualTo(new[] { "_DISTORTION", "_REFRACTION", "_REFLECTION_PLANAR" }));
        }

        [Test]
        public void EveryShaderSourceHasItsMetaWithTheRightImporter()
        {
            var guids = new HashSet<string>();
            foreach (string file in HlslFiles().Concat(ShaderFiles()).Concat(new[] { Path.Combine(Root, "ShaderLibrary"), Path.Combine(Root, "Shaders") }))
            {
                string meta = file + ".meta";
                Assert.That(File.Exists(meta), meta);
                string text = File.ReadAllText(meta);
                string importer = Directory.Exists(file) ? "folderAsset: yes" : file.EndsWith(".shader", StringComparison.Ordinal) ? "ShaderImporter:" : "ShaderIncludeImporter:";
                Assert.That(text, Does.Contain(importer), meta);
                var guid = Regex.Match(text, @"guid: ([0-9a-f]{32})");
                Assert.That(guid.Success && guids.Add(guid.Groups[1].Value), meta + ": missing or duplicate guid");
            }
        }
    }
}
