namespace SailingPlus.ARWater
{
    /// <summary>The effects asked for on the water's inspector, before the tier and problems cap them.</summary>
    public struct WaterEffectToggles
    {
        /// <summary>Flow-map distorted normals.</summary>
        public bool distortion;
        /// <summary>Screen-space refraction of what is under the water.</summary>
        public bool refraction;
        /// <summary>The reflection asked for.</summary>
        public ReflectionMode reflection;
        /// <summary>Caustics.</summary>
        public bool caustics;

        /// <summary>The toggles as given.</summary>
        /// <param name="distortion">Flow-map distorted normals.</param>
        /// <param name="refraction">Screen-space refraction.</param>
        /// <param name="reflection">The reflection asked for.</param>
        /// <param name="caustics">Caustics.</param>
        public WaterEffectToggles(bool distortion, bool refraction, ReflectionMode reflection, bool caustics)
        {
            this.distortion = distortion;
            this.refraction = refraction;
            this.reflection = reflection;
            this.caustics = caustics;
        }
    }

    /// <summary>The effects that run: the toggles, capped by the quality tier and by what is missing.</summary>
    public struct WaterEffects : System.IEquatable<WaterEffects>
    {
        /// <summary>Flow-map distorted normals run.</summary>
        public bool distortion;
        /// <summary>Refraction runs.</summary>
        public bool refraction;
        /// <summary>The reflection that runs.</summary>
        public ReflectionMode reflection;
        /// <summary>Caustics run.</summary>
        public bool caustics;
        /// <summary>The largest planar reflection texture scale (per axis) the tier allows.</summary>
        public float maximumReflectionScale;

        /// <summary>True when the planar reflection's second camera renders.</summary>
        public bool needsReflectionCamera => reflection == ReflectionMode.Planar;

        /// <summary>True when every field is equal.</summary>
        /// <param name="other">The effects to compare with.</param>
        /// <returns>True when every field is equal.</returns>
        public bool Equals(WaterEffects other)
            => distortion == other.distortion && refraction == other.refraction && reflection == other.reflection
               && caustics == other.caustics && maximumReflectionScale.Equals(other.maximumReflectionScale);

        /// <inheritdoc/>
        public override bool Equals(object obj) => obj is WaterEffects other && Equals(other);

        /// <inheritdoc/>
        public override int GetHashCode() => System.HashCode.Combine(distortion, refraction, reflection, caustics, maximumReflectionScale);

        /// <summary>The Medium tier's largest reflection texture scale per axis (a quarter of the pixels).</summary>
        public const float MediumReflectionScale = 0.5f;

        /// <summary>The reflection a quality tier allows for the one asked for: Low has no second camera.</summary>
        /// <param name="quality">The tier.</param>
        /// <param name="reflection">The reflection asked for.</param>
        /// <returns><see cref="ReflectionMode.Analytic"/> for Planar on Low, otherwise <paramref name="reflection"/>.</returns>
        public static ReflectionMode TierReflection(WaterQuality quality, ReflectionMode reflection)
            => quality == WaterQuality.Low && reflection == ReflectionMode.Planar ? ReflectionMode.Analytic : reflection;

        /// <summary>The effects that run for a tier, the toggles and the water's problems.</summary>
        /// <param name="quality">The tier, which caps the toggles.</param>
        /// <param name="toggles">What is asked for.</param>
        /// <param name="problems">What is wrong: a fatal problem turns everything off, others the effects they break.</param>
        /// <returns>The effects that run.</returns>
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

            // Flow, normals and the caustics they carry come from these two maps; without them both effects would
            // sample the shader's defaults.
            if ((problems & (WaterProblems.MissingFlowMap | WaterProblems.MissingNormalMap)) != 0)
            {
                effects.distortion = false;
                effects.caustics = false;
            }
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
