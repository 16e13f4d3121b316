using SailingPlus.ARWater.AR;
using UnityEditor;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;

namespace SailingPlus.ARWater.Editor
{
    [CustomEditor(typeof(ARWaterDepth))]
    sealed class ARWaterDepthEditor : UnityEditor.Editor
    {
        public override void OnInspectorGUI()
        {
            DrawDefaultInspector();
            var component = (ARWaterDepth)target;

            if (Application.isPlaying)
            {
                WaterDepthProblems problems = component.problems;
                EditorGUILayout.HelpBox("Level: " + component.level + ". " + WaterDepthRules.Describe(problems),
                    WaterDepthRules.IsWarning(problems) ? MessageType.Warning : MessageType.Info);
                return;
            }

            // At edit time no session runs: whether the phone has depth is only known on it, so this is the setup's
            // side, as a phone with depth would run it.
            var pipeline = GraphicsSettings.currentRenderPipeline as UniversalRenderPipelineAsset;
            WaterDepthProblems setup = WaterDepthRules.Check(SetupContext.DepthSetup(component, pipeline)) & ~WaterDepthProblems.NoCameraBackground;
            EditorGUILayout.HelpBox(setup == WaterDepthProblems.None
                    ? "On a phone with depth the water uses it; phones without depth render it as without this component."
                    : "On a phone with depth: " + WaterDepthRules.Describe(setup),
                setup == WaterDepthProblems.None ? MessageType.Info : MessageType.Warning);
        }
    }
}
