using System.Text;
using UnityEditor;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;

namespace SailingPlus.ARWater.Editor
{
    [CustomEditor(typeof(WaterSurface))]
    sealed class WaterSurfaceEditor : UnityEditor.Editor
    {
        public override void OnInspectorGUI()
        {
            DrawDefaultInspector();
            var water = (WaterSurface)target;

            WaterProblems problems = Application.isPlaying ? water.problems : EditTimeProblems(water);
            string text = WaterValidation.Describe(problems);
            if (text.Length > 0) EditorGUILayout.HelpBox(text, (problems & WaterProblems.Fatal) != 0 ? MessageType.Error : MessageType.Warning);

            WaterEffects effects = Application.isPlaying ? water.effects : WaterEffects.Resolve(water.quality, water.toggles, problems);
            EditorGUILayout.HelpBox(Summary(effects, Application.isPlaying ? water.refractionSource : (RefractionSource?)null), MessageType.None);

            SetupCheckerGUI.Draw(water);
        }

        static WaterProblems EditTimeProblems(WaterSurface water)
        {
            Material template = water.material != null ? water.material : water.GetComponent<MeshRenderer>().sharedMaterial;
            var reflection = water.GetComponent<PlanarReflection>();
            Transform t = water.transform;
            return WaterValidation.Validate(template != null,
                template != null && template.GetTexture(ShaderIDs.FlowMap) != null,
                template != null && template.GetTexture(ShaderIDs.NormalMap) != null,
                water.size, t.position, t.up,
                GraphicsSettings.currentRenderPipeline is UniversalRenderPipelineAsset,
                water.quality, water.reflection, reflection != null && reflection.enabled);
        }

        static string Summary(WaterEffects effects, RefractionSource? source)
        {
            var text = new StringBuilder(Application.isPlaying ? "Running: " : "Will run: ");
            text.Append("distortion ").Append(effects.distortion ? "on" : "off");
            text.Append(", refraction ").Append(effects.refraction ? "on" : "off");
            if (effects.refraction && source.HasValue) text.Append(" (").Append(source.Value).Append(')');
            text.Append(", reflection ").Append(effects.reflection);
            text.Append(", caustics ").Append(effects.caustics ? "on" : "off").Append('.');
            if (effects.refraction && source.HasValue) text.Append('\n').Append(RefractionRules.Describe(source.Value));
            return text.ToString();
        }
    }
}
