using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Editor;

namespace SailingPlus.ARWater.Tests
{
    // The setup checker's rules: each fires on its bad input and goes away when the input is fixed.
    public class SetupRulesTests
    {
        const int Water = 4;
        const int Background = 9;
        const string WaterWaves = "Packages/com.sailingplus.arwater/Textures/WaterWaves.png";

        // A complete, good AR setup: URP, AR session and background, a lean reflection renderer (index 1),
        // the background plane on its own layer left out by the AR camera, opaque texture on, a directional light
        // that an ARLightEstimation drives from the camera manager's Environmental HDR estimate.
        static SetupInputs Good() => new SetupInputs
        {
            universalPipeline = true,
            rendererCount = 2,
            hasMainCamera = true,
            mainRendererIndex = 0,
            mainRendererHasARBackground = true,
            mainCameraMask = ~(1 << Background),
            mainCameraOpaqueTexture = true,
            mainCameraDepthTexture = true,
            hasARSession = true,
            hasCameraBackground = true,
            hasCameraFeed = true,
            waterLayer = Water,
            refraction = true,
            planarReflection = true,
            reflectionRendererIndex = 1,
            reflectionRendererResolvedIndex = 1,
            reflectedLayers = 1,
            hasBackgroundPlane = true,
            backgroundLayer = Background,
            backgroundPlaneManagesMainCameraMask = true,
            hasDirectionalLight = true,
            normalMapImported = true,
            normalMapPath = WaterWaves,
            normalMapTextureType = UnityEditor.TextureImporterType.Default,
            normalMapSrgb = false,
            normalMapAndroidOverridden = true,
            normalMapAndroidFormat = UnityEditor.TextureImporterFormat.ASTC_4x4,
            hasLightEstimation = true,
            lightEstimationHasCameraManager = true,
            requestedLightEstimation = UnityEngine.XR.ARFoundation.LightEstimation.MainLightDirection
                | UnityEngine.XR.ARFoundation.LightEstimation.MainLightIntensity | UnityEngine.XR.ARFoundation.LightEstimation.AmbientSphericalHarmonics,
        };

        static SetupIssue[] Issues(SetupInputs s) => SetupRules.Evaluate(s).ToArray();

        static SetupIssue Single(SetupInputs s, SetupCheck check)
        {
            SetupIssue[] found = Issues(s).Where(i => i.check == check).ToArray();
            Assert.That(found, Has.Length.EqualTo(1), check.ToString());
            return found[0];
        }

        [TestCase(SetupFix.CreateReflectionRenderer, ExpectedResult = true)]
        [TestCase(SetupFix.AddARBackgroundFeature, ExpectedResult = true)]
        [TestCase(SetupFix.CreateBackgroundLayer, ExpectedResult = true)]
        [TestCase(SetupFix.EnableOpaqueTexture, ExpectedResult = false)]
        [TestCase(SetupFix.AddCameraFeed, ExpectedResult = false)]
        // object: SetupFix is internal and NUnit's test methods are public.
        public bool FixesThatCreateAssetsEndTheInspectorPass(object fix) => SetupFixes.CreatesAssets((SetupFix)fix);

        [TestCase(new[] { 2, 1 }, ExpectedResult = 2)]
        [TestCase(new[] { 1, 3, 2 }, ExpectedResult = 3)]
        [TestCase(new[] { 1 }, ExpectedResult = 1)]
        public int AReflectionRendererForEveryLevelGoesPastTheLongestList(int[] lengths) => SetupRules.SharedRendererIndex(lengths);

        [Test]
        public void AQualityLevelWithFewerRenderersThanTheReflectionsIndexIsWarnedAbout()
        {
            SetupInputs s = Good();
            s.fewestRenderersOfAnyLevel = 1;
            s.fewestRenderersLevel = "Low";
            SetupIssue issue = Single(s, SetupCheck.ReflectionRendererIndexInvalid);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(issue.message, Does.Contain("'Low' (1 renderers)"));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.CreateReflectionRenderer));
            s.fewestRenderersOfAnyLevel = 2;
            Assert.That(Issues(s).Where(i => i.check == SetupCheck.ReflectionRendererIndexInvalid), Is.Empty, "every level has renderer 1");
        }

        [Test]
        public void OtherObjectsOnTheBackgroundLayerAreNamed()
        {
            SetupInputs s = Good();
            s.backgroundLayerSharedWith = "'Sign' and 'Lamp'";
            SetupIssue issue = Single(s, SetupCheck.BackgroundLayerShared);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(issue.message, Does.Contain("('Sign' and 'Lamp')"));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.CreateBackgroundLayer));
        }

        [Test]
        public void AGoodSetupHasNoWarningsOrErrors()
        {
            SetupIssue[] issues = Issues(Good());
            Assert.That(issues.Where(i => i.severity != SetupSeverity.Info), Is.Empty);
            Assert.That(issues.Select(i => i.check), Is.EquivalentTo(new[] { SetupCheck.RefractionUsesOpaqueTexture }));
        }

        [Test]
        public void UrpNotActiveIsAnErrorWithAFixAndSkipsTheRendererChecks()
        {
            SetupInputs s = Good();
            s.universalPipeline = false;
            s.mainRendererHasARBackground = false;
            s.reflectionRendererIndex = 5;
            SetupIssue issue = Single(s, SetupCheck.PipelineNotUniversal);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Error));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.OpenGraphicsSettings));
            Assert.That(Issues(s).Any(i => i.check == SetupCheck.MainRendererLacksARBackground || i.check == SetupCheck.ReflectionRendererIndexInvalid), Is.False);
        }

        [Test]
        public void TheMainRendererNeedsTheARBackgroundFeature()
        {
            SetupInputs s = Good();
            s.mainRendererHasARBackground = false;
            SetupIssue issue = Single(s, SetupCheck.MainRendererLacksARBackground);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Error));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.AddARBackgroundFeature));
        }

        [Test]
        public void AReflectionRendererIndexOutOfRangeIsAnError()
        {
            SetupInputs s = Good();
            s.reflectionRendererIndex = 2;
            Assert.That(Single(s, SetupCheck.ReflectionRendererIndexInvalid).fix, Is.EqualTo(SetupFix.CreateReflectionRenderer));
        }

        [Test]
        public void AReflectionOnTheMainRendererSuggestsALeanOne()
        {
            SetupInputs s = Good();
            s.reflectionRendererIndex = -1;
            s.reflectionRendererResolvedIndex = 0;
            SetupIssue issue = Single(s, SetupCheck.ReflectionRendererIsMainRenderer);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Info));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.CreateReflectionRenderer));
        }

        [Test]
        public void SsaoOnTheReflectionRendererIsAWarning()
        {
            SetupInputs s = Good();
            s.reflectionRendererHasScreenSpaceAmbientOcclusion = true;
            Assert.That(Single(s, SetupCheck.ReflectionRendererHasScreenSpaceAmbientOcclusion).severity, Is.EqualTo(SetupSeverity.Warning));
        }

        [Test]
        public void AnARBackgroundFeatureOnTheReflectionRendererIsReported()
        {
            SetupInputs s = Good();
            s.reflectionRendererHasARBackground = true;
            Assert.That(Single(s, SetupCheck.ReflectionRendererHasARBackground).fix, Is.EqualTo(SetupFix.CreateReflectionRenderer));
        }

        [Test]
        public void RendererChecksOnlyMatterForPlanarReflection()
        {
            SetupInputs s = Good();
            s.planarReflection = false;
            s.reflectionRendererIndex = 9;
            s.backgroundLayer = 0;
            Assert.That(Issues(s).Any(i => i.check == SetupCheck.ReflectionRendererIndexInvalid || i.check == SetupCheck.BackgroundLayerIsDefault), Is.False);
        }

        [Test]
        public void TheBackgroundPlaneNeedsALayerOfItsOwn()
        {
            SetupInputs s = Good();
            s.backgroundLayer = 0;
            Assert.That(Single(s, SetupCheck.BackgroundLayerIsDefault).fix, Is.EqualTo(SetupFix.CreateBackgroundLayer));
            s.backgroundLayer = Water;
            Assert.That(Single(s, SetupCheck.BackgroundLayerIsWaterLayer).fix, Is.EqualTo(SetupFix.CreateBackgroundLayer));
        }

        [Test]
        public void AMainCameraDrawingTheBackgroundLayerIsAWarningUnlessTheComponentManagesIt()
        {
            SetupInputs s = Good();
            s.mainCameraMask = ~0;
            s.backgroundPlaneManagesMainCameraMask = false;
            SetupIssue issue = Single(s, SetupCheck.MainCameraDrawsBackgroundLayer);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.RemoveBackgroundLayerFromMainCamera));
            s.backgroundPlaneManagesMainCameraMask = true;
            Assert.That(Single(s, SetupCheck.MainCameraDrawsBackgroundLayer).severity, Is.EqualTo(SetupSeverity.Info));
        }

        [Test]
        public void WithoutTheOpaqueTextureRefractionUsesTheFeedAndSaysWhatThatMeans()
        {
            SetupInputs s = Good();
            s.mainCameraOpaqueTexture = false;
            SetupIssue issue = Single(s, SetupCheck.RefractionUsesCameraFeed);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Info));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.EnableOpaqueTexture));
            Assert.That(issue.message, Does.Contain("boats"));
        }

        [Test]
        public void WithoutTheDepthTextureTheCheckerSaysRefractionMayShowObjectsInFront()
        {
            SetupInputs s = Good();
            s.mainCameraDepthTexture = false;
            SetupIssue issue = Single(s, SetupCheck.RefractionWithoutDepthTexture);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Info));
            Assert.That(issue.message, Does.Contain("Depth Texture is off").And.Contain("in front of the water"));
            s.refraction = false;
            Assert.That(Issues(s).Select(i => i.check), Has.No.Member(SetupCheck.RefractionWithoutDepthTexture), "no refraction, nothing lost");
            s.refraction = true;
            s.mainCameraDepthTexture = true;
            Assert.That(Issues(s).Select(i => i.check), Has.No.Member(SetupCheck.RefractionWithoutDepthTexture));
        }

        [Test]
        public void WithNeitherOpaqueTextureNorFeedRefractionHasNoSource()
        {
            SetupInputs s = Good();
            s.mainCameraOpaqueTexture = false;
            s.hasCameraFeed = false;
            SetupIssue issue = Single(s, SetupCheck.RefractionHasNoSource);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.AddCameraFeed));
            Assert.That(Single(s, SetupCheck.NoCameraFeed).fix, Is.EqualTo(SetupFix.AddCameraFeed));
        }

        [Test]
        public void MissingARPartsAreWarnings()
        {
            SetupInputs s = Good();
            s.hasARSession = false;
            s.hasCameraBackground = false;
            Assert.That(Single(s, SetupCheck.NoARSession).severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(Single(s, SetupCheck.NoCameraBackground).severity, Is.EqualTo(SetupSeverity.Warning));
            s.hasMainCamera = false;
            Assert.That(Single(s, SetupCheck.NoMainCamera).severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(Issues(s).Any(i => i.check == SetupCheck.NoCameraBackground), Is.False);
        }

        [Test]
        public void WithoutABackgroundPlaneTheReflectionShowsOnlyVirtualObjects()
        {
            SetupInputs s = Good();
            s.hasBackgroundPlane = false;
            Assert.That(Single(s, SetupCheck.NoBackgroundPlane).severity, Is.EqualTo(SetupSeverity.Info));
        }

        [Test]
        public void NoDirectionalLightMeansNoGlintAndNoCausticsAndIsAWarning()
        {
            SetupInputs s = Good();
            s.hasDirectionalLight = false;
            SetupIssue issue = Single(s, SetupCheck.NoDirectionalLight);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(issue.message, Does.Contain("glint").And.Contain("caustics"));
        }

        // The water reads RG as slopes and B as caustics: a Normal map import (B lost, DXT5nm's AG) or an sRGB one
        // (data decoded as colour) is a warning that names the texture and says what to set.
        [Test]
        public void ANormalMapImportedAsANormalMapIsAWarningThatSaysWhatToSet()
        {
            SetupInputs s = Good();
            Assert.That(Issues(s).Any(i => i.check == SetupCheck.NormalMapImport), Is.False, "Default, linear: the package's own import");
            s.normalMapPath = "Assets/MyRipples.png";
            s.normalMapTextureType = UnityEditor.TextureImporterType.NormalMap;
            SetupIssue issue = Single(s, SetupCheck.NormalMapImport);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.None));
            Assert.That(issue.message, Is.EqualTo("The water's normal map (Assets/MyRipples.png) is imported as a Normal map: the water reads the ripples' slopes from RG and its caustics from B (Textures/WaterWaves.png's layout). Set Texture Type to Default and turn sRGB off, or use the package's Textures/WaterWaves.png."));
            // Whatever its sRGB box says (Unity samples a normal map linear), the type is what is wrong.
            s.normalMapSrgb = true;
            Assert.That(Single(s, SetupCheck.NormalMapImport).message, Does.Contain("imported as a Normal map:"));
        }

        // Every Texture Type but Default prepares the texels for another use: one channel, a lightmap's encoding, no
        // mipmaps, a light's cookie. Each is a warning that names the type.
        [TestCase(UnityEditor.TextureImporterType.SingleChannel, "Single Channel")]
        [TestCase(UnityEditor.TextureImporterType.Lightmap, "Lightmap")]
        [TestCase(UnityEditor.TextureImporterType.DirectionalLightmap, "Directional Lightmap")]
        [TestCase(UnityEditor.TextureImporterType.Shadowmask, "Shadowmask")]
        [TestCase(UnityEditor.TextureImporterType.Sprite, "Sprite (2D and UI)")]
        [TestCase(UnityEditor.TextureImporterType.GUI, "Editor GUI and Legacy GUI")]
        [TestCase(UnityEditor.TextureImporterType.Cursor, "Cursor")]
        [TestCase(UnityEditor.TextureImporterType.Cookie, "Cookie")]
        public void ANormalMapOfAnyOtherTextureTypeIsAWarningThatNamesIt(UnityEditor.TextureImporterType type, string label)
        {
            SetupInputs s = Good();
            s.normalMapPath = "Assets/MyRipples.png";
            s.normalMapTextureType = type;
            SetupIssue issue = Single(s, SetupCheck.NormalMapImport);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(issue.message, Does.StartWith("The water's normal map (Assets/MyRipples.png) is imported as " + label + ", which Unity prepares for that use")
                .And.EndWith("Set Texture Type to Default and turn sRGB off, or use the package's Textures/WaterWaves.png."));
        }

        [Test]
        public void ANormalMapImportedWithSrgbOnIsAWarning()
        {
            SetupInputs s = Good();
            s.normalMapPath = "Assets/MyRipples.png";
            s.normalMapSrgb = true;
            SetupIssue issue = Single(s, SetupCheck.NormalMapImport);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(issue.message, Does.StartWith("The water's normal map (Assets/MyRipples.png) is imported with sRGB on")
                .And.EndWith("Set Texture Type to Default and turn sRGB off, or use the package's Textures/WaterWaves.png."));
        }

        // Android's automatic compression (ASTC 6x6 with ASTC) or a coarser override frays the caustic lines: a note that
        // says what to set. ASTC 4x4 (the package's own) and uncompressed formats keep the detail.
        [Test]
        public void ANormalMapAndroidCompressesCoarselyIsANoteThatSaysWhatToSet()
        {
            SetupInputs s = Good();
            Assert.That(Issues(s).Any(i => i.check == SetupCheck.NormalMapCompression), Is.False, "ASTC 4x4, the package's own");
            s.normalMapPath = "Assets/MyRipples.png";
            s.normalMapAndroidOverridden = false;
            s.normalMapAndroidFormat = UnityEditor.TextureImporterFormat.Automatic;
            SetupIssue issue = Single(s, SetupCheck.NormalMapCompression);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Info));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.None));
            Assert.That(issue.message, Is.EqualTo("The water's normal map (Assets/MyRipples.png) takes Android's automatic compression (ASTC 6x6 where Player Settings choose ASTC), which frays its thin caustic lines and blurs its ripples. Override Android's format to ASTC 4x4, as Textures/WaterWaves.png does."));

            s.normalMapAndroidOverridden = true;
            foreach (var coarse in new[] { UnityEditor.TextureImporterFormat.ASTC_6x6, UnityEditor.TextureImporterFormat.ASTC_8x8, UnityEditor.TextureImporterFormat.ETC2_RGB4 })
            {
                s.normalMapAndroidFormat = coarse;
                Assert.That(Single(s, SetupCheck.NormalMapCompression).message, Does.StartWith("The water's normal map (Assets/MyRipples.png) compresses to " + coarse + " on Android, which frays"));
            }
            foreach (var fine in new[] { UnityEditor.TextureImporterFormat.ASTC_4x4, UnityEditor.TextureImporterFormat.RGBA32, UnityEditor.TextureImporterFormat.RGB24 })
            {
                s.normalMapAndroidFormat = fine;
                Assert.That(Issues(s).Any(i => i.check == SetupCheck.NormalMapCompression), Is.False, fine.ToString());
            }
            // Overridden with Automatic: Android's automatic format still.
            s.normalMapAndroidFormat = UnityEditor.TextureImporterFormat.Automatic;
            Assert.That(Single(s, SetupCheck.NormalMapCompression).message, Does.Contain("takes Android's automatic compression"));
        }

        // No texture, or one no TextureImporter made (a render texture, a texture built by script): nothing to check,
        // whatever the other fields hold.
        [Test]
        public void ANormalMapNotImportedFromAnImageHasNoImportIssue()
        {
            SetupInputs s = Good();
            s.normalMapImported = false;
            s.normalMapPath = "";
            s.normalMapTextureType = UnityEditor.TextureImporterType.NormalMap;
            s.normalMapSrgb = true;
            s.normalMapAndroidOverridden = false;
            Assert.That(Issues(s).Any(i => i.check == SetupCheck.NormalMapImport || i.check == SetupCheck.NormalMapCompression), Is.False);
        }

        [Test]
        public void ALightEstimationWhoseCameraManagerRequestsNothingIsANoteWithAFix()
        {
            SetupInputs s = Good();
            s.requestedLightEstimation = UnityEngine.XR.ARFoundation.LightEstimation.None;
            SetupIssue issue = Single(s, SetupCheck.LightEstimationNotRequested);
            Assert.That(issue.severity, Is.EqualTo(SetupSeverity.Info));
            Assert.That(issue.fix, Is.EqualTo(SetupFix.RequestLightEstimation));
            // Any request is enough; no ARLightEstimation, no note.
            s.requestedLightEstimation = UnityEngine.XR.ARFoundation.LightEstimation.AmbientIntensity;
            Assert.That(Issues(s).Any(i => i.check == SetupCheck.LightEstimationNotRequested), Is.False);
            s.requestedLightEstimation = UnityEngine.XR.ARFoundation.LightEstimation.None;
            s.hasLightEstimation = false;
            Assert.That(Issues(s).Any(i => i.check == SetupCheck.LightEstimationNotRequested), Is.False);
        }

        [Test]
        public void ALightEstimationWithoutACameraManagerIsAWarningInsteadOfTheNote()
        {
            SetupInputs s = Good();
            s.lightEstimationHasCameraManager = false;
            s.requestedLightEstimation = UnityEngine.XR.ARFoundation.LightEstimation.None;
            Assert.That(Single(s, SetupCheck.LightEstimationWithoutCameraManager).severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(Issues(s).Any(i => i.check == SetupCheck.LightEstimationNotRequested), Is.False);
        }

        [Test]
        public void EvaluateReusesTheListItIsGiven()
        {
            var list = new System.Collections.Generic.List<SetupIssue> { new SetupIssue(SetupCheck.NoARSession, SetupSeverity.Error, "stale", SetupFix.None) };
            SetupRules.Evaluate(Good(), list);
            Assert.That(list.Any(i => i.message == "stale"), Is.False);
        }

        // The optional depth tier: information only, and nothing at all without an ARWaterDepth.
        [Test]
        public void TheDepthTierIsReportedAsInformationOnlyWhereThereIsAnARWaterDepth()
        {
            SetupInputs s = Good();
            s.waterDepthProblems = SailingPlus.ARWater.AR.WaterDepthProblems.NoOcclusionManager;
            Assert.That(Issues(s).Select(i => i.check), Has.None.EqualTo(SetupCheck.DepthTier), "no ARWaterDepth: the paper's water, nothing to say");

            s.hasWaterDepth = true;
            s.waterDepthProblems = SailingPlus.ARWater.AR.WaterDepthProblems.None;
            SetupIssue ready = Single(s, SetupCheck.DepthTier);
            Assert.That(ready.severity, Is.EqualTo(SetupSeverity.Info));
            Assert.That(ready.message, Does.StartWith("Depth tier set up"));

            s.waterDepthProblems = SailingPlus.ARWater.AR.WaterDepthProblems.DepthCopyAfterTransparents | SailingPlus.ARWater.AR.WaterDepthProblems.Msaa;
            SetupIssue copy = Single(s, SetupCheck.DepthTier);
            Assert.That(copy.severity, Is.EqualTo(SetupSeverity.Info));
            Assert.That(copy.message, Does.Contain("After Transparents").And.Contain("MSAA").And.Not.Contain("\n"));

            s.waterDepthProblems = SailingPlus.ARWater.AR.WaterDepthProblems.NoOcclusionManager | SailingPlus.ARWater.AR.WaterDepthProblems.NoCameraBackground
                                   | SailingPlus.ARWater.AR.WaterDepthProblems.Msaa;
            SetupIssue missing = Single(s, SetupCheck.DepthTier);
            Assert.That(missing.message, Does.Contain("No AROcclusionManager").And.Not.Contain("MSAA"), "the first missing piece");
            Assert.That(Issues(s).Where(i => i.severity != SetupSeverity.Info), Is.Empty);

            s.waterDepthProblems = SailingPlus.ARWater.AR.WaterDepthProblems.NoCameraBackground;
            Assert.That(Single(s, SetupCheck.DepthTier).message, Does.StartWith("Depth tier set up"), "a missing camera background is its own warning");
        }

        // The Editor's view of a camera as a phone with depth would run it: only the setup can make problems.
        [TestCase(UnityEngine.XR.ARFoundation.CameraBackgroundRenderingMode.Any, SailingPlus.ARWater.AR.WaterDepthProblems.None)]
        [TestCase(UnityEngine.XR.ARFoundation.CameraBackgroundRenderingMode.BeforeOpaques, SailingPlus.ARWater.AR.WaterDepthProblems.None)]
        [TestCase(UnityEngine.XR.ARFoundation.CameraBackgroundRenderingMode.AfterOpaques, SailingPlus.ARWater.AR.WaterDepthProblems.BackgroundAfterOpaques)]
        public void TheSetupIsJudgedAsOnAPhoneWithDepth(UnityEngine.XR.ARFoundation.CameraBackgroundRenderingMode mode, SailingPlus.ARWater.AR.WaterDepthProblems expected)
        {
            var setup = new SailingPlus.ARWater.AR.WaterDepthInputs
            {
                hasOcclusionManager = true, occlusionManagerEnabled = true,
                requestedMode = UnityEngine.XR.ARSubsystems.EnvironmentDepthMode.Fastest,
                backgroundRendering = true, depthTexture = true, rendererKnown = true,
                copyDepthMode = UnityEngine.Rendering.Universal.CopyDepthMode.AfterOpaques,
            };
            var phone = SailingPlus.ARWater.AR.WaterDepthRules.OnAPhoneWithDepth(setup, mode);
            Assert.That(SailingPlus.ARWater.AR.WaterDepthRules.Check(phone), Is.EqualTo(expected));
            setup.requestedMode = UnityEngine.XR.ARSubsystems.EnvironmentDepthMode.Disabled;
            Assert.That(SailingPlus.ARWater.AR.WaterDepthRules.Check(SailingPlus.ARWater.AR.WaterDepthRules.OnAPhoneWithDepth(setup, mode)),
                Is.EqualTo(SailingPlus.ARWater.AR.WaterDepthProblems.NotRequested | expected));
            setup.backgroundRendering = false;
            Assert.That(SailingPlus.ARWater.AR.WaterDepthRules.OnAPhoneWithDepth(setup, mode).renderingMode,
                Is.EqualTo(UnityEngine.XR.ARSubsystems.XRCameraBackgroundRenderingMode.None));
        }
    }
}
