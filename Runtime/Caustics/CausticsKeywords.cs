using UnityEngine;

namespace SailingPlus.ARWater
{
    internal static class CausticsKeywords
    {
        // The caustics animate with the same flow-distorted normals as the water, or stay still without them.
        public static bool Distortion(WaterEffects effects) => effects.distortion;

        public static bool Caustics(WaterEffects effects) => effects.caustics;

        public static void ApplyTo(Material material, WaterEffects effects)
        {
            SetKeyword(material, ShaderIDs.KeywordDistortion, Distortion(effects));
            SetKeyword(material, ShaderIDs.KeywordCaustics, Caustics(effects));
        }

        static void SetKeyword(Material material, string keyword, bool on)
        {
            // IsKeywordEnabled first: toggling a keyword every frame would rebuild the material's variant state.
            if (material.IsKeywordEnabled(keyword) == on) return;
            if (on) material.EnableKeyword(keyword);
            else material.DisableKeyword(keyword);
        }
    }
}
