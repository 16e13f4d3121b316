namespace SailingPlus.ARWater
{
    /// <summary>How much the water may cost; the tier caps what the effect toggles ask for.</summary>
    public enum WaterQuality
    {
        /// <summary>One pass, no second camera: analytic background reflection, no caustics.</summary>
        Low = 0,
        /// <summary>
        /// Planar reflection at up to half width and height (the paper's quarter resolution), no caustics.
        /// </summary>
        Medium = 1,
        /// <summary>Everything the toggles ask for, at the configured reflection resolution.</summary>
        High = 2,
    }
}
