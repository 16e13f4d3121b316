using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace SailingPlus.ARWater.Tools.Tests.Unity
{
    // The AR sample's URP settings (Samples~/ARWaterDemo/Settings): hand-written Unity YAML, so these tests
    // check what Unity would otherwise tell us on import: script GUIDs, references between the three assets,
    // the renderer-feature map, and the settings the sample relies on. Whether Unity loads them as intended
    // is only confirmed in Unity.
    public class SampleSettingsTests
    {
        static string Settings => Path.Combine(RepoPaths.Root, "Samples~", "ARWaterDemo", "Settings");

        // One `--- !u!<classID> &<fileID>` document: its top-level keys (two-space indent) and raw values.
        sealed class UnityObject
        {
            public int ClassId;
            public long FileId;
            public readonly Dictionary<string, string> Fields = new Dictionary<string, string>();
            public readonly Dictionary<string, List<string>> Lists = new Dictionary<string, List<string>>();
        }

        static List<UnityObject> Load(string fileName)
        {
            string[] lines = File.ReadAllLines(Path.Combine(Settings, fileName));
            Assert.That(lines[0], Is.EqualTo("%YAML 1.1"));
            Assert.That(lines[1], Is.EqualTo("%TAG !u! tag:unity3d.com,2011:"));
            var objects = new List<UnityObject>();
            UnityObject current = null;
            string listKey = null;
            foreach (string line in lines.Skip(2))
            {
                Match doc = Regex.Match(line, @"^--- !u!(\d+) &(-?\d+)$");
                if (doc.Success)
                {
                    current = new UnityObject { ClassId = int.Parse(doc.Groups[1].Value), FileId = long.Parse(doc.Groups[2].Value) };
                    objects.Add(current);
                    continue;
                }
                Assert.That(current, Is.Not.Null, "content before the first document: " + line);
                Match item = Regex.Match(line, @"^  - (.*)$");
                if (item.Success && listKey != null)
                {
                    current.Lists[listKey].Add(item.Groups[1].Value);
                    continue;
                }
                Match field = Regex.Match(line, @"^  ([A-Za-z_]\w*):(?: (.*))?$");
                if (field.Success)
                {
                    string value = field.Groups[2].Value;
                    current.Fields[field.Groups[1].Value] = value;
                    listKey = value.Length == 0 ? field.Groups[1].Value : null;
                    if (listKey != null) current.Lists[listKey] = new List<string>();
                }
            }
            return objects;
        }

        static string Guid(string metaFileName)
        {
            string meta = File.ReadAllText(Path.Combine(Settings, metaFileName));
            StringAssert.Contains("NativeFormatImporter:", meta);
            StringAssert.Contains("mainObjectFileID: 11400000", meta);
            return Regex.Match(meta, @"^guid: ([0-9a-f]{32})$", RegexOptions.Multiline).Groups[1].Value;
        }

        static string ScriptGuid(string className)
        {
            using TextReader reader = RepoPaths.OpenUnityApi("script-guids.tsv");
            reader.ReadLine();
            for (string line; (line = reader.ReadLine()) != null;)
            {
                string[] c = line.Split('\t');
                bool current = c[0] == "com.unity.render-pipelines.universal" && c[1] == "17.0.4"
                    || c[0] == "com.unity.xr.arfoundation" && c[1] == "6.0.8";
                if (current && c[4] == className) return c[3];
            }
            throw new AssertionException("no script GUID for " + className);
        }

        static string Script(string guid) => "{fileID: 11500000, guid: " + guid + ", type: 3}";

        static UnityObject MainObject(List<UnityObject> objects)
        {
            UnityObject main = objects.Single(o => o.FileId == 11400000);
            Assert.That(main.ClassId, Is.EqualTo(114));
            Assert.That(main.Fields["m_ObjectHideFlags"], Is.EqualTo("0"));
            return main;
        }

        [Test]
        public void PipelineAssetListsTheMainRendererThenTheReflectionRenderer()
        {
            UnityObject urp = MainObject(Load("ARWaterDemo_URP.asset"));
            Assert.That(urp.Fields["m_Script"], Is.EqualTo(Script(ScriptGuid("UnityEngine.Rendering.Universal.UniversalRenderPipelineAsset"))));
            Assert.That(urp.Fields["m_Name"], Is.EqualTo("ARWaterDemo_URP"));
            Assert.That(urp.Lists["m_RendererDataList"], Is.EqualTo(new[]
            {
                "{fileID: 11400000, guid: " + Guid("ARWaterDemo_Renderer.asset.meta") + ", type: 2}",
                "{fileID: 11400000, guid: " + Guid("ARWaterDemo_ReflectionRenderer.asset.meta") + ", type: 2}",
            }));
            Assert.That(urp.Fields["m_DefaultRendererIndex"], Is.EqualTo("0"));
            // The asset version URP 17.0.4 writes; a lower one would run its upgrade code on load.
            Assert.That(urp.Fields["k_AssetVersion"], Is.EqualTo("12"));
        }

        [Test]
        public void PipelineAssetIsSetUpForMobileAR()
        {
            UnityObject urp = MainObject(Load("ARWaterDemo_URP.asset"));
            Assert.That(urp.Fields["m_RequireOpaqueTexture"], Is.EqualTo("1"), "refraction samples the opaque texture");
            Assert.That(urp.Fields["m_MSAA"], Is.EqualTo("1"), "MsaaQuality.Disabled is 1");
            Assert.That(urp.Fields["m_SupportsHDR"], Is.EqualTo("0"));
            Assert.That(urp.Fields["m_RendererType"], Is.EqualTo("1"), "RendererType.UniversalRenderer");
            Assert.That(urp.Fields["m_UseSRPBatcher"], Is.EqualTo("1"));
            Assert.That(urp.Fields["m_RequireDepthTexture"], Is.EqualTo("1"), "the depth tier reads the real world's depth from URP's depth texture");
        }

        [Test]
        public void MainRendererDrawsTheCameraBackgroundThroughARFoundationsFeature()
        {
            List<UnityObject> objects = Load("ARWaterDemo_Renderer.asset");
            UnityObject renderer = MainObject(objects);
            Assert.That(renderer.Fields["m_Script"], Is.EqualTo(Script(ScriptGuid("UnityEngine.Rendering.Universal.UniversalRendererData"))));

            List<string> features = renderer.Lists["m_RendererFeatures"];
            Assert.That(features, Has.Count.EqualTo(1));
            long featureId = long.Parse(Regex.Match(features[0], @"^\{fileID: (-?\d+)\}$").Groups[1].Value);
            UnityObject feature = objects.Single(o => o.FileId == featureId);
            Assert.That(feature.ClassId, Is.EqualTo(114));
            Assert.That(feature.Fields["m_Script"], Is.EqualTo(Script(ScriptGuid("UnityEngine.XR.ARFoundation.ARBackgroundRendererFeature"))));
            Assert.That(feature.Fields["m_Active"], Is.EqualTo("1"));
            // URP re-links sub-assets through this map: the fileIDs as little-endian int64, in hex.
            Assert.That(renderer.Fields["m_RendererFeatureMap"], Is.EqualTo(FeatureMap(featureId)));
            Assert.That(objects, Has.Count.EqualTo(2));

            Assert.That(renderer.Fields["postProcessData"], Is.EqualTo("{fileID: 11400000, guid: " + UrpAssetGuid("Runtime/Data/PostProcessData.asset") + ", type: 2}"));
            // AR Foundation's XR Simulation needs depth priming off (AR Foundation 6.0 manual, URP setup).
            Assert.That(renderer.Fields["m_DepthPrimingMode"], Is.EqualTo("0"));
            // The depth tier (WaterDepthRules): the depth texture copied After Opaques (CopyDepthMode.AfterOpaques = 0),
            // after the camera background wrote the real world's depth and before the water reads it.
            Assert.That(renderer.Fields["m_CopyDepthMode"], Is.EqualTo("0"));
        }

        [Test]
        public void ReflectionRendererHasNoFeaturesAndNoPostProcessing()
        {
            List<UnityObject> objects = Load("ARWaterDemo_ReflectionRenderer.asset");
            UnityObject renderer = MainObject(objects);
            Assert.That(objects, Has.Count.EqualTo(1));
            Assert.That(renderer.Fields["m_Script"], Is.EqualTo(Script(ScriptGuid("UnityEngine.Rendering.Universal.UniversalRendererData"))));
            Assert.That(renderer.Fields["m_RendererFeatures"], Is.EqualTo("[]"));
            Assert.That(renderer.Fields["m_RendererFeatureMap"], Is.Empty);
            Assert.That(renderer.Fields["postProcessData"], Is.EqualTo("{fileID: 0}"));
        }

        [Test]
        public void EveryLocalReferenceResolvesInsideItsFile()
        {
            foreach (string file in Directory.GetFiles(Settings, "*.asset"))
            {
                string text = File.ReadAllText(file);
                var anchors = new HashSet<long>(Regex.Matches(text, @"^--- !u!\d+ &(-?\d+)$", RegexOptions.Multiline)
                    .Select(m => long.Parse(m.Groups[1].Value)));
                foreach (Match m in Regex.Matches(text, @"\{fileID: (-?\d+)\}"))
                {
                    long id = long.Parse(m.Groups[1].Value);
                    Assert.That(id == 0 || anchors.Contains(id), Is.True, Path.GetFileName(file) + ": fileID " + id);
                }
                Assert.That(text, Does.Not.Contain("\r"), Path.GetFileName(file) + " has CR line ends");
            }
        }

        static string FeatureMap(params long[] ids)
            => string.Concat(ids.SelectMany(BitConverter.GetBytes).Select(b => b.ToString("x2", CultureInfo.InvariantCulture)));

        static string UrpAssetGuid(string path)
        {
            using TextReader reader = RepoPaths.OpenUnityApi("script-guids.tsv");
            reader.ReadLine();
            for (string line; (line = reader.ReadLine()) != null;)
            {
                string[] c = line.Split('\t');
                if (c[0] == "com.unity.render-pipelines.universal" && c[1] == "17.0.4" && c[2] == path) return c[3];
            }
            throw new AssertionException("no GUID for URP " + path);
        }

        [Test]
        public void FeatureMapEncodingMatchesUnityWrittenFiles()
        {
            // From arfoundation-samples (6.0 branch) and URP 17.0.4's samples: fileID and the map Unity wrote.
            Assert.That(FeatureMap(4711761251700655026), Is.EqualTo("b24311fae4896341"));
            Assert.That(FeatureMap(6465238382150870082), Is.EqualTo("42e452e40d24b959"));
        }
    }
}
