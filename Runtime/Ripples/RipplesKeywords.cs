using UnityEngine;

namespace SailingPlus.ARWater
{
    // The water's _RIPPLES keyword: on while a WaterRipples simulates this water, off when it is disabled or absent.
    // WaterKeywords leaves it alone (it is not in WaterKeywords.All), so the two never fight over it.
    internal static class RipplesKeywords
    {
        public static bool Ripples(bool simulating, Texture state) => simulating && state != null;

        public static void ApplyTo(Material material, bool on)
        {
            // IsKeywordEnabled first: toggling a keyword every frame would rebuild the material's variant state.
            if (material.IsKeywordEnabled(ShaderIDs.KeywordRipples) == on) return;
            if (on) material.EnableKeyword(ShaderIDs.KeywordRipples);
            else material.DisableKeyword(ShaderIDs.KeywordRipples);
        }
    }
}
