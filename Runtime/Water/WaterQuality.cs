namespace SailingPlus.ARWater
{
    /// <summary>How much the water may cost; the tier caps what the effect toggles ask for.</summary>
    public enum WaterQuality
    {
        /// <summary>One pass, no second camera: analytic background reflection, no caustics.</summary>
        Low = 0,
        /// <summary>Planar reflection at up to half width and height (the paper's quarter resolution), no caustics.</summary>
        Medium = 1,
        /// <summary>Everything the toggles ask for, at the configured reflection resolution.</summary>
        High = 2,
    }

    /// <summary>Where the caustics are drawn (<see cref="WaterSurface.causticsTarget"/>).</summary>
    public enum CausticsTarget
    {
        /// <summary>The water lights what it shows through itself: no extra pass, inside its outline; needs refraction.</summary>
        Water = 0,
        /// <summary>The paper's ground plane: a <see cref="CausticsPlane"/> under the water draws them additively.</summary>
        Plane = 1,
    }

    /// <summary>How the water reflects (matches the shader's <c>[KeywordEnum(Off, Planar, Analytic)] _Reflection</c>).</summary>
    public enum ReflectionMode
    {
        /// <summary>No reflection.</summary>
        Off = 0,
        /// <summary>A second camera renders the mirrored scene (boats and the background plane).</summary>
        Planar = 1,
        /// <summary>The shader intersects the reflected ray with the background plane: no second camera.</summary>
        Analytic = 2,
    }

    /// <summary>What the refraction samples for a camera (<see cref="WaterSurface.refractionSource"/>).</summary>
    public enum RefractionSource
    {
        /// <summary>Refraction is off, or there is nothing to sample.</summary>
        None = 0,
        /// <summary>URP's opaque texture: the camera image, opaque boats and caustics.</summary>
        OpaqueTexture = 1,
        /// <summary>The copy of the AR camera image (<c>ARCameraFeed</c>), when the opaque texture is unavailable.</summary>
        CameraFeed = 2,
    }
}
