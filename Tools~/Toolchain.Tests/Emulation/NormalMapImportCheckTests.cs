using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Editor;
using SailingPlus.ARWater.Tools.Emulation;
using SailingPlus.ARWater.Tools.Textures;
using Unity.XR.CoreUtils.Editor;
using UnityEditor;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;

namespace SailingPlus.ARWater.Tools.Tests.Emulation
{
    // The setup checker's normal-map import check (SetupContext reads the water's _NormalMap importer, SetupRules
    // judges it) through the emulated Editor: AssetImporter.GetAtPath gives a texture's TextureImporter as its .meta
    // sets it up. The package's own texture passes; a copy whose .meta Unity would write for a Normal map import, or for
    // an sRGB one, in a package of its own (a temporary folder), is warned about.
    [NonParallelizable]
    public class NormalMapImportCheckTests
    {
        const string WaterWaves = AssetLoader.PackagePrefix + "Textures/WaterWaves.png";
        string _root;

        [TearDown]
        public void TearDown()
        {
            BuildValidator.Reset();
            Engine.Reset();
            AssetLoader.UninstallFromEditor();
            if (_root != null) Directory.Delete(_root, true);
            _root = null;
        }

        static SetupInputs Gather(WaterSurface water) => SetupContext.Gather(water, null).inputs;

        static SetupIssue[] ImportIssues(SetupInputs inputs) => SetupRules.Evaluate(inputs).Where(i => i.check == SetupCheck.NormalMapImport).ToArray();

        [Test]
        public void TheImporterOfAPathFollowsItsMetaFile()
        {
            EmulatedPackage.NewLoader().InstallInEditor();
            var texture = AssetImporter.GetAtPath(WaterWaves) as TextureImporter;
            Assert.That(texture, Is.Not.Null);
            Assert.That(texture.assetPath, Is.EqualTo(WaterWaves));
            Assert.That(texture.textureType, Is.EqualTo(TextureImporterType.Default));
            Assert.That(texture.sRGBTexture, Is.False);
            Assert.That(AssetImporter.GetAtPath(WaterWaves), Is.SameAs(texture), "one importer per path");
            Assert.That(AssetImporter.GetAtPath(AssetLoader.PackagePrefix + "Materials/ARWater_Water.mat"), Is.Not.Null.And.Not.InstanceOf<TextureImporter>());
            Assert.That(AssetImporter.GetAtPath(AssetLoader.PackagePrefix + "Textures/NoSuchTexture.png"), Is.Null);
            Assert.That(AssetImporter.GetAtPath(""), Is.Null);
        }

        // Each platform entry of the .meta: the package's normal map overrides Android to ASTC 4x4, the flow map does not.
        [Test]
        public void ThePlatformSettingsFollowTheMetaFile()
        {
            EmulatedPackage.NewLoader().InstallInEditor();
            var waves = (TextureImporter)AssetImporter.GetAtPath(WaterWaves);
            Assert.That(waves.GetPlatformTextureSettings("Android", out int size, out TextureImporterFormat format), Is.True);
            Assert.That((size, format), Is.EqualTo((2048, TextureImporterFormat.ASTC_4x4)));
            Assert.That(waves.GetPlatformTextureSettings("iPhone", out _, out TextureImporterFormat none), Is.False, "no entry");
            Assert.That(none, Is.EqualTo(TextureImporterFormat.Automatic));
            var flow = (TextureImporter)AssetImporter.GetAtPath(AssetLoader.PackagePrefix + "Textures/FlowMap.png");
            Assert.That(flow.GetPlatformTextureSettings("Android", out _, out TextureImporterFormat automatic), Is.False, "an entry, not overridden");
            Assert.That(automatic, Is.EqualTo(TextureImporterFormat.Automatic));
        }

        [Test]
        public void TheSamplesWaterWithThePackagesNormalMapHasNoImportIssue()
        {
            Engine.isPlaying = false;
            AssetLoader loader = EmulatedPackage.NewLoader();
            loader.InstallInEditor();
            GameObject water = loader.LoadScene("Samples~/ARWaterDemo/Scenes/ARWaterDemo.unity").Find("AR Water");
            SetupInputs inputs = Gather(water.GetComponent<WaterSurface>());
            Assert.That(inputs.normalMapImported, Is.True);
            Assert.That(inputs.normalMapPath, Is.EqualTo(WaterWaves));
            Assert.That(inputs.normalMapTextureType, Is.EqualTo(TextureImporterType.Default));
            Assert.That(inputs.normalMapSrgb, Is.False);
            Assert.That(ImportIssues(inputs), Is.Empty);
            Assert.That((inputs.normalMapAndroidOverridden, inputs.normalMapAndroidFormat), Is.EqualTo((true, TextureImporterFormat.ASTC_4x4)));
            Assert.That(SetupRules.Evaluate(inputs).Where(i => i.check == SetupCheck.NormalMapCompression), Is.Empty);
        }

        // A copy with Unity's defaults for Android (no override) gets the note.
        [Test]
        public void ATextureWithAndroidsAutomaticCompressionGetsANote()
        {
            Texture2D texture = ImportedCopy(TextureImportSettings.LinearData(clamp: false));
            SetupInputs inputs = Gather(WaterWith(texture));
            Assert.That(inputs.normalMapAndroidOverridden, Is.False);
            Assert.That(ImportIssues(inputs), Is.Empty, "the import itself is right");
            SetupIssue note = SetupRules.Evaluate(inputs).Single(i => i.check == SetupCheck.NormalMapCompression);
            Assert.That(note.severity, Is.EqualTo(SetupSeverity.Info));
            Assert.That(note.message, Does.StartWith("The water's normal map (" + AssetLoader.PackagePrefix + "Textures/MyRipples.png) takes Android's automatic compression"));
        }

        // The package's texture under another name, with the .meta Unity writes for `settings`, loaded through a loader
        // of that folder, which the emulated Editor's AssetDatabase then reads.
        Texture2D ImportedCopy(TextureImportSettings settings)
        {
            _root = Path.Combine(Path.GetTempPath(), "arwater-normalmap-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(Path.Combine(_root, "Textures"));
            string png = Path.Combine(_root, "Textures", "MyRipples.png");
            File.Copy(Path.Combine(RepoPaths.Root, "Textures", "WaterWaves.png"), png);
            File.WriteAllText(png + ".meta", TextureMeta.Contents("0123456789abcdef0123456789abcdef", settings));
            var loader = new AssetLoader(EmulatedPackage.Assemblies, _root);
            loader.InstallInEditor();
            return loader.LoadAsset<Texture2D>("Textures/MyRipples.png");
        }

        // A water whose material (a copy of the package's) samples `normalMap`.
        static WaterSurface WaterWith(Texture normalMap)
        {
            Engine.isPlaying = false;
            var material = new Material(EmulatedPackage.NewLoader().LoadAsset<Material>("Materials/ARWater_Water.mat"));
            material.SetTexture("_NormalMap", normalMap);
            var go = new GameObject("My Water");
            var water = go.AddComponent<WaterSurface>();
            water.material = material;
            return water;
        }

        [Test]
        public void ATextureImportedAsANormalMapIsWarnedAbout()
        {
            Texture2D texture = ImportedCopy(TextureImportSettings.NormalMap());
            SetupInputs inputs = Gather(WaterWith(texture));
            Assert.That(inputs.normalMapImported, Is.True);
            Assert.That(inputs.normalMapTextureType, Is.EqualTo(TextureImporterType.NormalMap));
            SetupIssue[] issues = ImportIssues(inputs);
            Assert.That(issues, Has.Length.EqualTo(1));
            Assert.That(issues[0].severity, Is.EqualTo(SetupSeverity.Warning));
            Assert.That(issues[0].message, Does.StartWith("The water's normal map (" + AssetLoader.PackagePrefix + "Textures/MyRipples.png) is imported as a Normal map:"));
        }

        [Test]
        public void ATextureImportedWithSrgbOnIsWarnedAbout()
        {
            Texture2D texture = ImportedCopy(new TextureImportSettings { TextureType = TextureMeta.TypeDefault, SRgb = true });
            SetupInputs inputs = Gather(WaterWith(texture));
            Assert.That(inputs.normalMapSrgb, Is.True);
            Assert.That(ImportIssues(inputs).Single().message, Does.Contain("is imported with sRGB on"));
        }

        // In Project Validation it is the sample water's warning, not an error (it does not stop a build), with no fix.
        [Test]
        public void ProjectValidationListsItAsTheWatersWarning()
        {
            Engine.isPlaying = false;
            BuildValidator.Reset();
            AssetLoader package = EmulatedPackage.NewLoader();
            GraphicsSettings.defaultRenderPipeline = package.LoadAsset<UniversalRenderPipelineAsset>("Samples~/ARWaterDemo/Settings/ARWaterDemo_URP.asset");
            GameObject water = package.LoadScene("Samples~/ARWaterDemo/Scenes/ARWaterDemo.unity").Find("AR Water");
            EditorLoad.Run(typeof(ARWaterProjectValidation).Assembly);
            var material = new Material(package.LoadAsset<Material>("Materials/ARWater_Water.mat"));
            material.SetTexture("_NormalMap", ImportedCopy(TextureImportSettings.NormalMap()));
            water.GetComponent<WaterSurface>().material = material;

            var failures = new System.Collections.Generic.HashSet<BuildValidationRule>();
            BuildValidator.GetCurrentValidationIssues(failures, BuildTargetGroup.Android);
            BuildValidationRule[] ours = failures.Where(r => r.Category == ARWaterProjectValidation.Category).ToArray();
            Assert.That(ours, Has.Length.EqualTo(1), string.Join("\n", ours.Select(r => r.Message)));
            Assert.That(ours[0].Message, Does.StartWith("'AR Water': The water's normal map (").And.Contain("is imported as a Normal map"));
            Assert.That(ours[0].Error, Is.False);
            Assert.That(ours[0].FixItAutomatic, Is.False);
        }

        // A texture made by script has no importer: nothing to check.
        [Test]
        public void ATextureMadeByScriptHasNoImportIssue()
        {
            EmulatedPackage.NewLoader().InstallInEditor();
            SetupInputs inputs = Gather(WaterWith(new Texture2D(4, 4)));
            Assert.That(inputs.normalMapImported, Is.False);
            Assert.That(ImportIssues(inputs), Is.Empty);
        }
    }
}
