namespace SailingPlus.ARWater
{
    /// <summary>
    /// How the water reflects (matches the shader's <c>[KeywordEnum(Off, Planar, Analytic)] _Reflection</c>).
    /// </summary>
    public enum ReflectionMode
    {
        /// <summary>No reflection.</summary>
        Off = 0,
        /// <summary>A second camera renders the mirrored scene (boats and the background plane).</summary>
        Planar = 1,
        /// <summary>The shader intersects the reflected ray with the background plane: no second camera.</summary>
        Analytic = 2,
    }
}
