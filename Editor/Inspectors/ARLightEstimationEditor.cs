using SailingPlus.ARWater.AR;
using UnityEditor;
using UnityEngine;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Editor
{
    [CustomEditor(typeof(ARLightEstimation))]
    sealed class ARLightEstimationEditor : UnityEditor.Editor
    {
        public override void OnInspectorGUI()
        {
            DrawDefaultInspector();
            var component = (ARLightEstimation)target;

            ARCameraManager manager = Application.isPlaying ? component.boundCameraManager
                : component.cameraManager != null ? component.cameraManager : component.GetComponent<ARCameraManager>();
            Light light = Application.isPlaying ? component.boundLight
                : component.targetLight != null ? component.targetLight : RenderSettings.sun;
            LightEstimation requested = manager != null ? manager.requestedLightEstimation : LightEstimation.None;
            LightEstimation current = Application.isPlaying && manager != null ? manager.currentLightEstimation : requested;

            // At edit time there are no frames: what the device supports is only known on it.
            LightEstimationProblems problems = Application.isPlaying ? component.problems
                : LightEstimationRules.Check(manager != null, requested, current, ARSessionState.None, 0,
                    light != null, light != null && light.type == LightType.Directional);
            string text = LightEstimationRules.Describe(problems, requested, current);
            if (text.Length > 0)
                EditorGUILayout.HelpBox(text, LightEstimationRules.IsWarning(problems) ? MessageType.Warning : MessageType.Info);

            if ((problems & LightEstimationProblems.NotRequested) != 0 && manager != null && GUILayout.Button(SetupFixes.Label(SetupFix.RequestLightEstimation)))
            {
                Undo.RecordObject(manager, "Request light estimation");
                manager.requestedLightEstimation = EstimatedLight.EnvironmentalHdr;
                EditorUtility.SetDirty(manager);
            }

            if (Application.isPlaying)
            {
                LightEstimate e = component.estimate;
                EditorGUILayout.HelpBox(e.fields == LightEstimateFields.None
                    ? "No estimate yet (" + component.framesReceived + " camera frames)."
                    : "Following: " + e.fields + ". Intensity " + e.intensity.ToString("0.00") + "; last frame gave " + component.lastFrameFields + ".",
                    MessageType.None);
            }
        }
    }
}
