using System;
using System.Collections.Generic;
using System.Linq;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Bench
{
    // One fragment shader a configuration draws with, and what it costs per fragment.
    public sealed class ShaderCost
    {
        public BenchConfiguration Configuration;
        public string Role;                       // "water", "caustics", "reflection pass: background plane"
        public string Shader;                     // file stem
        public string Pass;
        public IReadOnlyList<string> Keywords;
        public SpirvStats Spirv;                  // of the optimised SPIR-V (the compile API's Stats)
        public AdrenoResult Adreno;               // null when the Adreno compiler is not available
        public string GlesPath;

        public string VariantLabel => Keywords.Count == 0 ? "(no keywords)" : string.Join(" ", Keywords);
    }

    public static class ShaderCosts
    {
        public const string WaterRole = "water";
        public const string CausticsRole = "caustics";
        public const string BackgroundPlaneRole = "reflection pass: background plane";
        public const string RippleStepRole = "ripple simulation: step";
        public const string RippleSourcesRole = "ripple simulation: sources";
        public const string RipplesShader = "WaterRipples";

        // The package shaders a configuration draws, with the keywords each is drawn with (the preview's own
        // stand-ins for the virtual objects are not package shaders and are left out).
        public static IEnumerable<(string role, string shader, string pass, IReadOnlyList<string> keywords)> ShadersOf(BenchConfiguration c)
        {
            yield return (WaterRole, BenchConfiguration.WaterShader, BenchConfiguration.WaterPass, c.WaterKeywords);
            if (c.CausticsKeywords != null)
                yield return (CausticsRole, BenchConfiguration.CausticsShader, BenchConfiguration.CausticsPass, c.CausticsKeywords);
            if (c.ReflectionPass)
                yield return (BackgroundPlaneRole, BenchConfiguration.BackgroundPlaneShader, BenchConfiguration.BackgroundPlanePass, Array.Empty<string>());
            if (c.Ripples)
            {
                yield return (RippleStepRole, RipplesShader, "ARWaterRippleStep", Array.Empty<string>());
                yield return (RippleSourcesRole, RipplesShader, "ARWaterRippleSources", Array.Empty<string>());
            }
        }

        // Compiles (or takes from the compile cache) every variant the configurations use; Adreno statistics
        // when a compiler is given, each distinct GLES file compiled once.
        public static List<ShaderCost> Measure(IEnumerable<BenchConfiguration> configurations, AdrenoCompiler adreno)
        {
            var adrenoByFile = new Dictionary<string, AdrenoResult>(StringComparer.Ordinal);
            var costs = new List<ShaderCost>();
            foreach (var c in configurations)
                foreach (var (role, shader, pass, keywords) in ShadersOf(c))
                {
                    var variant = ShaderCompiler.Compile(shader, pass, keywords.ToArray());
                    var frag = variant.Fragment;
                    AdrenoResult a = null;
                    if (adreno != null && !adrenoByFile.TryGetValue(frag.GlesPath, out a))
                        adrenoByFile[frag.GlesPath] = a = adreno.Run(frag.GlesPath, $"{shader} [{string.Join(" ", variant.Keywords)}]");
                    costs.Add(new ShaderCost
                    {
                        Configuration = c,
                        Role = role,
                        Shader = shader,
                        Pass = pass,
                        Keywords = variant.Keywords,
                        Spirv = frag.Stats,
                        Adreno = a,
                        GlesPath = frag.GlesPath,
                    });
                }
            return costs;
        }
    }
}
