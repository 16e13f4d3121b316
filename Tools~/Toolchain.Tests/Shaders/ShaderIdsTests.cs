using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Tests.Shaders
{
    // Runtime/ShaderIDs.cs against the shaders: every ID or keyword the C# side uses exists in a .shader
    // (a property or a keyword) or is a global the shaders declare; and every material property is known
    // to ShaderIDs or documented (its // comment) as "not set from C#".
    public class ShaderIdsTests
    {
        static (HashSet<string> ids, HashSet<string> keywords) ReadShaderIds()
        {
            string text = File.ReadAllText(Path.Combine(RepoPaths.Root, "Runtime", "ShaderIDs.cs"));
            var ids = new HashSet<string>(Regex.Matches(text, @"Shader\.PropertyToID\(""(\w+)""\)").Select(m => m.Groups[1].Value));
            var keywords = new HashSet<string>(Regex.Matches(text, @"const\s+string\s+\w+\s*=\s*""(\w+)""").Select(m => m.Groups[1].Value));
            Assert.That(ids, Is.Not.Empty);
            Assert.That(keywords, Is.Not.Empty);
            return (ids, keywords);
        }

        // Globals: what the compiled shaders bind outside any material (textures and loose uniforms) that
        // no Properties block declares.
        static HashSet<string> DeclaredGlobals()
        {
            var properties = new HashSet<string>(ShaderCompiler.LoadPackageShaders().SelectMany(s => s.Properties).Select(p => p.Name));
            var globals = new HashSet<string>();
            foreach (var v in CompiledShaders.Run.Variants)
                foreach (var s in new[] { v.Vertex, v.Fragment })
                {
                    foreach (var t in s.DeclaredReflection.Textures) globals.Add(t.Name);
                    var loose = s.DeclaredReflection.Block("$Global");
                    if (loose != null) foreach (var m in loose.Members) globals.Add(m.Name);
                }
            globals.ExceptWith(properties);
            return globals;
        }

        // Arrays in a UnityPerMaterial CBUFFER (set with Material.SetVectorArray): ShaderLab has no array properties.
        static HashSet<string> MaterialArrays()
        {
            var arrays = new HashSet<string>();
            foreach (var v in CompiledShaders.Run.Variants)
                foreach (var s in new[] { v.Vertex, v.Fragment })
                {
                    var block = s.DeclaredReflection.Block("UnityPerMaterial");
                    if (block == null) continue;
                    foreach (var m in block.Members)
                        if (m.ArrayLength > 0) arrays.Add(m.Name);
                }
            return arrays;
        }

        // Properties of other packages' shaders that the package reads: AR Foundation's camera background material.
        static readonly string[] ExternalProperties = { "_MainTex", "_UnityDisplayTransform" };

        [Test]
        public void EveryShaderIdExistsInTheShaders()
        {
            var (ids, keywords) = ReadShaderIds();
            var shaders = ShaderCompiler.LoadPackageShaders();
            var known = new HashSet<string>(shaders.SelectMany(s => s.Properties).Select(p => p.Name));
            known.UnionWith(DeclaredGlobals());
            known.UnionWith(ExternalProperties);
            known.UnionWith(MaterialArrays());
            var shaderKeywords = new HashSet<string>(shaders.SelectMany(s => s.AllPasses()).SelectMany(p => p.KeywordDirectives).SelectMany(d => d.Keywords()));
            Assert.That(ids.Where(id => !known.Contains(id)), Is.Empty, "IDs in ShaderIDs.cs that no shader declares");
            Assert.That(keywords.Where(k => !shaderKeywords.Contains(k)), Is.Empty, "keywords in ShaderIDs.cs that no shader has");
        }

        [Test]
        public void EveryMaterialPropertyKeywordAndGlobalIsKnownToShaderIds()
        {
            var (ids, keywords) = ReadShaderIds();
            var shaders = ShaderCompiler.LoadPackageShaders();
            foreach (var shader in shaders)
                foreach (var p in shader.Properties)
                    Assert.That(ids.Contains(p.Name) || p.Doc.Contains("not set from C#"),
                        $"{shader.DisplayPath}({p.Line}): {p.Name} is neither in ShaderIDs.cs nor documented as not set from C#");
            foreach (string k in shaders.SelectMany(s => s.AllPasses()).SelectMany(p => p.KeywordDirectives).SelectMany(d => d.Keywords()))
                Assert.That(keywords, Does.Contain(k), "keyword missing from ShaderIDs.cs");
            var arGlobals = DeclaredGlobals().Where(g => g.StartsWith("_ARWater", StringComparison.Ordinal)).ToList();
            Assert.That(arGlobals, Is.EquivalentTo(new[] { "_ARWaterCameraFeedTex", "_ARWaterEnvironmentDepthTex", "_ARWaterEnvironmentDepthU",
                "_ARWaterEnvironmentDepthV", "_ARWaterEnvironmentDepthParams" }));
            foreach (string g in arGlobals) Assert.That(ids, Does.Contain(g));
        }

        // The other globals are URP's, set by the pipeline (the opaque and depth textures, the main light of the glint and the
        // caustics' tint): the package never sets them, so ShaderIDs.cs has none, and nothing else slips in.
        [Test]
        public void TheOnlyOtherGlobalsAreUrpsOwn()
        {
            var (ids, _) = ReadShaderIds();
            var urp = DeclaredGlobals().Where(g => !g.StartsWith("_ARWater", StringComparison.Ordinal)).ToList();
            Assert.That(urp, Is.EquivalentTo(new[] { "_CameraOpaqueTexture", "_CameraDepthTexture", "_MainLightPosition", "_MainLightColor" }));
            foreach (string g in urp) Assert.That(ids, Does.Not.Contain(g));
        }

        [Test]
        public void PropertiesDocumentedAsNotSetFromCSharpAreNotInShaderIds()
        {
            var (ids, _) = ReadShaderIds();
            foreach (var shader in ShaderCompiler.LoadPackageShaders())
                foreach (var p in shader.Properties.Where(p => p.Doc.Contains("not set from C#")))
                    Assert.That(ids, Does.Not.Contain(p.Name), $"{shader.DisplayPath}: {p.Name} says it is not set from C#, but ShaderIDs.cs has it");
        }

        // One static class caches every property ID: no Shader.PropertyToID anywhere else in the package's C#.
        [Test]
        public void PropertyIdsAreCachedOnlyInShaderIds()
        {
            var elsewhere = new List<string>();
            foreach (string folder in new[] { "Runtime", "Editor", "Samples~" })
                foreach (string file in Directory.GetFiles(Path.Combine(RepoPaths.Root, folder), "*.cs", SearchOption.AllDirectories))
                {
                    if (Path.GetFileName(file) == "ShaderIDs.cs") continue;
                    if (File.ReadAllText(file).Contains("PropertyToID(", StringComparison.Ordinal)) elsewhere.Add(file);
                }
            Assert.That(elsewhere, Is.Empty, "Shader.PropertyToID outside Runtime/ShaderIDs.cs");
        }
    }
}
