using System.Collections.Generic;
using SailingPlus.ARWater.AR;
using UnityEditor;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Editor
{
    // The setup checker's one-click fixes. Each is undoable or an asset edit the user can revert.
    internal static class SetupFixes
    {
        const string k_ReflectionRendererName = "AR Water Reflection Renderer";

        public static string Label(SetupFix fix)
        {
            switch (fix)
            {
                case SetupFix.OpenGraphicsSettings: return "Open Graphics Settings";
                case SetupFix.AddARBackgroundFeature: return "Add AR Background Renderer Feature";
                case SetupFix.CreateReflectionRenderer: return "Create a lean reflection renderer";
                case SetupFix.CreateBackgroundLayer: return "Put the plane on layer '" + LayerSlots.BackgroundLayerName + "'";
                case SetupFix.RemoveBackgroundLayerFromMainCamera: return "Remove the layer from the AR camera";
                case SetupFix.EnableOpaqueTexture: return "Turn on Opaque Texture";
                case SetupFix.AddCameraFeed: return "Add ARCameraFeed to the AR camera";
                case SetupFix.RequestLightEstimation: return "Request Environmental HDR light estimation";
                default: return string.Empty;
            }
        }

        // Fixes that create assets (a renderer, a renderer feature sub-asset, the Tag Manager's layer).
        public static bool CreatesAssets(SetupFix fix)
            => fix == SetupFix.CreateReflectionRenderer || fix == SetupFix.AddARBackgroundFeature || fix == SetupFix.CreateBackgroundLayer;

        public static void Apply(SetupFix fix, SetupContext context)
        {
            switch (fix)
            {
                case SetupFix.OpenGraphicsSettings:
                    SettingsService.OpenProjectSettings("Project/Graphics");
                    break;
                case SetupFix.AddARBackgroundFeature:
                    if (context.mainRenderer != null) AddRendererFeature<ARBackgroundRendererFeature>(context.mainRenderer);
                    break;
                case SetupFix.CreateReflectionRenderer:
                    CreateReflectionRenderer(context);
                    break;
                case SetupFix.CreateBackgroundLayer:
                    UseBackgroundLayer(context);
                    break;
                case SetupFix.RemoveBackgroundLayerFromMainCamera:
                    if (context.mainCamera != null && context.backgroundPlane != null)
                    {
                        Undo.RecordObject(context.mainCamera, "Remove AR Water background layer");
                        context.mainCamera.cullingMask = LayerRules.MainCameraMask(context.mainCamera.cullingMask, context.backgroundPlane.gameObject.layer);
                    }
                    break;
                case SetupFix.EnableOpaqueTexture:
                    EnableOpaqueTexture(context);
                    break;
                case SetupFix.AddCameraFeed:
                    if (context.mainCamera != null && context.mainCamera.GetComponent<ARCameraBackground>() != null)
                        Undo.AddComponent<ARCameraFeed>(context.mainCamera.gameObject);
                    break;
                case SetupFix.RequestLightEstimation:
                    if (context.lightEstimationCameraManager != null)
                    {
                        Undo.RecordObject(context.lightEstimationCameraManager, "Request light estimation");
                        context.lightEstimationCameraManager.requestedLightEstimation = EstimatedLight.EnvironmentalHdr;
                        EditorUtility.SetDirty(context.lightEstimationCameraManager);
                    }
                    break;
            }
        }

        // What URP's own renderer inspector does: the feature is a sub-asset of the renderer, listed in
        // m_RendererFeatures with its local file id in m_RendererFeatureMap.
        static void AddRendererFeature<T>(ScriptableRendererData renderer) where T : ScriptableRendererFeature
        {
            T feature = ScriptableObject.CreateInstance<T>();
            feature.name = typeof(T).Name;
            Undo.RegisterCreatedObjectUndo(feature, "Add " + typeof(T).Name);
            if (EditorUtility.IsPersistent(renderer)) AssetDatabase.AddObjectToAsset(feature, renderer);
            AssetDatabase.TryGetGUIDAndLocalFileIdentifier(feature, out string _, out long localId);

            using var serialized = new SerializedObject(renderer);
            SerializedProperty features = serialized.FindProperty("m_RendererFeatures");
            SerializedProperty map = serialized.FindProperty("m_RendererFeatureMap");
            features.arraySize++;
            features.GetArrayElementAtIndex(features.arraySize - 1).objectReferenceValue = feature;
            map.arraySize++;
            map.GetArrayElementAtIndex(map.arraySize - 1).longValue = localId;
            serialized.ApplyModifiedProperties();
            EditorUtility.SetDirty(renderer);
            AssetDatabase.SaveAssetIfDirty(renderer);
        }

        // A Universal Renderer with no features and no post-processing data, next to the pipeline asset,
        // appended to its renderer list, and selected on the PlanarReflection.
        // One reflection renderer at the same index in every Quality level's URP asset (the reflection has one
        // renderer index): a list shorter than that index is first filled with its own default renderer.
        static void CreateReflectionRenderer(SetupContext context)
        {
            if (context.pipeline == null || context.reflection == null) return;
            string pipelinePath = AssetDatabase.GetAssetPath(context.pipeline);
            if (string.IsNullOrEmpty(pipelinePath)) return;
            string folder = System.IO.Path.GetDirectoryName(pipelinePath).Replace('\\', '/');
            string path = AssetDatabase.GenerateUniqueAssetPath(folder + "/" + k_ReflectionRendererName + ".asset");

            var renderer = ScriptableObject.CreateInstance<UniversalRendererData>();
            AssetDatabase.CreateAsset(renderer, path);

            var assets = new List<UniversalRenderPipelineAsset> { context.pipeline };
            for (int i = 0; i < QualitySettings.names.Length; i++)
                if (QualitySettings.GetRenderPipelineAssetAt(i) is UniversalRenderPipelineAsset level && !assets.Contains(level)) assets.Add(level);
            if (GraphicsSettings.defaultRenderPipeline is UniversalRenderPipelineAsset fallback && !assets.Contains(fallback)) assets.Add(fallback);
            var lengths = new int[assets.Count];
            for (int i = 0; i < lengths.Length; i++) lengths[i] = assets[i].rendererDataList.Length;
            int index = SetupRules.SharedRendererIndex(lengths);

            for (int a = 0; a < assets.Count; a++)
            {
                using (var pipeline = new SerializedObject(assets[a]))
                {
                    SerializedProperty list = pipeline.FindProperty("m_RendererDataList");
                    Object defaultRenderer = list.arraySize > 0 ? list.GetArrayElementAtIndex(pipeline.FindProperty("m_DefaultRendererIndex").intValue).objectReferenceValue : null;
                    while (list.arraySize < index)
                    {
                        list.arraySize++;
                        list.GetArrayElementAtIndex(list.arraySize - 1).objectReferenceValue = defaultRenderer;
                    }
                    list.arraySize = index + 1;
                    list.GetArrayElementAtIndex(index).objectReferenceValue = renderer;
                    pipeline.ApplyModifiedProperties();
                }
                AssetDatabase.SaveAssetIfDirty(assets[a]);
            }
            Undo.RecordObject(context.reflection, "Use AR Water reflection renderer");
            context.reflection.rendererIndex = index;
            EditorUtility.SetDirty(context.reflection);
        }

        static void UseBackgroundLayer(SetupContext context)
        {
            if (context.backgroundPlane == null) return;
            Object[] tagManager = AssetDatabase.LoadAllAssetsAtPath("ProjectSettings/TagManager.asset");
            if (tagManager == null || tagManager.Length == 0) return;
            using var serialized = new SerializedObject(tagManager[0]);
            SerializedProperty layers = serialized.FindProperty("layers");
            if (layers == null) return;

            var names = new string[layers.arraySize];
            for (int i = 0; i < names.Length; i++) names[i] = layers.GetArrayElementAtIndex(i).stringValue;
            int layer = LayerSlots.Choose(names, LayerSlots.BackgroundLayerName);
            if (layer < 0)
            {
                Debug.LogWarning("[Sailing+ AR Water] Every user layer (8-31) is named: free one for the background plane.", context.backgroundPlane);
                return;
            }
            if (names[layer] != LayerSlots.BackgroundLayerName)
            {
                layers.GetArrayElementAtIndex(layer).stringValue = LayerSlots.BackgroundLayerName;
                serialized.ApplyModifiedProperties();
            }

            GameObject plane = context.backgroundPlane.gameObject;
            Undo.RecordObject(plane, "Set AR Water background layer");
            plane.layer = layer;
            if (context.mainCamera != null)
            {
                Undo.RecordObject(context.mainCamera, "Set AR Water background layer");
                context.mainCamera.cullingMask = LayerRules.MainCameraMask(context.mainCamera.cullingMask, layer);
            }
        }

        static void EnableOpaqueTexture(SetupContext context)
        {
            if (context.pipeline != null)
            {
                Undo.RecordObject(context.pipeline, "Turn on Opaque Texture");
                context.pipeline.supportsCameraOpaqueTexture = true;
                EditorUtility.SetDirty(context.pipeline);
            }
            if (context.mainCameraData != null && context.mainCameraData.requiresColorOption == CameraOverrideOption.Off)
            {
                Undo.RecordObject(context.mainCameraData, "Turn on Opaque Texture");
                context.mainCameraData.requiresColorOption = CameraOverrideOption.UsePipelineSettings;
            }
        }
    }
}
