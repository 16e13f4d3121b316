namespace SailingPlus.ARWater
{
    /// <summary>How much of the real world's depth a camera renders with (Tools~/DESIGN.md, "Depth tier").</summary>
    public enum EnvironmentDepthLevel
    {
        /// <summary>
        /// No real-world depth, as on the paper's phone: the water renders exactly as without the depth tier.
        /// </summary>
        None = 0,
        /// <summary>
        /// AR Foundation's background pass writes the real world's depth into the camera's depth buffer, so real
        /// objects in front of the water hide it, but URP's depth texture does not hold that depth: the water only
        /// pulls its depth test towards the camera, so the real surface it lies on does not hide it.
        /// </summary>
        DepthBuffer = 1,
        /// <summary>
        /// URP's depth texture holds it too: the depth tier (_DEPTH) scales refraction and absorption by the water's
        /// thickness and fades the water where a real object rises through it.
        /// </summary>
        DepthTexture = 2,
    }
}
