using System;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Emulation;
using UnityEditor;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;
using static SailingPlus.ARWater.Tools.Tests.Emulation.AssetTestSupport;

namespace SailingPlus.ARWater.Tools.Tests.Emulation
{
    // The package's setup fixes (Editor/SetupFixes.cs) on the sample scene loaded in Edit Mode: they go through
    // Undo, SetDirty and the Tag Manager's SerializedObject. (SetupContext.Gather, which reads the scene for the checks,
    // runs emulated too: ARWaterProjectValidation's and NormalMapImportCheckTests' tests go through it.)
    [NonParallelizable]
    public class EditorSetupFixTests
    {
        AssetLoader _loader;
        AssetLoader.LoadedScene _scene;
        object _context;

        [SetUp]
        public void SetUp()
        {
            Engine.isPlaying = false;
            _loader = EmulatedPackage.NewLoader();
            _loader.InstallInEditor();
            GraphicsSettings.defaultRenderPipeline = _loader.LoadAsset<UniversalRenderPipelineAsset>("Samples~/ARWaterDemo/Settings/ARWaterDemo_URP.asset");
            _scene = _loader.LoadScene("Samples~/ARWaterDemo/Scenes/ARWaterDemo.unity");
            _context = Context();
        }

        [TearDown]
        public void TearDown()
        {
            Engine.Reset();
            AssetLoader.UninstallFromEditor();
        }

        object Context()
        {
            object context = Activator.CreateInstance(PackageType("SetupContext"));
            Type type = context.GetType();
            GameObject water = _scene.Find("AR Water");
            Camera camera = Camera.main;
            type.GetField("water").SetValue(context, Component(water, "WaterSurface"));
            type.GetField("backgroundPlane").SetValue(context, Component(Child(water, "Background Plane"), "BackgroundPlane"));
            type.GetField("mainCamera").SetValue(context, camera);
            type.GetField("mainCameraData").SetValue(context, camera.GetComponent<UniversalAdditionalCameraData>());
            type.GetField("pipeline").SetValue(context, GraphicsSettings.defaultRenderPipeline);
            return context;
        }

        void Apply(string fix) => PackageType("SetupFixes").GetMethod("Apply").Invoke(null, new[] { Enum.Parse(PackageType("SetupFix"), fix), _context });

        [Test]
        public void TheBackgroundLayerFixNamesTheLayerAndCanBeUndone()
        {
            Camera camera = Camera.main;
            camera.cullingMask = -1;
            Apply("CreateBackgroundLayer");
            Assert.That(LayerMask.NameToLayer("AR Water Background"), Is.EqualTo(8));
            Assert.That(camera.cullingMask & (1 << 8), Is.EqualTo(0), "the AR camera stops drawing the plane's layer");
            Undo.PerformUndo();
            Assert.That(camera.cullingMask, Is.EqualTo(-1));
        }

        // The reflection has one renderer index for every Quality level: the fix puts its renderer at the same index in
        // each level's URP asset, filling a shorter list with that asset's default renderer first.
        [Test]
        public void TheReflectionRendererFixServesEveryQualityLevel()
        {
            Assert.That(AssetDatabase.CopyAsset("Packages/com.sailingplus.arwater/Samples~/ARWaterDemo/Settings/ARWaterDemo_URP.asset", "Assets/High.asset"), Is.True);
            var high = AssetDatabase.LoadAssetAtPath<UniversalRenderPipelineAsset>("Assets/High.asset");
            var lowRenderer = ScriptableObject.CreateInstance<UniversalRendererData>();
            AssetDatabase.CreateAsset(lowRenderer, "Assets/Low Renderer.asset");
            var low = UniversalRenderPipelineAsset.Create(lowRenderer);
            AssetDatabase.CreateAsset(low, "Assets/Low.asset");
            QualitySettings.SetLevels(new[] { "Low", "High" }, new RenderPipelineAsset[] { low, high });
            QualitySettings.SetQualityLevel(1);
            int highCount = high.rendererDataList.Length;
            Assert.That(low.rendererDataList.Length, Is.EqualTo(1));
            object reflection = Component(_scene.Find("AR Water"), "PlanarReflection");
            _context.GetType().GetField("reflection").SetValue(_context, reflection);
            _context.GetType().GetField("pipeline").SetValue(_context, high);

            Apply("CreateReflectionRenderer");

            int index = (int)reflection.GetType().GetProperty("rendererIndex").GetValue(reflection);
            Assert.That(index, Is.EqualTo(highCount));
            Assert.That(high.rendererDataList.Length, Is.EqualTo(highCount + 1));
            Assert.That(low.rendererDataList.Length, Is.EqualTo(highCount + 1));
            Assert.That(low.rendererDataList[index], Is.SameAs(high.rendererDataList[index]), "the same reflection renderer in both");
            for (int i = 1; i < index; i++) Assert.That(low.rendererDataList[i], Is.SameAs(lowRenderer), "filled with the level's default renderer");
        }

        [Test]
        public void TheOpaqueTextureFixIsUndoable()
        {
            var pipeline = (UniversalRenderPipelineAsset)GraphicsSettings.defaultRenderPipeline;
            pipeline.supportsCameraOpaqueTexture = false;
            Apply("EnableOpaqueTexture");
            Assert.That(pipeline.supportsCameraOpaqueTexture, Is.True);
            Assert.That(EditorUtility.IsDirty(pipeline), Is.True);
            Undo.PerformUndo();
            Assert.That(pipeline.supportsCameraOpaqueTexture, Is.False);
        }
    }
}
