#ifndef SAILINGPLUS_ARWATER_PLANAR_REFLECTION_INCLUDED
#define SAILINGPLUS_ARWATER_PLANAR_REFLECTION_INCLUDED

// Planar reflection (paper 3.2.1): the mirrored camera renders _ReflectionTex with the main camera's
// framing (oblique near plane = the water), so the water looks it up at its own screen UV, jittered
// by the water normal.

// Screen UV offset by the world normal's xz times distortion, clamped to the screen.
float2 ARWaterReflectionUV(float2 screenUV, half3 normalWS, half distortion)
{
    return saturate(screenUV + float2(normalWS.xz) * distortion);
}

// The reflection texture holds only the part of the full one the water reads (ReflectionViewport.cs): a screen UV
// of the full texture is found there at uv * transform.xy + transform.zw.
float2 ARWaterReflectionTextureUV(float2 screenUV, float4 transform)
{
    return screenUV * transform.xy + transform.zw;
}

// The reflection's weight where the texture holds something: the reflection camera clears to transparent black,
// and the objects and background it draws are opaque, so alpha says whether anything was mirrored there. Where
// nothing was, the water shows what is behind it instead of a black reflection (weight 0).
half ARWaterReflectionCover(half k, half reflectionAlpha)
{
    return k * saturate(reflectionAlpha);
}

#endif // SAILINGPLUS_ARWATER_PLANAR_REFLECTION_INCLUDED
