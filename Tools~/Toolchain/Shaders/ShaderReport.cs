using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;

namespace SailingPlus.ARWater.Tools.Shaders
{
    // Texture samples per fragment allowed for each shader with every effect on (Tools~/DESIGN.md): the effects,
    // plus exactly what an optional tier that C# switches on adds (URP's depth texture at the refracted UV for the
    // leak test: 1; the depth tier: URP's depth texture and the real world's depth image at the fragment, 2). So the
    // water's budget is 7 for the effects (the caustics moved into the water pass: 2, instead of the plane's 4 in a
    // pass of their own), 8 with the leak test and 10 with the depth tier too.
    public static class ShaderBudgets
    {
        public static readonly IReadOnlyDictionary<string, int> FragmentSamples = new Dictionary<string, int>
        {
            ["Sailing+/AR Water/Water"] = 5,          // flow map 1, normal map 2 (with the caustics in B), refraction 1, reflection 1
            ["Sailing+/AR Water/Caustics"] = 4,       // sun-map mode: flow map 1, normal map 2, sun map 1 (baked: 3)
            ["Sailing+/AR Water/Background Plane"] = 1,
            ["Hidden/Sailing+/AR Water/Ripples"] = 5,   // the step: the cell and its 4 neighbours (Load); the sources: the cell
        };

        // Per shader: the keywords of optional tiers and the samples each may add to FragmentSamples.
        public static readonly IReadOnlyDictionary<string, IReadOnlyDictionary<string, int>> TierSamples = new Dictionary<string, IReadOnlyDictionary<string, int>>
        {
            // URP's depth texture at the refracted UV (no leaks); at the fragment, with the real world's depth image
            // there (the depth tier: the thickness, and the virtual objects in front); the ripple simulation's state
            // (_RIPPLES, WaterRipples)
            ["Sailing+/AR Water/Water"] = new Dictionary<string, int> { ["_REFRACTION_DEPTH"] = 1, ["_DEPTH"] = 2, ["_RIPPLES"] = 1 },
        };

        // The budget of one variant: its shader's, plus the samples of every optional tier it has on.
        public static int Budget(CompiledVariant variant, int shaderBudget, IReadOnlyDictionary<string, IReadOnlyDictionary<string, int>> tiers = null)
        {
            tiers ??= TierSamples;
            int budget = shaderBudget;
            if (tiers.TryGetValue(variant.ShaderName, out var extra))
                foreach (string keyword in variant.Keywords)
                    if (extra.TryGetValue(keyword, out int samples)) budget += samples;
            return budget;
        }

        // One line per variant over its budget, or of a shader with no budget.
        public static List<string> Violations(IEnumerable<CompiledVariant> variants, IReadOnlyDictionary<string, int> budgets = null,
            IReadOnlyDictionary<string, IReadOnlyDictionary<string, int>> tiers = null)
        {
            budgets ??= FragmentSamples;
            var violations = new List<string>();
            foreach (var v in variants)
            {
                if (!budgets.TryGetValue(v.ShaderName, out int shaderBudget))
                {
                    violations.Add($"{v}: shader '{v.ShaderName}' has no texture-sample budget");
                    continue;
                }
                int budget = Budget(v, shaderBudget, tiers);
                int samples = v.Fragment.Stats.TextureSamples;
                if (samples > budget) violations.Add($"{v}: {samples} texture samples per fragment, budget {budget}");
            }
            return violations;
        }

        // "Water <= 5 (+1 with _REFRACTION_DEPTH, +2 with _DEPTH, +1 with _RIPPLES)" for the report.
        public static string Describe(string shader, int budget)
        {
            string text = $"{shader} <= {budget}";
            if (TierSamples.TryGetValue(shader, out var extra) && extra.Count > 0)
                text += " (" + string.Join(", ", extra.Select(kv => $"+{kv.Value} with {kv.Key}")) + ")";
            return text;
        }
    }

    // The SRP Batcher needs one UnityPerMaterial layout in every pass and variant of a shader. Compared on
    // the declared blocks (glslang -Od keeps every block, used or not): member names, types and offsets.
    public static class CbufferLayout
    {
        public const string MaterialBlock = "UnityPerMaterial";

        public sealed class ShaderLayout
        {
            public string ShaderName;
            public UniformBlock Reference;     // null when no stage declares the block
            public int Passes;
            public int Variants;
            public readonly List<string> Differences = new List<string>();
            public bool Identical => Reference != null && Differences.Count == 0;
        }

        public static List<ShaderLayout> Compare(IEnumerable<CompiledVariant> variants, string block = MaterialBlock)
        {
            var result = new List<ShaderLayout>();
            foreach (var group in variants.GroupBy(v => v.ShaderName))
            {
                var layout = new ShaderLayout
                {
                    ShaderName = group.Key,
                    Passes = group.Select(v => v.Pass).Distinct().Count(),
                    Variants = group.Count(),
                };
                string referenceFrom = null;
                foreach (var v in group)
                    foreach (var stage in new[] { v.Vertex, v.Fragment })
                    {
                        var b = stage.DeclaredReflection.Block(block);
                        string where = $"{v} {stage.Stage.ToString().ToLowerInvariant()}";
                        if (b == null) { layout.Differences.Add($"{where}: no {block} block"); continue; }
                        if (layout.Reference == null) { layout.Reference = b; referenceFrom = where; continue; }
                        if (b.Layout != layout.Reference.Layout || b.Size != layout.Reference.Size)
                            layout.Differences.Add($"{where}: {block} is {{{b.Layout}}} ({b.Size} bytes), {referenceFrom} has {{{layout.Reference.Layout}}} ({layout.Reference.Size} bytes)");
                    }
                result.Add(layout);
            }
            return result;
        }
    }

    public static class ShaderReport
    {
        // Per variant: texture samples and arithmetic instructions of the optimised SPIR-V (fragment and
        // vertex), then per shader whether UnityPerMaterial is identical, then the sample budgets.
        public static string Format(IReadOnlyList<CompiledVariant> variants)
        {
            var sb = new StringBuilder();
            int shaderWidth = Math.Max(6, variants.Select(v => v.ShaderName.Length).DefaultIfEmpty(0).Max());
            int passWidth = Math.Max(4, variants.Select(v => v.Pass.Length).DefaultIfEmpty(0).Max());
            int variantWidth = Math.Max(7, variants.Select(v => Variant(v).Length).DefaultIfEmpty(0).Max());
            sb.AppendLine($"{"shader".PadRight(shaderWidth)}  {"pass".PadRight(passWidth)}  {"variant".PadRight(variantWidth)}  frag-samples  frag-arith  vert-samples  vert-arith");
            foreach (var v in variants.OrderBy(v => v.ShaderName, StringComparer.Ordinal).ThenBy(v => v.Pass, StringComparer.Ordinal).ThenBy(Variant, StringComparer.Ordinal))
            {
                sb.AppendLine($"{v.ShaderName.PadRight(shaderWidth)}  {v.Pass.PadRight(passWidth)}  {Variant(v).PadRight(variantWidth)}  " +
                              $"{v.Fragment.Stats.TextureSamples,12}  {v.Fragment.Stats.Arithmetic,10}  {v.Vertex.Stats.TextureSamples,12}  {v.Vertex.Stats.Arithmetic,10}");
            }
            sb.AppendLine();
            foreach (var layout in CbufferLayout.Compare(variants))
            {
                if (layout.Identical)
                    sb.AppendLine($"{CbufferLayout.MaterialBlock} of {layout.ShaderName}: identical in {layout.Passes} pass(es), {layout.Variants} variant(s), both stages " +
                                  $"({layout.Reference.Members.Count} members, {layout.Reference.Size} bytes)");
                else
                {
                    sb.AppendLine($"{CbufferLayout.MaterialBlock} of {layout.ShaderName}: NOT identical");
                    foreach (string d in layout.Differences) sb.AppendLine("  " + d);
                }
            }
            var budget = ShaderBudgets.Violations(variants);
            sb.AppendLine(budget.Count == 0
                ? "texture-sample budgets: " + string.Join(", ", ShaderBudgets.FragmentSamples.Select(kv => ShaderBudgets.Describe(kv.Key, kv.Value))) + ": ok"
                : "texture-sample budgets exceeded:\n  " + string.Join("\n  ", budget));
            return sb.ToString();
        }

        static string Variant(CompiledVariant v) => v.Keywords.Count == 0 ? "(no keywords)" : string.Join(" ", v.Keywords);
    }
}
