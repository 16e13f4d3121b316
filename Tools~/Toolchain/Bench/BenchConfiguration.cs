using System;
using System.Collections.Generic;
using System.Linq;

namespace SailingPlus.ARWater.Tools.Bench
{
    // One configuration the bench measures: which effects are on, hence which shader variants draw and
    // whether the planar reflection pass (the second camera) runs.
    public sealed class BenchConfiguration
    {
        public const string WaterShader = "Water";
        public const string WaterPass = "ARWaterForward";
        public const string CausticsShader = "Caustics";
        public const string CausticsPass = "ARWaterCaustics";
        public const string BackgroundPlaneShader = "BackgroundPlane";
        public const string BackgroundPlanePass = "ARWaterBackgroundPlane";

        public string Id { get; }
        public string Label { get; }
        // The row of the paper's Table 1 this configuration repeats (null: not in Table 1).
        public string PaperRow { get; }
        // Added by the bench to answer a question Table 1 cannot (the cost of distortion where it matters).
        public bool Supplementary { get; }
        public bool Distortion { get; }
        public bool Refraction { get; }
        public ReflectionMode Reflection { get; }
        public bool Caustics { get; }
        // The optional depth tier (not in the paper): a phone whose depth reaches URP's depth texture (ARWaterDepth's
        // DepthTexture level): _DEPTH on the water, the depth texture copied after the opaques.
        public bool Depth { get; }
        // A WaterRipples on the water (not in the paper): its simulation passes each frame and the water's _RIPPLES sample.
        public bool Ripples { get; }
        // URP asset's Opaque Downsampling, in the preview's terms (FrameSettings.OpaqueDownsampling): 2 = 2x Bilinear, the
        // sample's and URP's default; 1 = None.
        public int OpaqueDownsampling { get; }

        public BenchConfiguration(string id, string label, string paperRow, bool supplementary,
            bool distortion, bool refraction, ReflectionMode reflection, bool caustics, bool depth = false, bool ripples = false,
            int opaqueDownsampling = 2)
        {
            OpaqueDownsampling = opaqueDownsampling;
            Ripples = ripples;
            Id = id;
            Label = label;
            PaperRow = paperRow;
            Supplementary = supplementary;
            Distortion = distortion;
            Refraction = refraction;
            Reflection = reflection;
            Caustics = caustics;
            Depth = depth;
        }

        // Caustics without refraction (Table 1's own "Caustics" row) are the paper's ground plane in its sun-map mode: the
        // water's own caustics light what refraction shows, so with refraction on the water draws them itself.
        public bool CausticsOnPlane => Caustics && !Refraction;

        // The planar tier renders the mirrored scene with a second camera first; the analytic tier does not.
        public bool ReflectionPass => Reflection == ReflectionMode.Planar;

        // The water material's keywords as WaterSurface sets them, from the package's own rules (WaterEffects.Resolve,
        // WaterKeywords.For) on the High tier, with URP's opaque and depth textures on as in the sample: refraction from
        // the opaque texture with its leak test, the water's own caustics unless they are on the plane.
        public IReadOnlyList<string> WaterKeywords
        {
            get
            {
                var keywords = SailingPlus.ARWater.WaterKeywords.For(Effects, RefractionSource.OpaqueTexture,
                    Depth ? EnvironmentDepthLevel.DepthTexture : EnvironmentDepthLevel.None, depthTexture: true,
                    CausticsOnPlane ? CausticsTarget.Plane : CausticsTarget.Water);
                var list = SailingPlus.ARWater.WaterKeywords.All.Where(keywords.IsEnabled).ToList();
                // WaterRipples' rule (RipplesKeywords): on while it simulates.
                if (RipplesKeywords.Ripples(Ripples, Ripples ? UnityEngine.Texture2D.blackTexture : null)) list.Add(ShaderIDs.KeywordRipples);
                return list;
            }
        }

        // The effects WaterSurface resolves from these toggles on the High tier.
        WaterEffects Effects => WaterEffects.Resolve(WaterQuality.High, new WaterEffectToggles(Distortion, Refraction, Reflection, Caustics), WaterProblems.None);

        // The caustics plane's keywords as CausticsPlane sets them from the water's effects (CausticsKeywords), in the
        // paper's sun-map mode (the bench's material setting), or null when the plane is not drawn: CausticsPlane
        // disables its renderer unless the water's caustics target it.
        public IReadOnlyList<string> CausticsKeywords
        {
            get
            {
                if (!CausticsOnPlane) return null;
                var keywords = new List<string>();
                if (SailingPlus.ARWater.CausticsKeywords.Distortion(Effects)) keywords.Add(ShaderIDs.KeywordDistortion);
                if (SailingPlus.ARWater.CausticsKeywords.Caustics(Effects)) keywords.Add(ShaderIDs.KeywordCaustics);
                keywords.Add(ShaderIDs.KeywordCausticsModeSunMap);
                return keywords;
            }
        }

        // What is on, in words ("distortion + refraction + planar reflection + caustics", "no effects").
        public string EffectsText
        {
            get
            {
                var on = new List<string>();
                if (Distortion) on.Add("distortion");
                if (Refraction) on.Add("refraction");
                if (Reflection != ReflectionMode.Off) on.Add(Reflection.ToString().ToLowerInvariant() + " reflection");
                if (Caustics) on.Add("caustics");
                if (Depth) on.Add("depth tier");
                if (Ripples) on.Add("ripples");
                return on.Count == 0 ? "no effects" : string.Join(" + ", on);
            }
        }

        public override string ToString() => Id;

        public const string BaseId = "base";

        // The paper's configurations (section 4, Table 1 rows and the full stack), the low quality tier, two rows
        // that measure distortion where refraction and reflection read the normals too ("distortion" alone measures
        // the flow and the main light's glint, the only other reader), and the full stack with the depth tier.
        public static readonly IReadOnlyList<BenchConfiguration> All = new[]
        {
            new BenchConfiguration(BaseId, "Base shader (no effects)", null, false, false, false, ReflectionMode.Off, false),
            new BenchConfiguration("distortion", "Texture distortion", "Texture Distortion", false, true, false, ReflectionMode.Off, false),
            new BenchConfiguration("refraction", "Refraction", "Refraction", false, false, true, ReflectionMode.Off, false),
            new BenchConfiguration("reflection", "Planar reflection (with its reflection pass)", "Reflection", false, false, false, ReflectionMode.Planar, false),
            new BenchConfiguration("caustics", "Caustics", "Caustics", false, false, false, ReflectionMode.Off, true),
            new BenchConfiguration("all", "All effects", "All effects", false, true, true, ReflectionMode.Planar, true),
            // WaterQuality.Low (Runtime/Water/WaterEffects.cs, WaterEffects.Resolve): planar becomes analytic, caustics off.
            new BenchConfiguration("low", "Low tier (analytic background reflection, no second camera)", null, false, true, true, ReflectionMode.Analytic, false),
            new BenchConfiguration("refr-refl", "Refraction + reflection, no distortion", null, true, false, true, ReflectionMode.Planar, false),
            new BenchConfiguration("refr-refl-dist", "Refraction + reflection + distortion", null, true, true, true, ReflectionMode.Planar, false),
            // All effects on a phone with depth: what the depth tier adds (its depth texture and depth image samples and math, URP's depth copy).
            new BenchConfiguration("depth", "All effects with the depth tier (the phone's depth in URP's depth texture)", null, false, true, true, ReflectionMode.Planar, true, depth: true),
            new BenchConfiguration("ripples", "All effects with ripples (WaterRipples: a boat's wake and a tap's ring)", null, false, true, true, ReflectionMode.Planar, true, ripples: true),
            // All effects with URP's opaque texture at the camera's size: what 2x Bilinear downsampling saves refraction.
            new BenchConfiguration(OpaqueFullId, "All effects, URP's opaque texture not downsampled (Opaque Downsampling None)", null, true, true, true, ReflectionMode.Planar, true, opaqueDownsampling: 1),
        };

        public const string OpaqueFullId = "all-opaque-full";

        public static BenchConfiguration Base => Find(BaseId);

        public static BenchConfiguration Find(string id)
            => All.FirstOrDefault(c => c.Id == id) ?? throw new ArgumentException($"no bench configuration '{id}' (known: {string.Join(", ", All.Select(c => c.Id))})");
    }
}
