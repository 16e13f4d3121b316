using System.Collections.Generic;
using SailingPlus.ARWater.AR;
using UnityEditor;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Editor
{
    internal enum SetupSeverity
    {
        Info = 0,
        Warning = 1,
        Error = 2,
    }

    // One-click fixes the inspector offers (SetupFixes applies them).
    internal enum SetupFix
    {
        None = 0,
        OpenGraphicsSettings,
        AddARBackgroundFeature,
        CreateReflectionRenderer,
        CreateBackgroundLayer,
        RemoveBackgroundLayerFromMainCamera,
        EnableOpaqueTexture,
        AddCameraFeed,
        RequestLightEstimation,
    }

    internal enum SetupCheck
    {
        PipelineNotUniversal,
        NoMainCamera,
        MainRendererLacksARBackground,
        ReflectionRendererIndexInvalid,
        ReflectionRendererIsMainRenderer,
        ReflectionRendererHasScreenSpaceAmbientOcclusion,
        ReflectionRendererHasARBackground,
        BackgroundLayerIsDefault,
        BackgroundLayerIsWaterLayer,
        MainCameraDrawsBackgroundLayer,
        BackgroundLayerShared,
        NoBackgroundPlane,
        ReflectedLayersIncludeWater,
        RefractionUsesOpaqueTexture,
        RefractionUsesCameraFeed,
        RefractionHasNoSource,
        RefractionWithoutDepthTexture,
        NoARSession,
        NoCameraBackground,
        NoCameraFeed,
        NoDirectionalLight,
        NormalMapImport,
        LightEstimationWithoutCameraManager,
        LightEstimationNotRequested,
        DepthTier,
        NormalMapCompression,
    }

    internal readonly struct SetupIssue
    {
        public readonly SetupCheck check;
        public readonly SetupSeverity severity;
        public readonly string message;
        public readonly SetupFix fix;

        public SetupIssue(SetupCheck check, SetupSeverity severity, string message, SetupFix fix)
        {
            this.check = check;
            this.severity = severity;
            this.message = message;
            this.fix = fix;
        }
    }

    // What the setup checker looks at; the inspector gathers it from the scene and project (SetupGather).
    internal struct SetupInputs
    {
        public bool universalPipeline;
        public int rendererCount;
        // The fewest renderers of any Quality level's URP asset (the default one where a level has none); the
        // reflection's index must exist in each, or that level falls back to the default renderer.
        public int fewestRenderersOfAnyLevel;
        public string fewestRenderersLevel;

        public bool hasMainCamera;
        // Index of the main camera's renderer in the URP asset's list (its own or the asset's default).
        public int mainRendererIndex;
        public bool mainRendererHasARBackground;
        public int mainCameraMask;
        public bool mainCameraOpaqueTexture;
        // URP's Depth Texture for the AR camera (its override or the asset's): the refraction's leak test reads it.
        public bool mainCameraDepthTexture;

        public bool hasARSession;
        public bool hasCameraBackground;
        public bool hasCameraFeed;

        public int waterLayer;
        public bool refraction;

        public bool planarReflection;
        // PlanarReflection.rendererIndex (-1: the default renderer) and, resolved, the renderer it renders with.
        public int reflectionRendererIndex;
        public int reflectionRendererResolvedIndex;
        public bool reflectionRendererHasARBackground;
        public bool reflectionRendererHasScreenSpaceAmbientOcclusion;
        public int reflectedLayers;

        public bool hasBackgroundPlane;
        public int backgroundLayer;
        public bool backgroundPlaneManagesMainCameraMask;
        // The other renderers on the background plane's layer, named (BackgroundPlaneRules.Names); empty for none.
        public string backgroundLayerSharedWith;

        // An enabled directional light (URP's main light: the water's glint, the caustics' tint), or RenderSettings.sun.
        public bool hasDirectionalLight;

        // The water material's _NormalMap (the caustics plane renders with the water's: FlowProperties) as its
        // TextureImporter sets it up. Not imported: no texture, or none from an image file (made by script, a render
        // texture), nothing to check.
        public bool normalMapImported;
        public string normalMapPath;
        public TextureImporterType normalMapTextureType;
        public bool normalMapSrgb;
        // Its Android platform override (TextureImporter.GetPlatformTextureSettings) and format; no override: Automatic.
        public bool normalMapAndroidOverridden;
        public TextureImporterFormat normalMapAndroidFormat;
        // An enabled ARLightEstimation, the ARCameraManager it reads (its own, else the one on its GameObject) and
        // what that manager requests.
        public bool hasLightEstimation;
        public bool lightEstimationHasCameraManager;
        public LightEstimation requestedLightEstimation;

        // An enabled ARWaterDepth (the optional depth tier), and WaterDepthRules.Check of its camera's setup as a phone
        // with depth would run it (WaterDepthRules.OnAPhoneWithDepth): the project's problems only.
        public bool hasWaterDepth;
        public WaterDepthProblems waterDepthProblems;
    }

    // The setup checker's rules: a pure function of SetupInputs, tested headless.
    internal static class SetupRules
    {
        // The index a renderer added to every URP asset in use gets in all of them: past the longest list (the
        // shorter ones are filled up to it first).
        public static int SharedRendererIndex(int[] rendererListLengths)
        {
            int index = 0;
            foreach (int length in rendererListLengths)
                if (length > index) index = length;
            return index;
        }

        public static List<SetupIssue> Evaluate(SetupInputs inputs)
        {
            var issues = new List<SetupIssue>();
            Evaluate(inputs, issues);
            return issues;
        }

        public static void Evaluate(SetupInputs s, List<SetupIssue> issues)
        {
            issues.Clear();

            if (!s.universalPipeline)
                issues.Add(new SetupIssue(SetupCheck.PipelineNotUniversal, SetupSeverity.Error,
                    "URP is not the active render pipeline (Project Settings > Graphics and Quality). Planar reflection and the water shaders need it.",
                    SetupFix.OpenGraphicsSettings));

            if (!s.hasMainCamera)
                issues.Add(new SetupIssue(SetupCheck.NoMainCamera, SetupSeverity.Warning,
                    "No AR camera found (the XR Origin's camera, or a camera tagged MainCamera).", SetupFix.None));

            if (!s.hasARSession)
                issues.Add(new SetupIssue(SetupCheck.NoARSession, SetupSeverity.Warning,
                    "No ARSession in the scene: there will be no camera image (GameObject > XR > AR Session).", SetupFix.None));

            if (s.hasMainCamera && !s.hasCameraBackground)
                issues.Add(new SetupIssue(SetupCheck.NoCameraBackground, SetupSeverity.Warning,
                    "The AR camera has no ARCameraBackground: no camera image behind the water, nothing to refract or reflect.", SetupFix.None));

            if (s.universalPipeline && s.hasMainCamera && !s.mainRendererHasARBackground)
                issues.Add(new SetupIssue(SetupCheck.MainRendererLacksARBackground, SetupSeverity.Error,
                    "The AR camera's URP renderer has no AR Background Renderer Feature: the camera image is not drawn.",
                    SetupFix.AddARBackgroundFeature));

            if (s.universalPipeline && s.planarReflection) EvaluateReflectionRenderer(s, issues);

            if (s.planarReflection) EvaluateBackgroundPlane(s, issues);

            if (s.planarReflection && LayerRules.Contains(s.reflectedLayers, s.waterLayer))
                issues.Add(new SetupIssue(SetupCheck.ReflectedLayersIncludeWater, SetupSeverity.Info,
                    "Reflected Layers include the water's layer; the reflection leaves it out anyway.", SetupFix.None));

            if (s.refraction) EvaluateRefraction(s, issues);

            bool needsFeed = (s.planarReflection && s.hasBackgroundPlane) || (s.refraction && !s.mainCameraOpaqueTexture);
            if (s.hasCameraBackground && !s.hasCameraFeed && needsFeed)
                issues.Add(new SetupIssue(SetupCheck.NoCameraFeed, SetupSeverity.Warning,
                    "The AR camera has no ARCameraFeed: the background plane (and the refraction without URP's opaque texture) get no camera image.",
                    SetupFix.AddCameraFeed));

            if (!s.hasDirectionalLight)
                issues.Add(new SetupIssue(SetupCheck.NoDirectionalLight, SetupSeverity.Warning,
                    "No directional light in the scene: URP has no main light, so the water has no glint and the caustics stay transparent (both are its light). Add one (GameObject > Light > Directional Light).",
                    SetupFix.None));

            if (s.normalMapImported)
            {
                EvaluateNormalMapImport(s, issues);
                EvaluateNormalMapCompression(s, issues);
            }

            if (s.hasLightEstimation) EvaluateLightEstimation(s, issues);

            if (s.hasWaterDepth) EvaluateDepthTier(s, issues);
        }

        // Information only: the tier is optional, and the water works without it on every phone. The camera
        // background's absence is its own warning above.
        static void EvaluateDepthTier(SetupInputs s, List<SetupIssue> issues)
        {
            WaterDepthProblems problems = WaterDepthRules.Relevant(s.waterDepthProblems & ~WaterDepthProblems.NoCameraBackground);
            string message = problems == WaterDepthProblems.None
                ? "Depth tier set up: on phones with depth the water's refraction and colour follow the real depth and it fades softly around real objects; phones without depth render it without (one information line in the log)."
                : "Depth tier: " + WaterDepthRules.Describe(problems).Replace("\n", " ");
            issues.Add(new SetupIssue(SetupCheck.DepthTier, SetupSeverity.Info, message, SetupFix.None));
        }

        // The shader decodes RG itself and reads B as data (ARWaterUnpackNormalRG): a Normal map import drops B (it
        // becomes z, a bright wash of caustics) and, where Unity encodes normal maps DXT5nm-style, moves the normal
        // to AG; every other type but Default prepares the texels for its own use (one channel, lightmap encoding, no
        // mipmaps, a light's cookie); an sRGB import decodes the data as colour.
        static void EvaluateNormalMapImport(SetupInputs s, List<SetupIssue> issues)
        {
            string what = s.normalMapTextureType == TextureImporterType.NormalMap ? "is imported as a Normal map"
                : s.normalMapTextureType != TextureImporterType.Default
                    ? "is imported as " + TypeLabel(s.normalMapTextureType) + ", which Unity prepares for that use (its channels, encoding, mipmaps or wrapping)"
                : s.normalMapSrgb ? "is imported with sRGB on, which decodes its data as colour" : null;
            if (what == null) return;
            issues.Add(new SetupIssue(SetupCheck.NormalMapImport, SetupSeverity.Warning,
                "The water's normal map (" + s.normalMapPath + ") " + what + ": the water reads the ripples' slopes from RG and its caustics from B (Textures/WaterWaves.png's layout). Set Texture Type to Default and turn sRGB off, or use the package's Textures/WaterWaves.png.",
                SetupFix.None));
        }

        // Android compresses what is not overridden with its automatic format, ASTC 6x6 where Player Settings choose ASTC,
        // which frays the thin caustic lines in B and blurs the slopes in RG (Tools~/README.md, "Textures": 0.155 of the
        // slopes' contrast lost, 0.08 at ASTC 4x4). A note, not a warning: the water works either way.
        static void EvaluateNormalMapCompression(SetupInputs s, List<SetupIssue> issues)
        {
            bool automatic = !s.normalMapAndroidOverridden || s.normalMapAndroidFormat == TextureImporterFormat.Automatic;
            if (!automatic && KeepsNormalMapDetail(s.normalMapAndroidFormat)) return;
            string how = automatic
                ? "takes Android's automatic compression (ASTC 6x6 where Player Settings choose ASTC)"
                : "compresses to " + s.normalMapAndroidFormat + " on Android";
            issues.Add(new SetupIssue(SetupCheck.NormalMapCompression, SetupSeverity.Info,
                "The water's normal map (" + s.normalMapPath + ") " + how + ", which frays its thin caustic lines and blurs its ripples. Override Android's format to ASTC 4x4, as Textures/WaterWaves.png does.",
                SetupFix.None));
        }

        // ASTC 4x4 or an uncompressed format.
        static bool KeepsNormalMapDetail(TextureImporterFormat format)
        {
            switch (format)
            {
                case TextureImporterFormat.ASTC_4x4:
                case TextureImporterFormat.RGB24:
                case TextureImporterFormat.RGBA32:
                case TextureImporterFormat.ARGB32:
                case TextureImporterFormat.RGB48:
                case TextureImporterFormat.RGBA64:
                    return true;
                default:
                    return false;
            }
        }

        // The Texture Type menu's labels (Unity 6 Texture Import Settings).
        static string TypeLabel(TextureImporterType type)
        {
            switch (type)
            {
                case TextureImporterType.GUI: return "Editor GUI and Legacy GUI";
                case TextureImporterType.Sprite: return "Sprite (2D and UI)";
                case TextureImporterType.Cursor: return "Cursor";
                case TextureImporterType.Cookie: return "Cookie";
                case TextureImporterType.Lightmap: return "Lightmap";
                case TextureImporterType.DirectionalLightmap: return "Directional Lightmap";
                case TextureImporterType.Shadowmask: return "Shadowmask";
                case TextureImporterType.SingleChannel: return "Single Channel";
                default: return type.ToString();
            }
        }

        static void EvaluateLightEstimation(SetupInputs s, List<SetupIssue> issues)
        {
            if (!s.lightEstimationHasCameraManager)
                issues.Add(new SetupIssue(SetupCheck.LightEstimationWithoutCameraManager, SetupSeverity.Warning,
                    "ARLightEstimation has no ARCameraManager to read estimates from: put it on the AR camera (or assign the manager).",
                    SetupFix.None));
            else if (s.requestedLightEstimation == LightEstimation.None)
                issues.Add(new SetupIssue(SetupCheck.LightEstimationNotRequested, SetupSeverity.Info,
                    "ARLightEstimation is there, but the AR camera's ARCameraManager requests no light estimation, so the light never follows the room. Request Environmental HDR (main light direction and intensity, ambient spherical harmonics).",
                    SetupFix.RequestLightEstimation));
        }

        static void EvaluateReflectionRenderer(SetupInputs s, List<SetupIssue> issues)
        {
            if (s.reflectionRendererIndex >= s.rendererCount)
            {
                issues.Add(new SetupIssue(SetupCheck.ReflectionRendererIndexInvalid, SetupSeverity.Error,
                    "The reflection's renderer index is not in the URP asset's renderer list: it falls back to the default renderer.",
                    SetupFix.CreateReflectionRenderer));
                return;
            }
            if (s.reflectionRendererIndex >= 0 && !string.IsNullOrEmpty(s.fewestRenderersLevel) && s.reflectionRendererIndex >= s.fewestRenderersOfAnyLevel)
            {
                issues.Add(new SetupIssue(SetupCheck.ReflectionRendererIndexInvalid, SetupSeverity.Warning,
                    "The reflection's renderer index is not in the URP asset of Quality level '" + s.fewestRenderersLevel + "' (" + s.fewestRenderersOfAnyLevel + " renderers): at that level it falls back to the default renderer.",
                    SetupFix.CreateReflectionRenderer));
                return;
            }
            if (s.reflectionRendererHasScreenSpaceAmbientOcclusion)
                issues.Add(new SetupIssue(SetupCheck.ReflectionRendererHasScreenSpaceAmbientOcclusion, SetupSeverity.Warning,
                    "The reflection's renderer runs SSAO: a second full pass per frame for a blurred reflection. Give the reflection a lean renderer.",
                    SetupFix.CreateReflectionRenderer));
            else if (s.hasMainCamera && s.reflectionRendererResolvedIndex == s.mainRendererIndex)
                issues.Add(new SetupIssue(SetupCheck.ReflectionRendererIsMainRenderer, SetupSeverity.Info,
                    "The reflection renders with the AR camera's renderer and all its features. A lean renderer (no AR background, SSAO or other features) is cheaper.",
                    SetupFix.CreateReflectionRenderer));
            else if (s.reflectionRendererHasARBackground)
                issues.Add(new SetupIssue(SetupCheck.ReflectionRendererHasARBackground, SetupSeverity.Info,
                    "The reflection's renderer has the AR Background Renderer Feature. It only draws for cameras with an ARCameraBackground (not the reflection), but a renderer without it is leaner.",
                    SetupFix.CreateReflectionRenderer));
        }

        static void EvaluateBackgroundPlane(SetupInputs s, List<SetupIssue> issues)
        {
            if (!s.hasBackgroundPlane)
            {
                issues.Add(new SetupIssue(SetupCheck.NoBackgroundPlane, SetupSeverity.Info,
                    "No BackgroundPlane: the reflection shows the virtual objects only, not the room.", SetupFix.None));
                return;
            }
            if (s.backgroundLayer == 0)
                issues.Add(new SetupIssue(SetupCheck.BackgroundLayerIsDefault, SetupSeverity.Error,
                    "The background plane is on the Default layer. It needs a layer of its own, which the AR camera does not draw.",
                    SetupFix.CreateBackgroundLayer));
            else if (s.backgroundLayer == s.waterLayer)
                issues.Add(new SetupIssue(SetupCheck.BackgroundLayerIsWaterLayer, SetupSeverity.Error,
                    "The background plane is on the water's layer, which the reflection never draws. It needs a layer of its own.",
                    SetupFix.CreateBackgroundLayer));
            else if (!string.IsNullOrEmpty(s.backgroundLayerSharedWith))
                issues.Add(new SetupIssue(SetupCheck.BackgroundLayerShared, SetupSeverity.Warning,
                    "Other objects are on the background plane's layer (" + s.backgroundLayerSharedWith + "): the AR camera does not draw them and the reflection does. The plane needs a layer of its own.",
                    SetupFix.CreateBackgroundLayer));
            else if (s.hasMainCamera && LayerRules.Contains(s.mainCameraMask, s.backgroundLayer))
                issues.Add(new SetupIssue(SetupCheck.MainCameraDrawsBackgroundLayer,
                    s.backgroundPlaneManagesMainCameraMask ? SetupSeverity.Info : SetupSeverity.Warning,
                    s.backgroundPlaneManagesMainCameraMask
                        ? "The AR camera's culling mask includes the background plane's layer; the BackgroundPlane removes it while it is enabled."
                        : "The AR camera draws the background plane's layer, so the camera image would show twice. Remove the layer from its culling mask.",
                    SetupFix.RemoveBackgroundLayerFromMainCamera));
        }

        static void EvaluateRefraction(SetupInputs s, List<SetupIssue> issues)
        {
            if (s.mainCameraOpaqueTexture)
                issues.Add(new SetupIssue(SetupCheck.RefractionUsesOpaqueTexture, SetupSeverity.Info,
                    "Refraction uses URP's opaque texture: the camera image with the boats and caustics under the water (one screen copy per frame).",
                    SetupFix.None));
            if (s.mainCameraOpaqueTexture && s.refraction && !s.mainCameraDepthTexture)
                issues.Add(new SetupIssue(SetupCheck.RefractionWithoutDepthTexture, SetupSeverity.Info,
                    "Depth Texture is off: refraction cannot tell what lies in front of the water, so its offset lookup may show the boats' sails and masts and other virtual objects as ghosts in the water beside them. Turn Depth Texture on (URP asset or the AR camera) to keep them out.",
                    SetupFix.None));
            if (s.mainCameraOpaqueTexture) return;
            if (s.hasCameraFeed)
                issues.Add(new SetupIssue(SetupCheck.RefractionUsesCameraFeed, SetupSeverity.Info,
                    "Opaque Texture is off: refraction uses the camera-feed copy, so boats and caustics under the water are not refracted. Turn it on to refract them too.",
                    SetupFix.EnableOpaqueTexture));
            else
                issues.Add(new SetupIssue(SetupCheck.RefractionHasNoSource, SetupSeverity.Warning,
                    "Refraction has nothing to sample: URP's Opaque Texture is off and the AR camera has no ARCameraFeed. Refraction is off.",
                    s.hasCameraBackground ? SetupFix.AddCameraFeed : SetupFix.EnableOpaqueTexture));
        }
    }
}
