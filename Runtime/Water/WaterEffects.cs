namespace SailingPlus.ARWater
{
    // What the user asks for on the WaterSurface inspector.
    public struct WaterEffectToggles
    {
        public bool distortion;
        public bool refraction;
        public ReflectionMode reflection;
        public bool caustics;

        public WaterEffectToggles(bool distortion, bool refraction, ReflectionMode reflection, bool caustics)
        {
            this.distortion = distortion;
            this.refraction = refraction;
            this.reflection = reflection;
            this.caustics = caustics;
        }
    }

    // What actually runs: the toggles, capped by the quality tier and by what is missing.
    public struct WaterEffects : System.IEquatable<WaterEffects>
    {
        public bool distortion;
        public bool refraction;
        public ReflectionMode reflection;
        public bool caustics;
        // Upper bound of PlanarReflection's texture scale (per axis) for this tier.
        public float maximumReflectionScale;

        public bool needsReflectionCamera => reflection == ReflectionMode.Planar;

        public bool Equals(WaterEffects other)
            => distortion == other.distortion && refraction == other.refraction && reflection == other.reflection
               && caustics == other.caustics && maximumReflectionScale.Equals(other.maximumReflectionScale);

        public override bool Equals(object obj) => obj is WaterEffects other && Equals(other);

        public override int GetHashCode() => System.HashCode.Combine(distortion, refraction, reflection, caustics, maximumReflectionScale);

        public const float MediumReflectionScale = 0.5f;

        // The reflection the quality tier allows for the one asked for: Low has no second camera.
        public static ReflectionMode TierReflection(WaterQuality quality, ReflectionMode reflection)
            => quality == WaterQuality.Low && reflection == ReflectionMode.Planar ? ReflectionMode.Analytic : reflection;

        public static WaterEffects Resolve(WaterQuality quality, WaterEffectToggles toggles, WaterProblems problems)
        {
            var effects = new WaterEffects
            {
                distortion = toggles.distortion,
                refraction = toggles.refraction,
                reflection = TierReflection(quality, toggles.reflection),
                caustics = toggles.caustics,
                maximumReflectionScale = 1f,
            };

            switch (quality)
            {
                case WaterQuality.Low:
                    effects.caustics = false;
                    break;
                case WaterQuality.Medium:
                    effects.caustics = false;
                    effects.maximumReflectionScale = MediumReflectionScale;
                    break;
            }

            if ((problems & WaterProblems.Fatal) != 0)
                return default;

            // Flow and normals come from these two maps; without them the distortion would sample the shader's flat defaults.
            if ((problems & (WaterProblems.MissingFlowMap | WaterProblems.MissingNormalMap)) != 0)
                effects.distortion = false;
            // The planar tier needs URP (RenderSingleCamera) and a PlanarReflection; the analytic one only the shader.
            if ((problems & (WaterProblems.PipelineNotUniversal | WaterProblems.MissingPlanarReflection)) != 0
                && effects.reflection == ReflectionMode.Planar)
                effects.reflection = ReflectionMode.Analytic;
            // Caustics model the sun straight above a level ground plane.
            if ((problems & WaterProblems.NotHorizontal) != 0)
                effects.caustics = false;
            return effects;
        }

        // Edit Mode renders no reflection camera: the planar tier shows the analytic reflection there.
        internal static WaterEffects InEditMode(WaterEffects effects)
        {
            if (effects.reflection == ReflectionMode.Planar) effects.reflection = ReflectionMode.Analytic;
            return effects;
        }
    }
}
