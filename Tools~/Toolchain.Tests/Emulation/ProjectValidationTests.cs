using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Editor;
using SailingPlus.ARWater.Tools.Emulation;
using Unity.XR.CoreUtils.Editor;
using UnityEditor;
using UnityEditor.Build;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;
using static SailingPlus.ARWater.Tools.Tests.Emulation.AssetTestSupport;

namespace SailingPlus.ARWater.Tools.Tests.Emulation
{
    // The setup checker in XR Core Utils' Project Validation (Editor/Setup/ARWaterProjectValidation.cs), on the sample
    // scene loaded in Edit Mode: the package's [InitializeOnLoadMethod] registers its rules for Android as the Editor's
    // domain load runs it, the rules fail where the checker finds a warning or an error, their fix is the inspector's,
    // and an error stops an Android build.
    [NonParallelizable]
    public class ProjectValidationTests
    {
        AssetLoader _loader;
        AssetLoader.LoadedScene _scene;
        readonly HashSet<BuildValidationRule> _failures = new HashSet<BuildValidationRule>();

        [SetUp]
        public void SetUp()
        {
            Engine.isPlaying = false;
            BuildValidator.Reset();
            _loader = EmulatedPackage.NewLoader();
            _loader.InstallInEditor();
            GraphicsSettings.defaultRenderPipeline = _loader.LoadAsset<UniversalRenderPipelineAsset>("Samples~/ARWaterDemo/Settings/ARWaterDemo_URP.asset");
            _scene = _loader.LoadScene("Samples~/ARWaterDemo/Scenes/ARWaterDemo.unity");
            EditorLoad.Run(typeof(ARWaterProjectValidation).Assembly);
        }

        [TearDown]
        public void TearDown()
        {
            BuildValidator.Reset();
            Engine.Reset();
            AssetLoader.UninstallFromEditor();
        }

        List<BuildValidationRule> OurFailures()
        {
            BuildValidator.GetCurrentValidationIssues(_failures, BuildTargetGroup.Android);
            return _failures.Where(r => r.Category == ARWaterProjectValidation.Category).ToList();
        }

        static GameObject BackgroundPlane(AssetLoader.LoadedScene scene) => Child(scene.Find("AR Water"), "Background Plane");

        [Test]
        public void EveryCheckIsARuleForAndroidAndTheSampleAsShippedPassesThemAll()
        {
            List<BuildValidationRule> ours = BuildValidator.PlatformRules[BuildTargetGroup.Android].Where(r => r.Category == ARWaterProjectValidation.Category).ToList();
            Assert.That(ours, Has.Count.EqualTo(System.Enum.GetValues(typeof(SetupCheck)).Length));
            Assert.That(ours.All(r => r.SceneOnlyValidation), Is.True);
            Assert.That(OurFailures().Select(r => r.Message), Is.Empty);
        }

        // Planted: the plane on the Default layer (the AR camera would draw the camera image twice) is an error with
        // the inspector's message and fix; the fix clears it.
        [Test]
        public void ABrokenSetupFailsItsRuleAsAnErrorAndTheFixClearsIt()
        {
            BackgroundPlane(_scene).layer = 0;
            List<BuildValidationRule> failing = OurFailures();
            Assert.That(failing, Has.Count.EqualTo(1), string.Join("\n", failing.Select(r => r.Message)));
            BuildValidationRule rule = failing[0];
            Assert.That(rule.Error, Is.True);
            Assert.That(rule.Message, Does.Contain("The background plane is on the Default layer").And.Contain("'AR Water'"));
            Assert.That(rule.FixItAutomatic, Is.True);
            Assert.That(rule.FixItMessage, Is.EqualTo(SetupFixes.Label(SetupFix.CreateBackgroundLayer)));

            BuildValidator.FixIssues(failing);
            Assert.That(BackgroundPlane(_scene).layer, Is.EqualTo(LayerMask.NameToLayer("AR Water Background")));
            Assert.That(OurFailures(), Is.Empty);
        }

        [Test]
        public void AnAndroidBuildStopsOnAnErrorAndNoOtherBuildDoes()
        {
            Assert.DoesNotThrow(() => EditorLoad.PreprocessBuild(typeof(ARWaterProjectValidation).Assembly, BuildTargetGroup.Android), "the sample builds");
            BackgroundPlane(_scene).layer = 0;
            var failed = Assert.Throws<BuildFailedException>(() => EditorLoad.PreprocessBuild(typeof(ARWaterProjectValidation).Assembly, BuildTargetGroup.Android));
            Assert.That(failed.Message, Does.Contain("The background plane is on the Default layer"));
            Assert.DoesNotThrow(() => EditorLoad.PreprocessBuild(typeof(ARWaterProjectValidation).Assembly, BuildTargetGroup.Standalone));
        }

        // A Quality level with its own URP asset is checked with it: its renderer without the AR background is that
        // level's error, named, while the sample's own asset passes.
        [Test]
        public void EachQualityLevelIsCheckedWithItsOwnURPAsset()
        {
            var lowRenderer = ScriptableObject.CreateInstance<UniversalRendererData>();
            var low = UniversalRenderPipelineAsset.Create(lowRenderer);
            QualitySettings.SetLevels(new[] { "Low", "High" }, new RenderPipelineAsset[] { low, null });
            var findings = new List<ARWaterProjectValidation.Finding>();
            ARWaterProjectValidation.Evaluate(findings);
            var missing = findings.Where(f => f.issue.check == SetupCheck.MainRendererLacksARBackground).ToList();
            Assert.That(missing, Has.Count.EqualTo(1), string.Join("\n", findings.Select(f => f.Describe())));
            Assert.That(missing[0].levels, Is.EqualTo("'Low'"));
            Assert.That(missing[0].Describe(), Does.Contain("(Quality 'Low')"));
            Assert.That(OurFailures().Any(r => r.Error && r.Message.Contains("AR Background Renderer Feature")), Is.True);
        }
    }
}
