using SailingPlus.ARWater.AR;
using Unity.XR.CoreUtils;
using UnityEditor;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Editor
{
    // What the setup checker looks at for one water: the objects (for the fixes) and SetupInputs (for the rules).
    internal sealed class SetupContext
    {
        public WaterSurface water;
        public PlanarReflection reflection;
        public BackgroundPlane backgroundPlane;
        public Camera mainCamera;
        public UniversalAdditionalCameraData mainCameraData;
        public UniversalRenderPipelineAsset pipeline;
        public ScriptableRendererData mainRenderer;
        public ScriptableRendererData reflectionRenderer;
        public ARLightEstimation lightEstimation;
        public ARCameraManager lightEstimationCameraManager;
        public ARWaterDepth waterDepth;
        public SetupInputs inputs;

        // URP keeps a camera's renderer index and its default index private; the inspector reads them as
        // serialized properties (the names of URP 17's fields).
        const string k_CameraRendererIndex = "m_RendererIndex";
        const string k_DefaultRendererIndex = "m_DefaultRendererIndex";

        public static SetupContext Gather(WaterSurface water)
            => Gather(water, GraphicsSettings.currentRenderPipeline as UniversalRenderPipelineAsset);

        // As the water would run under `pipeline` (a Quality level's URP asset; null: not URP).
        public static SetupContext Gather(WaterSurface water, UniversalRenderPipelineAsset pipeline)
        {
            var c = new SetupContext { water = water };
            c.reflection = water.GetComponent<PlanarReflection>();
            c.backgroundPlane = water.GetComponentInChildren<BackgroundPlane>(true);
            if (c.backgroundPlane == null) c.backgroundPlane = Object.FindAnyObjectByType<BackgroundPlane>();
            c.mainCamera = FindMainCamera();
            c.pipeline = pipeline;

            WaterEffects effects = WaterEffects.Resolve(water.quality, water.toggles,
                c.reflection != null && c.reflection.enabled ? WaterProblems.None : WaterProblems.MissingPlanarReflection);

            ref SetupInputs s = ref c.inputs;
            s.universalPipeline = c.pipeline != null;
            s.rendererCount = c.pipeline != null ? c.pipeline.rendererDataList.Length : 0;
            FewestRenderers(out s.fewestRenderersOfAnyLevel, out s.fewestRenderersLevel);
            s.waterLayer = water.gameObject.layer;
            s.refraction = effects.refraction;
            s.planarReflection = effects.needsReflectionCamera;

            s.hasARSession = Object.FindAnyObjectByType<ARSession>() != null;
            s.hasMainCamera = c.mainCamera != null;
            if (c.mainCamera != null)
            {
                c.mainCamera.TryGetComponent(out c.mainCameraData);
                s.mainCameraMask = c.mainCamera.cullingMask;
                s.hasCameraBackground = c.mainCamera.TryGetComponent(out ARCameraBackground _);
                s.hasCameraFeed = c.mainCamera.TryGetComponent(out ARCameraFeed _);
                s.mainRendererIndex = RendererIndex(c.pipeline, c.mainCameraData != null ? ReadInt(c.mainCameraData, k_CameraRendererIndex, -1) : -1);
                c.mainRenderer = Renderer(c.pipeline, s.mainRendererIndex);
                s.mainRendererHasARBackground = Has<ARBackgroundRendererFeature>(c.mainRenderer);
                s.mainCameraOpaqueTexture = CameraOverride.Resolve(c.mainCameraData != null,
                    c.mainCameraData != null ? c.mainCameraData.requiresColorOption : CameraOverrideOption.UsePipelineSettings,
                    c.pipeline != null && c.pipeline.supportsCameraOpaqueTexture);
                s.mainCameraDepthTexture = CameraOverride.Resolve(c.mainCameraData != null,
                    c.mainCameraData != null ? c.mainCameraData.requiresDepthOption : CameraOverrideOption.UsePipelineSettings,
                    c.pipeline != null && c.pipeline.supportsCameraDepthTexture);
            }

            if (c.reflection != null)
            {
                s.reflectionRendererIndex = c.reflection.rendererIndex;
                s.reflectionRendererResolvedIndex = RendererIndex(c.pipeline, c.reflection.rendererIndex);
                c.reflectionRenderer = Renderer(c.pipeline, s.reflectionRendererResolvedIndex);
                s.reflectionRendererHasARBackground = Has<ARBackgroundRendererFeature>(c.reflectionRenderer);
                s.reflectionRendererHasScreenSpaceAmbientOcclusion = Has<ScreenSpaceAmbientOcclusion>(c.reflectionRenderer);
                s.reflectedLayers = c.reflection.reflectedLayers;
            }

            s.hasBackgroundPlane = c.backgroundPlane != null;
            if (c.backgroundPlane != null)
            {
                s.backgroundLayer = c.backgroundPlane.gameObject.layer;
                s.backgroundLayerSharedWith = BackgroundPlane.RenderersSharingLayer(c.backgroundPlane.gameObject);
                s.backgroundPlaneManagesMainCameraMask = c.backgroundPlane.manageMainCameraMask && c.backgroundPlane.enabled;
            }
            s.hasDirectionalLight = HasDirectionalLight();
            ReadNormalMapImport(water, ref s);
            c.lightEstimation = Object.FindAnyObjectByType<ARLightEstimation>();
            s.hasLightEstimation = c.lightEstimation != null && c.lightEstimation.enabled;
            if (c.lightEstimation != null)
            {
                c.lightEstimationCameraManager = c.lightEstimation.cameraManager != null
                    ? c.lightEstimation.cameraManager
                    : c.lightEstimation.GetComponent<ARCameraManager>();
                s.lightEstimationHasCameraManager = c.lightEstimationCameraManager != null;
                if (c.lightEstimationCameraManager != null) s.requestedLightEstimation = c.lightEstimationCameraManager.requestedLightEstimation;
            }
            c.waterDepth = Object.FindAnyObjectByType<ARWaterDepth>();
            s.hasWaterDepth = c.waterDepth != null && c.waterDepth.enabled;
            if (c.waterDepth != null) s.waterDepthProblems = WaterDepthRules.Check(DepthSetup(c.waterDepth, c.pipeline));
            return c;
        }

        // What ARWaterDepth will read on its camera, from the objects as they are in the Editor (no session runs).
        internal static WaterDepthInputs DepthSetup(ARWaterDepth depth, UniversalRenderPipelineAsset pipeline)
        {
            var d = new WaterDepthInputs();
            AROcclusionManager manager = depth.occlusionManager != null ? depth.occlusionManager : depth.GetComponent<AROcclusionManager>();
            d.hasOcclusionManager = manager != null;
            if (manager != null)
            {
                d.occlusionManagerEnabled = manager.enabled;
                d.requestedMode = manager.requestedEnvironmentDepthMode;
                d.preference = manager.requestedOcclusionPreferenceMode;
            }
            d.backgroundRendering = depth.TryGetComponent(out ARCameraBackground background) && background.enabled;
            d.occlusionManagerElsewhere = manager != null && background != null && manager.gameObject != background.gameObject;
            CameraBackgroundRenderingMode renderMode = depth.TryGetComponent(out ARCameraManager cameraManager)
                ? cameraManager.requestedBackgroundRenderingMode : CameraBackgroundRenderingMode.Any;

            bool hasData = depth.TryGetComponent(out UniversalAdditionalCameraData data);
            d.depthTexture = CameraOverride.Resolve(hasData, hasData ? data.requiresDepthOption : CameraOverrideOption.UsePipelineSettings,
                pipeline != null && pipeline.supportsCameraDepthTexture);
            var rendererData = Renderer(pipeline, RendererIndex(pipeline, hasData ? ReadInt(data, k_CameraRendererIndex, -1) : -1)) as UniversalRendererData;
            d.rendererKnown = rendererData != null;
            if (rendererData != null)
            {
                d.copyDepthMode = rendererData.copyDepthMode;
                d.depthPrimingMode = rendererData.depthPrimingMode;
                d.prepassFeature = WaterDepthRules.PrepassFeature(rendererData.rendererFeatures);
            }
            d.msaa = pipeline != null && pipeline.msaaSampleCount > 1 && depth.TryGetComponent(out Camera camera) && camera.allowMSAA;
            return WaterDepthRules.OnAPhoneWithDepth(d, renderMode);
        }

        // The importer of the normal map the water renders with: its material's, else its renderer's (whose runtime
        // copy holds the same texture).
        static void ReadNormalMapImport(WaterSurface water, ref SetupInputs s)
        {
            Material material = water.material != null ? water.material
                : water.TryGetComponent(out MeshRenderer renderer) ? renderer.sharedMaterial : null;
            Texture texture = material != null ? material.GetTexture(ShaderIDs.NormalMap) : null;
            s.normalMapPath = texture != null ? AssetDatabase.GetAssetPath(texture) : "";
            var importer = s.normalMapPath.Length > 0 ? AssetImporter.GetAtPath(s.normalMapPath) as TextureImporter : null;
            s.normalMapImported = importer != null;
            if (importer == null) return;
            s.normalMapTextureType = importer.textureType;
            s.normalMapSrgb = importer.sRGBTexture;
            s.normalMapAndroidOverridden = importer.GetPlatformTextureSettings("Android", out _, out s.normalMapAndroidFormat);
        }

        // What URP picks its main light from: RenderSettings.sun, else the brightest enabled directional light.
        static bool HasDirectionalLight()
        {
            if (RenderSettings.sun != null && RenderSettings.sun.isActiveAndEnabled) return true;
            foreach (Light light in Object.FindObjectsByType<Light>(FindObjectsSortMode.None))
                if (light.type == LightType.Directional && light.isActiveAndEnabled) return true;
            return false;
        }

        public static Camera FindMainCamera()
        {
            var origin = Object.FindAnyObjectByType<XROrigin>();
            if (origin != null && origin.Camera != null) return origin.Camera;
            return Camera.main;
        }

        // The render pipeline asset Quality level i renders with: its own, else the default one.
        public static RenderPipelineAsset LevelPipeline(int level)
        {
            RenderPipelineAsset own = QualitySettings.GetRenderPipelineAssetAt(level);
            return own != null ? own : GraphicsSettings.defaultRenderPipeline;
        }

        // The Quality level whose URP asset (its own, else the default one) has the fewest renderers.
        static void FewestRenderers(out int count, out string level)
        {
            count = int.MaxValue;
            level = null;
            string[] names = QualitySettings.names;
            for (int i = 0; i < names.Length; i++)
            {
                var asset = LevelPipeline(i) as UniversalRenderPipelineAsset;
                if (asset == null || asset.rendererDataList.Length >= count) continue;
                count = asset.rendererDataList.Length;
                level = names[i];
            }
            if (level == null) count = 0;
        }

        // -1 (and indices out of range) resolve to the asset's default renderer, as URP does.
        static int RendererIndex(UniversalRenderPipelineAsset pipeline, int index)
        {
            if (pipeline == null) return -1;
            int count = pipeline.rendererDataList.Length;
            if (index >= 0 && index < count) return index;
            return ReadInt(pipeline, k_DefaultRendererIndex, 0);
        }

        static ScriptableRendererData Renderer(UniversalRenderPipelineAsset pipeline, int index)
        {
            if (pipeline == null || index < 0 || index >= pipeline.rendererDataList.Length) return null;
            return pipeline.rendererDataList[index];
        }

        static bool Has<T>(ScriptableRendererData renderer) where T : ScriptableRendererFeature
        {
            if (renderer == null) return false;
            foreach (ScriptableRendererFeature feature in renderer.rendererFeatures)
                if (feature is T && feature.isActive) return true;
            return false;
        }

        static int ReadInt(Object target, string property, int fallback)
        {
            using var serialized = new SerializedObject(target);
            SerializedProperty p = serialized.FindProperty(property);
            return p != null ? p.intValue : fallback;
        }
    }
}
