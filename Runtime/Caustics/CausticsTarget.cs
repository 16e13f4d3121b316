namespace SailingPlus.ARWater
{
    /// <summary>Where the caustics are drawn (<see cref="WaterSurface.causticsTarget"/>).</summary>
    public enum CausticsTarget
    {
        /// <summary>
        /// The water lights what it shows through itself: no extra pass, inside its outline; needs refraction.
        /// </summary>
        Water = 0,
        /// <summary>
        /// The paper's ground plane: a <see cref="CausticsPlane"/> under the water draws them additively.
        /// </summary>
        Plane = 1,
    }
}
