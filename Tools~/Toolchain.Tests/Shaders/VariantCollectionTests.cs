using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Tests.Shaders
{
    // Shaders/ARWaterVariants.shadervariants keeps the shader_feature variants the components switch at run time.
    public class VariantCollectionTests
    {
        [Test]
        public void CommittedCollectionIsWhatTheShadersDeclare()
        {
            string path = Path.Combine(RepoPaths.Root, VariantCollection.RelativePath);
            Assert.That(File.Exists(path), path + " is missing: run Tools~/tool variants");
            Assert.That(File.ReadAllText(path), Is.EqualTo(VariantCollection.Generate(RepoPaths.Root)),
                VariantCollection.RelativePath + " is stale: run Tools~/tool variants");
        }

        [Test]
        public void EveryWaterVariantTheComponentsSelectIsListed()
        {
            var water = VariantCollection.Collect(RepoPaths.Root).Single(e => e.ShaderPath == "Shaders/Water.shader");
            foreach (bool distortion in new[] { false, true })
            foreach (bool refraction in new[] { false, true })
            foreach (bool feed in new[] { false, true })
            foreach (ReflectionMode reflection in Enum.GetValues(typeof(ReflectionMode)))
            foreach (bool depth in new[] { false, true })
            foreach (bool caustics in new[] { false, true })
            foreach (bool ripples in new[] { false, true })
            {
                var keywords = new WaterKeywords(distortion, refraction, refraction && feed, reflection, depth, refraction && !feed, caustics);
                // _REFRACTION_FEED, _REFRACTION_DEPTH and _DEPTH are multi_compile: always built, so not in the collection.
                // _RIPPLES (WaterRipples, RipplesKeywords) goes on and off with the component, over any of the others.
                var enabled = WaterKeywords.All
                    .Where(k => k != ShaderIDs.KeywordRefractionFeed && k != ShaderIDs.KeywordRefractionDepth && k != ShaderIDs.KeywordDepth && keywords.IsEnabled(k))
                    .ToList();
                if (ripples) enabled.Add(ShaderIDs.KeywordRipples);
                string set = string.Join(" ", enabled.OrderBy(k => k, StringComparer.Ordinal));
                Assert.That(water.Variants, Does.Contain(set), $"no variant '{set}' for {keywords.distortion}/{keywords.refraction}/{keywords.reflection}/ripples {ripples}");
            }
            Assert.That(water.Variants, Has.Count.EqualTo(48));
        }

        [Test]
        public void ANewShaderFeatureShowsUpInTheCollection()
        {
            string root = Path.Combine(Path.GetTempPath(), "arwater-variants-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(Path.Combine(root, "Shaders"));
            try
            {
                foreach (string file in Directory.GetFiles(Path.Combine(RepoPaths.Root, "Shaders"), "Caustics.shader*"))
                    File.Copy(file, Path.Combine(root, "Shaders", Path.GetFileName(file)));
                string shader = Path.Combine(root, "Shaders", "Caustics.shader");
                string text = File.ReadAllText(shader);
                int at = text.IndexOf("#pragma shader_feature_local", StringComparison.Ordinal);
                Assert.That(at, Is.GreaterThan(0));
                File.WriteAllText(shader, text.Insert(at, "#pragma shader_feature_local_fragment _PLANTED\n            "));

                var entry = VariantCollection.Collect(root).Single();
                Assert.That(entry.Variants, Has.Count.EqualTo(16));
                Assert.That(entry.Variants, Does.Contain("_CAUSTICS _CAUSTICSMODE_BAKED _DISTORTION _PLANTED"));
                Assert.That(VariantCollection.Generate(root), Is.Not.EqualTo(VariantCollection.Serialize(
                    VariantCollection.Collect(RepoPaths.Root).Where(e => e.ShaderPath == "Shaders/Caustics.shader").ToList())));
            }
            finally
            {
                Directory.Delete(root, true);
            }
        }
    }
}
