using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Emulation;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Tests.Unity
{
    // Materials/ARWater_*.mat against their shaders: the shader's GUID, every property of its Properties block
    // saved where Unity saves that type (textures in m_TexEnvs, floats in m_Floats, colours and vectors in
    // m_Colors) with its default, nothing else, textures pointing at the package's textures, and the keywords
    // the toggle drawers imply, as Unity 6 stores them (m_ValidKeywords, sorted).
    public class PackageMaterialTests
    {
        public static IEnumerable<TestCaseData> Materials()
        {
            yield return new TestCaseData("Materials/ARWater_Water.mat", "Shaders/Water.shader",
                new Dictionary<string, string> { ["_FlowMap"] = "Textures/FlowMap.png", ["_NormalMap"] = "Textures/WaterWaves.png", ["_ReflectionTex"] = null, ["_RippleTex"] = null })
                .SetName("Water");
            yield return new TestCaseData("Materials/ARWater_Caustics.mat", "Shaders/Caustics.shader",
                new Dictionary<string, string> { ["_FlowMap"] = "Textures/FlowMap.png", ["_NormalMap"] = "Textures/WaterWaves.png", ["_SunMap"] = "Textures/CausticsSun.png" })
                .SetName("Caustics");
            yield return new TestCaseData("Materials/ARWater_BackgroundPlane.mat", "Shaders/BackgroundPlane.shader", new Dictionary<string, string>())
                .SetName("BackgroundPlane");
        }

        static YamlNode MaterialBody(string materialPath)
        {
            UnityYamlFile file = AssetGuids.Load(materialPath);
            Assert.That(file.Objects, Has.Count.EqualTo(1), "our shaders are not URP's: no AssetVersion sub-asset");
            UnityYamlObject material = file[2100000];
            Assert.That(material.ClassId, Is.EqualTo(21));
            Assert.That(material.TypeName, Is.EqualTo("Material"));
            return material.Body;
        }

        static Dictionary<string, YamlNode> Saved(YamlNode body, string list)
        {
            var map = new Dictionary<string, YamlNode>();
            foreach (YamlNode item in body["m_SavedProperties"][list].Items)
            {
                KeyValuePair<string, YamlNode> entry = item.Entries.Single();
                Assert.That(map.ContainsKey(entry.Key), Is.False, "saved twice: " + entry.Key);
                map[entry.Key] = entry.Value;
            }
            List<string> order = body["m_SavedProperties"][list].Items.Select(i => i.Keys.Single()).ToList();
            Assert.That(order, Is.EqualTo(order.OrderBy(n => n, StringComparer.Ordinal)), list + " in Unity's (ordinal) order");
            return map;
        }

        static float[] Numbers(string shaderDefault)
            => Regex.Matches(shaderDefault, @"-?\d+(\.\d+)?").Select(m => float.Parse(m.Value, CultureInfo.InvariantCulture)).ToArray();

        [TestCaseSource(nameof(Materials))]
        public void TheMaterialSavesEveryShaderPropertyWithItsDefault(string materialPath, string shaderPath, Dictionary<string, string> textures)
        {
            YamlNode body = MaterialBody(materialPath);
            ShaderLabShader shader = ShaderLabParser.ParseFile(AssetGuids.Full(shaderPath));

            Assert.That(body["serializedVersion"].Int, Is.EqualTo(8), "Material serializedVersion of Unity 6000.0");
            Assert.That(body["m_Name"].Text, Is.EqualTo(Path.GetFileNameWithoutExtension(materialPath)));
            Assert.That(body["m_Shader"].FileId, Is.EqualTo(4800000));
            Assert.That(body["m_Shader"].Guid, Is.EqualTo(AssetGuids.Of(shaderPath)));
            Assert.That(body["m_Shader"]["type"].Int, Is.EqualTo(3));
            Assert.That(body["m_CustomRenderQueue"].Int, Is.EqualTo(-1), "the queue comes from the shader's tags");
            Assert.That(body["m_SavedProperties"]["serializedVersion"].Int, Is.EqualTo(3));

            Dictionary<string, YamlNode> texEnvs = Saved(body, "m_TexEnvs");
            Dictionary<string, YamlNode> floats = Saved(body, "m_Floats");
            Dictionary<string, YamlNode> colors = Saved(body, "m_Colors");
            Assert.That(body["m_SavedProperties"]["m_Ints"].Items, Is.Empty);

            var expectedTextures = shader.Properties.Where(p => p.IsTexture).Select(p => p.Name).ToList();
            var expectedFloats = shader.Properties.Where(p => p.Type == "Float" || p.Type.StartsWith("Range", StringComparison.Ordinal)).Select(p => p.Name).ToList();
            var expectedColors = shader.Properties.Where(p => p.Type == "Color" || p.Type == "Vector").Select(p => p.Name).ToList();
            Assert.That(expectedTextures.Count + expectedFloats.Count + expectedColors.Count, Is.EqualTo(shader.Properties.Count), "a property type this test does not know");
            Assert.That(texEnvs.Keys, Is.EquivalentTo(expectedTextures));
            Assert.That(floats.Keys, Is.EquivalentTo(expectedFloats));
            Assert.That(colors.Keys, Is.EquivalentTo(expectedColors));

            foreach (ShaderLabProperty p in shader.Properties)
            {
                if (p.IsTexture)
                {
                    YamlNode env = texEnvs[p.Name];
                    Assert.That(env["m_Scale"].ToString(), Is.EqualTo("{x: 1, y: 1}"), p.Name);
                    Assert.That(env["m_Offset"].ToString(), Is.EqualTo("{x: 0, y: 0}"), p.Name);
                    Assert.That(textures.ContainsKey(p.Name), Is.True, "no expectation for " + p.Name);
                    string texture = textures[p.Name];
                    if (texture == null)
                    {
                        Assert.That(env["m_Texture"].IsNullReference, Is.True, p.Name + " is set by C#");
                        continue;
                    }
                    Assert.That(env["m_Texture"].FileId, Is.EqualTo(2800000), p.Name);
                    Assert.That(env["m_Texture"].Guid, Is.EqualTo(AssetGuids.Of(texture)), p.Name + " -> " + texture);
                    Assert.That(env["m_Texture"]["type"].Int, Is.EqualTo(3), p.Name);
                }
                else if (floats.ContainsKey(p.Name))
                {
                    Assert.That(floats[p.Name].Float, Is.EqualTo(Numbers(p.Default).Single()), p.Name);
                }
                else
                {
                    YamlNode c = colors[p.Name];
                    float[] saved = { c["r"].Float, c["g"].Float, c["b"].Float, c["a"].Float };
                    Assert.That(saved, Is.EqualTo(Numbers(p.Default)), p.Name);
                }
            }
        }

        [TestCaseSource(nameof(Materials))]
        public void TheMaterialKeywordsAreWhatItsToggleValuesSelect(string materialPath, string shaderPath, Dictionary<string, string> textures)
        {
            YamlNode body = MaterialBody(materialPath);
            ShaderLabShader shader = ShaderLabParser.ParseFile(AssetGuids.Full(shaderPath));
            Dictionary<string, YamlNode> floats = Saved(body, "m_Floats");

            var expected = new List<string>();
            foreach (ShaderLabProperty p in shader.Properties)
            {
                List<string> keywords = p.DrawerKeywords().ToList();
                if (keywords.Count == 0) continue;
                int value = (int)floats[p.Name].Float;
                bool isEnum = p.Attributes.Any(a => a.StartsWith("KeywordEnum", StringComparison.Ordinal));
                // [Toggle(K)]: K when 1. [KeywordEnum(A, B, C)]: the value-th option.
                if (isEnum) expected.Add(keywords[value]);
                else if (value == 1) expected.Add(keywords[0]);
            }

            List<string> valid = body["m_ValidKeywords"].Items.Select(i => i.Text).ToList();
            Assert.That(valid, Is.EqualTo(expected.OrderBy(k => k, StringComparer.Ordinal)));
            Assert.That(body["m_InvalidKeywords"].Items, Is.Empty);

            var declared = new HashSet<string>(shader.AllPasses().SelectMany(pass => pass.KeywordDirectives).SelectMany(d => d.Options).Where(o => o != null));
            Assert.That(valid, Is.SubsetOf(declared), "a valid keyword is one the shader declares");
        }

        [Test]
        public void TheWaterMaterialRunsEveryEffect()
        {
            // What the package's prefab and the menu's copies start with: the High tier's full set.
            YamlNode body = MaterialBody("Materials/ARWater_Water.mat");
            Assert.That(body["m_ValidKeywords"].Items.Select(i => i.Text), Is.EqualTo(new[] { "_CAUSTICS", "_DISTORTION", "_REFLECTION_PLANAR", "_REFRACTION" }));
        }

        // The sample's AR plane material: URP Lit, transparent as URP's material editor sets it (Surface Type Transparent,
        // Blending Mode Alpha: SrcAlpha / OneMinusSrcAlpha, no depth write, queue Transparent, the depth-only and shadow
        // passes off), see-through, receiving no shadows.
        [Test]
        public void TheSamplePlaneMaterialIsUrpLitTransparentAsUrpWritesIt()
        {
            const string path = "Samples~/ARWaterDemo/Materials/ARPlane.mat";
            UnityYamlFile file = AssetGuids.Load(path);
            YamlNode material = file[2100000].Body;
            Assert.That(material["m_Shader"].Guid, Is.EqualTo(AssetGuids.Unity("Shader \"Universal Render Pipeline/Lit\"")));
            UnityYamlObject version = file.Objects.Single(o => o.FileId != 2100000);
            Assert.That(version["m_Script"].Guid, Is.EqualTo(AssetGuids.UrpAssetVersion));
            Assert.That(version["version"].Int, Is.EqualTo(10));
            Assert.That(material["m_CustomRenderQueue"].Int, Is.EqualTo(3000));
            Assert.That(material["stringTagMap"]["RenderType"].Text, Is.EqualTo("Transparent"));
            Assert.That(material["disabledShaderPasses"].Items.Select(i => i.Text), Is.EquivalentTo(new[] { "MOTIONVECTORS", "DepthOnly", "SHADOWCASTER" }));
            Assert.That(material["m_ValidKeywords"].Items.Select(i => i.Text), Is.EqualTo(new[] { "_RECEIVE_SHADOWS_OFF", "_SURFACE_TYPE_TRANSPARENT" }));
            Dictionary<string, YamlNode> f = Saved(material, "m_Floats");
            Assert.That((f["_Surface"].Float, f["_Blend"].Float, f["_SrcBlend"].Float, f["_DstBlend"].Float, f["_ZWrite"].Float, f["_ReceiveShadows"].Float),
                Is.EqualTo((1f, 0f, 5f, 10f, 0f, 0f)));
            Dictionary<string, YamlNode> c = Saved(material, "m_Colors");
            Assert.That(c["_BaseColor"].ToString(), Is.EqualTo(c["_Color"].ToString()));
            Assert.That(c["_BaseColor"]["a"].Float, Is.InRange(0.1f, 0.6f), "see-through");
        }

        [Test]
        public void TheSampleBoatMaterialsAreUrpLitAsUrpWritesThem()
        {
            string folder = "Samples~/ARWaterDemo/Materials";
            string[] files = Directory.GetFiles(AssetGuids.Full(folder), "Boat_*.mat").Select(f => folder + "/" + Path.GetFileName(f)).OrderBy(f => f).ToArray();
            Assert.That(files, Has.Length.EqualTo(4));
            Assert.That(Directory.GetFiles(AssetGuids.Full(folder), "*.mat").Select(Path.GetFileName).Except(files.Select(Path.GetFileName)),
                Is.EqualTo(new[] { "ARPlane.mat" }), "the boats' materials and the AR plane's, nothing else");
            var colors = new HashSet<string>();
            foreach (string path in files)
            {
                UnityYamlFile file = AssetGuids.Load(path);
                Assert.That(file.Objects, Has.Count.EqualTo(2), path);
                YamlNode material = file[2100000].Body;
                Assert.That(material["m_Shader"].Guid, Is.EqualTo(AssetGuids.Unity("Shader \"Universal Render Pipeline/Lit\"")), path);
                Assert.That(material["m_Name"].Text, Is.EqualTo(Path.GetFileNameWithoutExtension(path)));
                UnityYamlObject version = file.Objects.Single(o => o.FileId != 2100000);
                Assert.That(version.TypeName, Is.EqualTo("MonoBehaviour"));
                Assert.That(version["m_Script"].Guid, Is.EqualTo(AssetGuids.UrpAssetVersion), path);
                // URP 17.0.4 has ten material upgraders: version 10 means "current", so nothing is upgraded on import.
                Assert.That(version["version"].Int, Is.EqualTo(10), path);
                Assert.That(version["m_ObjectHideFlags"].Int, Is.EqualTo(11), path);

                Dictionary<string, YamlNode> c = Saved(material, "m_Colors");
                Assert.That(c["_BaseColor"].ToString(), Is.EqualTo(c["_Color"].ToString()), path);
                Assert.That(colors.Add(c["_BaseColor"].ToString()), Is.True, "each boat material has its own colour");
                Assert.That(Saved(material, "m_Floats")["_Surface"].Float, Is.EqualTo(0f), "opaque, so the opaque texture holds the boats");
            }
        }
    }
}
