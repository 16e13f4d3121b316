using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Emulation;

namespace SailingPlus.ARWater.Tools.Tests.Unity
{
    // The sample scene read back as Unity would resolve it: objects by component, the water prefab instance with
    // its modifications applied over the prefab's values.
    public sealed class SampleScene
    {
        public static class Scripts
        {
            public static string WaterSurface => AssetGuids.Of("Runtime/Water/WaterSurface.cs");
            public static string PlanarReflection => AssetGuids.Of("Runtime/Reflection/PlanarReflection.cs");
            public static string CausticsPlane => AssetGuids.Of("Runtime/Caustics/CausticsPlane.cs");
            public static string BackgroundPlane => AssetGuids.Of("Runtime/AR/BackgroundPlane.cs");
            public static string ARCameraFeed => AssetGuids.Of("Runtime/Feed/AR/ARCameraFeed.cs");
            public static string ARLightEstimation => AssetGuids.Of("Runtime/AR/ARLightEstimation.cs");
            public static string ARWaterDepth => AssetGuids.Of("Runtime/Depth/AR/ARWaterDepth.cs");
            public static string WaterQualityGovernor => AssetGuids.Of("Runtime/Quality/WaterQualityGovernor.cs");
            public static string TapToPlace => AssetGuids.Of("Samples~/ARWaterDemo/Scripts/TapToPlace.cs");
            public static string PinchToResize => AssetGuids.Of("Samples~/ARWaterDemo/Scripts/PinchToResize.cs");
            public static string FrameTimeOverlay => AssetGuids.Of("Samples~/ARWaterDemo/Scripts/FrameTimeOverlay.cs");
            public static string WaterEffectsPanel => AssetGuids.Of("Samples~/ARWaterDemo/Scripts/WaterEffectsPanel.cs");
            public static string ARSession => AssetGuids.Unity("UnityEngine.XR.ARFoundation.ARSession");
            public static string ARInputManager => AssetGuids.Unity("UnityEngine.XR.ARFoundation.ARInputManager");
            public static string XROrigin => AssetGuids.Unity("Unity.XR.CoreUtils.XROrigin");
            public static string ARCameraManager => AssetGuids.Unity("UnityEngine.XR.ARFoundation.ARCameraManager");
            public static string ARCameraBackground => AssetGuids.Unity("UnityEngine.XR.ARFoundation.ARCameraBackground");
            public static string AROcclusionManager => AssetGuids.Unity("UnityEngine.XR.ARFoundation.AROcclusionManager");
            public static string ARPlaneManager => AssetGuids.Unity("UnityEngine.XR.ARFoundation.ARPlaneManager");
            public static string ARRaycastManager => AssetGuids.Unity("UnityEngine.XR.ARFoundation.ARRaycastManager");
            public static string TrackedPoseDriver => AssetGuids.Unity("UnityEngine.InputSystem.XR.TrackedPoseDriver");
            public static string CameraData => AssetGuids.Unity("UnityEngine.Rendering.Universal.UniversalAdditionalCameraData");
            public static string LightData => AssetGuids.Unity("UnityEngine.Rendering.Universal.UniversalAdditionalLightData");
        }

        public UnityYamlFile Scene { get; }
        public UnityYamlFile WaterPrefab { get; }
        public string WaterPrefabGuid { get; }
        public UnityYamlObject WaterInstance { get; }

        public SampleScene(UnityYamlFile scene)
        {
            Scene = scene;
            WaterPrefab = AssetGuids.Load(AssetGuids.WaterPrefab);
            WaterPrefabGuid = AssetGuids.Of(AssetGuids.WaterPrefab);
            List<UnityYamlObject> instances = Instances(WaterPrefabGuid).ToList();
            Assert.That(instances, Has.Count.EqualTo(1), "one instance of the water prefab");
            WaterInstance = instances[0];
        }

        public static SampleScene Load() => new SampleScene(AssetGuids.Load(AssetGuids.Scene));

        public IEnumerable<UnityYamlObject> Instances(string prefabGuid)
            => Scene.OfType("PrefabInstance").Where(p => p["m_SourcePrefab"].Guid == prefabGuid);

        // The one MonoBehaviour of the scene running this script.
        public UnityYamlObject Component(string scriptGuid)
        {
            List<UnityYamlObject> found = Scene.WithScript(scriptGuid).ToList();
            Assert.That(found, Has.Count.EqualTo(1), "components with script " + scriptGuid);
            return found[0];
        }

        public UnityYamlObject GameObjectOf(UnityYamlObject component) => Scene[component["m_GameObject"].FileId];

        // The components of a GameObject of the scene, in order.
        public List<UnityYamlObject> ComponentsOf(UnityYamlObject gameObject)
            => gameObject["m_Component"].Items.Select(c => Scene[c["component"].FileId]).ToList();

        public UnityYamlObject TransformOf(UnityYamlObject gameObject) => ComponentsOf(gameObject).Single(c => c.ClassId == 4);

        // The one object of the water prefab for which `match` holds.
        public UnityYamlObject PrefabObject(Func<UnityYamlObject, bool> match) => WaterPrefab.Objects.Single(match);

        public UnityYamlObject PrefabComponent(string scriptGuid) => WaterPrefab.WithScript(scriptGuid).Single();

        public UnityYamlObject PrefabRootTransform => PrefabObject(o => o.ClassId == 4 && o["m_Father"].FileId == 0);

        public UnityYamlObject PrefabGameObjectOf(UnityYamlObject component) => WaterPrefab[component["m_GameObject"].FileId];

        // A property of a water prefab object as the scene has it: the instance's modification, else the prefab's.
        public string Value(UnityYamlObject prefabObject, string propertyPath)
        {
            foreach (YamlNode m in WaterInstance["m_Modification"]["m_Modifications"].Items)
                if (m["target"].FileId == prefabObject.FileId && m["target"].Guid == WaterPrefabGuid && m["propertyPath"].Text == propertyPath)
                    return m["value"].Text;
            YamlNode node = prefabObject.Body;
            foreach (string part in propertyPath.Split('.')) node = node[part];
            return node.Text;
        }

        public int IntValue(UnityYamlObject prefabObject, string propertyPath) => int.Parse(Value(prefabObject, propertyPath));

        // The scene's stripped stand-in for an object of the water prefab instance.
        public UnityYamlObject Stripped(UnityYamlObject prefabObject)
            => Scene.Objects.Single(o => o.Stripped && o["m_PrefabInstance"].FileId == WaterInstance.FileId
                && o["m_CorrespondingSourceObject"].FileId == prefabObject.FileId && o["m_CorrespondingSourceObject"].Guid == WaterPrefabGuid);

        // The main camera as the setup checker finds it: the XR Origin's camera.
        public UnityYamlObject MainCamera => Scene[Component(Scripts.XROrigin)["m_Camera"].FileId];

        public UnityYamlObject OnMainCamera(string scriptGuid)
        {
            UnityYamlObject cameraObject = Scene[MainCamera["m_GameObject"].FileId];
            return ComponentsOf(cameraObject).SingleOrDefault(c => c.TypeName == "MonoBehaviour" && c["m_Script"].Guid == scriptGuid);
        }
    }
}
