using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Emulation;
using SailingPlus.ARWater.Editor;

namespace SailingPlus.ARWater.Tools.Tests.Unity
{
    // The setup checker (Editor/Setup/SetupRules.cs, pure, compiled into this test assembly) run on the sample:
    // its SetupInputs gathered from the scene, the water prefab and the sample's URP asset and renderers the way
    // SetupContext.Gather gathers them from the loaded objects in the Editor.
    public class SampleSetupCheckTests
    {
        static string SettingsFile(string name) => AssetGuids.SampleSettings + "/" + name;

        // The sample's URP asset with its renderers, by index.
        sealed class Pipeline
        {
            public int DefaultRendererIndex;
            public bool OpaqueTexture;
            public bool DepthTexture;
            public int MsaaSamples;
            public readonly List<UnityYamlFile> Renderers = new List<UnityYamlFile>();

            public static Pipeline Load()
            {
                UnityYamlObject asset = AssetGuids.Load(SettingsFile("ARWaterDemo_URP.asset"))[11400000];
                Assert.That(asset["m_Script"].Guid, Is.EqualTo(AssetGuids.Unity("UnityEngine.Rendering.Universal.UniversalRenderPipelineAsset")));
                var byGuid = Directory.GetFiles(AssetGuids.Full(AssetGuids.SampleSettings), "*.asset")
                    .ToDictionary(f => AssetGuids.Of(SettingsFile(Path.GetFileName(f))), f => f);
                var p = new Pipeline
                {
                    DefaultRendererIndex = asset["m_DefaultRendererIndex"].Int,
                    OpaqueTexture = asset["m_RequireOpaqueTexture"].Bool,
                    DepthTexture = asset["m_RequireDepthTexture"].Bool,
                    // MsaaQuality: 1 (Disabled), 2, 4, 8: the sample count.
                    MsaaSamples = asset["m_MSAA"].Int,
                };
                foreach (YamlNode r in asset["m_RendererDataList"].Items) p.Renderers.Add(UnityYamlFile.Load(byGuid[r.Guid]));
                return p;
            }

            // -1 and indices out of range resolve to the default renderer, as URP (and SetupContext) do.
            public int Resolve(int index) => index >= 0 && index < Renderers.Count ? index : DefaultRendererIndex;

            // An active renderer feature of the renderer at `index` runs this script.
            public bool Has(int index, string scriptGuid)
            {
                UnityYamlFile renderer = Renderers[index];
                return renderer[11400000]["m_RendererFeatures"].Items.Select(f => renderer[f.FileId])
                    .Any(f => f["m_Script"].Guid == scriptGuid && f["m_Active"].Bool);
            }
        }

        static string Feature(string name) => AssetGuids.Unity(name);

        static SetupInputs Gather(SampleScene s, Pipeline pipeline)
        {
            var inputs = new SetupInputs
            {
                // The README has the user assign the sample's URP asset; the asset itself is checked above.
                universalPipeline = true,
                rendererCount = pipeline.Renderers.Count,
            };

            UnityYamlObject waterSurface = s.PrefabComponent(SampleScene.Scripts.WaterSurface);
            UnityYamlObject reflection = s.PrefabComponent(SampleScene.Scripts.PlanarReflection);
            UnityYamlObject waterObject = s.PrefabGameObjectOf(waterSurface);
            Assert.That(s.PrefabGameObjectOf(reflection).FileId, Is.EqualTo(waterObject.FileId), "PlanarReflection sits on the water");
            bool reflectionEnabled = s.IntValue(reflection, "m_Enabled") == 1;

            var toggles = new WaterEffectToggles(s.IntValue(waterSurface, "_distortion") == 1, s.IntValue(waterSurface, "_refraction") == 1,
                (ReflectionMode)s.IntValue(waterSurface, "_reflection"), s.IntValue(waterSurface, "_caustics") == 1);
            WaterEffects effects = WaterEffects.Resolve((WaterQuality)s.IntValue(waterSurface, "_quality"), toggles,
                reflectionEnabled ? WaterProblems.None : WaterProblems.MissingPlanarReflection);
            inputs.waterLayer = s.IntValue(waterObject, "m_Layer");
            inputs.refraction = effects.refraction;
            inputs.planarReflection = effects.needsReflectionCamera;

            inputs.hasARSession = s.Scene.WithScript(SampleScene.Scripts.ARSession).Any();
            inputs.hasMainCamera = true;
            UnityYamlObject camera = s.MainCamera;
            UnityYamlObject cameraData = s.OnMainCamera(SampleScene.Scripts.CameraData);
            inputs.mainCameraMask = unchecked((int)camera["m_CullingMask"]["m_Bits"].Long);
            inputs.hasCameraBackground = s.OnMainCamera(SampleScene.Scripts.ARCameraBackground) != null;
            inputs.hasCameraFeed = s.OnMainCamera(SampleScene.Scripts.ARCameraFeed) != null;
            inputs.mainRendererIndex = pipeline.Resolve(cameraData != null ? cameraData["m_RendererIndex"].Int : -1);
            inputs.mainRendererHasARBackground = pipeline.Has(inputs.mainRendererIndex, Feature("UnityEngine.XR.ARFoundation.ARBackgroundRendererFeature"));
            var opaqueOption = cameraData != null ? (UnityEngine.Rendering.Universal.CameraOverrideOption)cameraData["m_RequiresOpaqueTextureOption"].Int
                : UnityEngine.Rendering.Universal.CameraOverrideOption.UsePipelineSettings;
            inputs.mainCameraOpaqueTexture = CameraOverride.Resolve(cameraData != null, opaqueOption, pipeline.OpaqueTexture);
            var depthTextureOption = cameraData != null ? (UnityEngine.Rendering.Universal.CameraOverrideOption)cameraData["m_RequiresDepthTextureOption"].Int
                : UnityEngine.Rendering.Universal.CameraOverrideOption.UsePipelineSettings;
            inputs.mainCameraDepthTexture = CameraOverride.Resolve(cameraData != null, depthTextureOption, pipeline.DepthTexture);

            inputs.reflectionRendererIndex = s.IntValue(reflection, "_rendererIndex");
            inputs.reflectionRendererResolvedIndex = pipeline.Resolve(inputs.reflectionRendererIndex);
            inputs.reflectionRendererHasARBackground = pipeline.Has(inputs.reflectionRendererResolvedIndex, Feature("UnityEngine.XR.ARFoundation.ARBackgroundRendererFeature"));
            inputs.reflectionRendererHasScreenSpaceAmbientOcclusion = pipeline.Has(inputs.reflectionRendererResolvedIndex, Feature("UnityEngine.Rendering.Universal.ScreenSpaceAmbientOcclusion"));
            inputs.reflectedLayers = unchecked((int)long.Parse(s.Value(reflection, "_reflectedLayers.m_Bits")));

            UnityYamlObject background = s.PrefabComponent(SampleScene.Scripts.BackgroundPlane);
            inputs.hasBackgroundPlane = true;
            inputs.backgroundLayer = s.IntValue(s.PrefabGameObjectOf(background), "m_Layer");
            inputs.backgroundPlaneManagesMainCameraMask = s.IntValue(background, "_manageMainCameraMask") == 1 && s.IntValue(background, "m_Enabled") == 1;

            // The water material's _NormalMap (the prefab's MeshRenderer; the scene overrides neither) and the settings its
            // .meta's TextureImporter block holds.
            var index = new AssetGuidIndex(RepoPaths.Root);
            UnityYamlObject waterRenderer = s.PrefabObject(o => o.TypeName == "MeshRenderer" && o["m_GameObject"].FileId == waterObject.FileId);
            UnityYamlFile material = UnityYamlFile.Load(index.PathOf(waterRenderer["m_Materials"].Items.Single().Guid));
            YamlNode normalMap = material.Objects.Single(o => o.TypeName == "Material")["m_SavedProperties"]["m_TexEnvs"].Items
                .Select(i => i.Entries.Single()).Single(e => e.Key == "_NormalMap").Value["m_Texture"];
            string texture = index.PathOf(normalMap.Guid);
            string importer = File.ReadAllText(texture + ".meta");
            inputs.normalMapImported = true;
            inputs.normalMapPath = AssetLoader.PackagePrefix + Path.GetRelativePath(RepoPaths.Root, texture).Replace('\\', '/');
            inputs.normalMapTextureType = (UnityEditor.TextureImporterType)int.Parse(Regex.Match(importer, @"^  textureType: (\d+)$", RegexOptions.Multiline).Groups[1].Value);
            inputs.normalMapSrgb = Regex.Match(importer, @"^    sRGBTexture: (\d)$", RegexOptions.Multiline).Groups[1].Value == "1";
            int android = SailingPlus.ARWater.Tools.Textures.TextureMeta.AndroidFormat(importer);
            inputs.normalMapAndroidOverridden = android != SailingPlus.ARWater.Tools.Textures.Astc.Automatic;
            inputs.normalMapAndroidFormat = (UnityEditor.TextureImporterFormat)android;

            // URP's main light: an enabled directional Light on an active GameObject.
            inputs.hasDirectionalLight = s.Scene.OfType("Light").Any(l => l["m_Type"].Int == 1 && l["m_Enabled"].Int == 1
                && s.Scene[l["m_GameObject"].FileId]["m_IsActive"].Int == 1);
            UnityYamlObject estimation = s.Scene.WithScript(SampleScene.Scripts.ARLightEstimation).SingleOrDefault();
            inputs.hasLightEstimation = estimation != null && estimation["m_Enabled"].Int == 1;
            if (estimation != null)
            {
                // Its own camera manager, else the one on its GameObject.
                UnityYamlObject manager = estimation["_cameraManager"].FileId != 0 ? s.Scene[estimation["_cameraManager"].FileId]
                    : s.ComponentsOf(s.GameObjectOf(estimation)).SingleOrDefault(c => c.TypeName == "MonoBehaviour" && c["m_Script"].Guid == SampleScene.Scripts.ARCameraManager);
                inputs.lightEstimationHasCameraManager = manager != null;
                if (manager != null) inputs.requestedLightEstimation = (UnityEngine.XR.ARFoundation.LightEstimation)manager["m_LightEstimation"].Int;
            }

            // The depth tier, as SetupContext.DepthSetup reads ARWaterDepth's camera (here the AR camera).
            UnityYamlObject waterDepth = s.Scene.WithScript(SampleScene.Scripts.ARWaterDepth).SingleOrDefault();
            inputs.hasWaterDepth = waterDepth != null && waterDepth["m_Enabled"].Int == 1;
            if (waterDepth != null)
            {
                UnityYamlObject occlusion = waterDepth["_occlusionManager"].FileId != 0 ? s.Scene[waterDepth["_occlusionManager"].FileId]
                    : s.OnMainCamera(SampleScene.Scripts.AROcclusionManager);
                var d = new SailingPlus.ARWater.AR.WaterDepthInputs { hasOcclusionManager = occlusion != null };
                if (occlusion != null)
                {
                    d.occlusionManagerEnabled = occlusion["m_Enabled"].Int == 1;
                    d.requestedMode = (UnityEngine.XR.ARSubsystems.EnvironmentDepthMode)occlusion["m_EnvironmentDepthMode"].Int;
                    d.preference = (UnityEngine.XR.ARSubsystems.OcclusionPreferenceMode)occlusion["m_OcclusionPreferenceMode"].Int;
                }
                UnityYamlObject cameraBackground = s.OnMainCamera(SampleScene.Scripts.ARCameraBackground);
                d.backgroundRendering = cameraBackground != null && cameraBackground["m_Enabled"].Int == 1;
                d.depthTexture = CameraOverride.Resolve(cameraData != null, depthTextureOption, pipeline.DepthTexture);
                UnityYamlObject renderer = pipeline.Renderers[inputs.mainRendererIndex][11400000];
                d.rendererKnown = renderer["m_Script"].Guid == AssetGuids.Unity("UnityEngine.Rendering.Universal.UniversalRendererData");
                d.copyDepthMode = (UnityEngine.Rendering.Universal.CopyDepthMode)renderer["m_CopyDepthMode"].Int;
                d.depthPrimingMode = (UnityEngine.Rendering.Universal.DepthPrimingMode)renderer["m_DepthPrimingMode"].Int;
                d.msaa = pipeline.MsaaSamples > 1 && camera["m_AllowMSAA"].Int == 1;
                var renderMode = (UnityEngine.XR.ARFoundation.CameraBackgroundRenderingMode)s.OnMainCamera(SampleScene.Scripts.ARCameraManager)["m_RenderMode"].Int;
                inputs.waterDepthProblems = SailingPlus.ARWater.AR.WaterDepthRules.Check(SailingPlus.ARWater.AR.WaterDepthRules.OnAPhoneWithDepth(d, renderMode));
            }
            return inputs;
        }

        [Test]
        public void TheSetupCheckerFindsNoProblemInTheSample()
        {
            SetupInputs inputs = Gather(SampleScene.Load(), Pipeline.Load());
            List<SetupIssue> issues = SetupRules.Evaluate(inputs);
            Assert.That(issues.Where(i => i.severity != SetupSeverity.Info).Select(i => i.check + ": " + i.message), Is.Empty);
            // The three notes it shows for the sample, all about settings that are as intended.
            Assert.That(issues.Select(i => i.check), Is.EquivalentTo(new[] { SetupCheck.RefractionUsesOpaqueTexture, SetupCheck.ReflectedLayersIncludeWater, SetupCheck.DepthTier }));
            Assert.That(issues.Single(i => i.check == SetupCheck.DepthTier).message, Does.StartWith("Depth tier set up"));
            Assert.That(inputs.hasWaterDepth, Is.True);
            Assert.That(inputs.waterDepthProblems, Is.EqualTo(SailingPlus.ARWater.AR.WaterDepthProblems.None), "occlusion requested, depth texture copied After Opaques, no MSAA");

            // What that rests on, read from the files:
            Assert.That(inputs.mainRendererIndex, Is.EqualTo(0));
            Assert.That(inputs.mainRendererHasARBackground, Is.True, "renderer 0 draws the camera image");
            Assert.That(inputs.reflectionRendererResolvedIndex, Is.EqualTo(1));
            Assert.That(inputs.reflectionRendererHasARBackground, Is.False, "the reflection renderer is lean");
            Assert.That(inputs.mainCameraOpaqueTexture, Is.True);
            Assert.That(inputs.planarReflection && inputs.refraction, Is.True, "High quality, every effect on");
            Assert.That(inputs.backgroundLayer, Is.Not.EqualTo(0).And.Not.EqualTo(inputs.waterLayer));
            Assert.That(inputs.waterLayer, Is.EqualTo(4), "Unity's built-in Water layer");
            Assert.That(inputs.hasARSession && inputs.hasCameraBackground && inputs.hasCameraFeed, Is.True);
            Assert.That(inputs.hasDirectionalLight && inputs.hasLightEstimation && inputs.lightEstimationHasCameraManager, Is.True);
            Assert.That(inputs.requestedLightEstimation, Is.EqualTo(SailingPlus.ARWater.AR.EstimatedLight.EnvironmentalHdr));
            Assert.That(inputs.normalMapPath, Is.EqualTo(AssetLoader.PackagePrefix + "Textures/WaterWaves.png"));
            Assert.That(inputs.normalMapTextureType == UnityEditor.TextureImporterType.Default && !inputs.normalMapSrgb, Is.True, "the normal map is imported Default, linear");
            Assert.That(inputs.normalMapAndroidFormat, Is.EqualTo(UnityEditor.TextureImporterFormat.ASTC_4x4), "and compressed ASTC 4x4 on Android");
        }

        [Test]
        public void TheGatheredInputsFollowTheFiles()
        {
            // The same gathering on a scene whose AR camera renders with the reflection renderer: the checker
            // then reports the missing AR background feature.
            string text = File.ReadAllText(AssetGuids.Full(AssetGuids.Scene));
            Assert.That(text, Does.Contain("\n  m_RendererIndex: 0\n"));
            UnityYamlFile broken = UnityYamlFile.Parse(text.Replace("\n  m_RendererIndex: 0\n", "\n  m_RendererIndex: 1\n"), "modified scene");
            SetupInputs inputs = Gather(new SampleScene(broken), Pipeline.Load());
            Assert.That(inputs.mainRendererHasARBackground, Is.False);
            Assert.That(SetupRules.Evaluate(inputs).Select(i => i.check), Does.Contain(SetupCheck.MainRendererLacksARBackground)
                .And.Contain(SetupCheck.ReflectionRendererIsMainRenderer));

            // And a camera that draws the background plane's layer.
            string mask = "    m_Bits: " + (0xFFFFFFFFL & ~(1L << 8));
            Assert.That(text, Does.Contain(mask + "\n"));
            broken = UnityYamlFile.Parse(text.Replace(mask + "\n", "    m_Bits: 4294967295\n"), "modified scene");
            inputs = Gather(new SampleScene(broken), Pipeline.Load());
            SetupIssue issue = SetupRules.Evaluate(inputs).Single(i => i.check == SetupCheck.MainCameraDrawsBackgroundLayer);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Info), "the BackgroundPlane takes the layer out while it runs");

            // And a camera manager that requests no light estimation: the checker's note, with its fix.
            string request = "\n  m_LightEstimation: " + (int)SailingPlus.ARWater.AR.EstimatedLight.EnvironmentalHdr + "\n";
            Assert.That(text, Does.Contain(request));
            broken = UnityYamlFile.Parse(text.Replace(request, "\n  m_LightEstimation: 0\n"), "modified scene");
            issue = SetupRules.Evaluate(Gather(new SampleScene(broken), Pipeline.Load())).Single(i => i.check == SetupCheck.LightEstimationNotRequested);
            Assert.That(issue.fix, Is.EqualTo(SetupFix.RequestLightEstimation));

            // And an occlusion manager that requests no depth: the depth tier's note says so.
            string depthMode = "\n  m_EnvironmentDepthMode: 1\n";
            Assert.That(text, Does.Contain(depthMode));
            broken = UnityYamlFile.Parse(text.Replace(depthMode, "\n  m_EnvironmentDepthMode: 0\n"), "modified scene");
            inputs = Gather(new SampleScene(broken), Pipeline.Load());
            Assert.That(inputs.waterDepthProblems, Is.EqualTo(SailingPlus.ARWater.AR.WaterDepthProblems.NotRequested));
            issue = SetupRules.Evaluate(inputs).Single(i => i.check == SetupCheck.DepthTier);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Info));
            Assert.That(issue.message, Does.Contain("Environment Depth Mode is Disabled"));
        }
    }
}
