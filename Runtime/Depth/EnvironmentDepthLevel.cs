namespace SailingPlus.ARWater
{
    /// <summary>
    /// How much of the real world's depth a camera renders the water with (<see
    /// cref="WaterSurface.environmentDepth"/>).
    /// </summary>
    public enum EnvironmentDepthLevel
    {
        /// <summary>
        /// No real-world depth (as on the paper's phone): the water renders as without the depth tier.
        /// </summary>
        None = 0,
        /// <summary>
        /// Real objects in front of the water hide it (depth buffer), but the water cannot read their depth.
        /// </summary>
        DepthBuffer = 1,
        /// <summary>
        /// The full depth tier: refraction and colour follow the water's thickness, and real objects rising through it
        /// fade it.
        /// </summary>

        DepthTexture = 2,
    }
}
