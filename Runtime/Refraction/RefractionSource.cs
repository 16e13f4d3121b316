namespace SailingPlus.ARWater
{
    /// <summary>What the refraction samples for a camera (<see cref="WaterSurface.refractionSource"/>).</summary>
    public enum RefractionSource
    {
        /// <summary>Refraction is off, or there is nothing to sample.</summary>
        None = 0,
        /// <summary>URP's opaque texture: the camera image, opaque boats and caustics.</summary>
        OpaqueTexture = 1,
        /// <summary>
        /// The copy of the AR camera image (<c>ARCameraFeed</c>), when the opaque texture is unavailable.
        /// </summary>
        CameraFeed = 2,
    }
}
