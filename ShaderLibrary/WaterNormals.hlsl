#ifndef SAILINGPLUS_ARWATER_WATER_NORMALS_INCLUDED
#define SAILINGPLUS_ARWATER_WATER_NORMALS_INCLUDED

// The water normal every effect uses (paper 3.1: the distorted normals place and jitter reflection,
// refraction and caustics). Pure functions; the sampling lives in FlowNormals.hlsl.

// The shipped normal map's texel (Textures/WaterWaves.png, imported as data rather than as a Normal map, so no
// platform re-encodes it and its B keeps the caustics): RG = the ripples' slope, -dh/du and -dh/dv, that is the
// normal scaled to z = 1. Slopes blend exactly (the two phases' weighted slopes are the slope of their weighted
// heights, and a mip's average is its heights' slope) and need no square root. strength scales the slope; the
// result is not unit length (ARWaterBlendFlowNormals normalises).
half3 ARWaterUnpackNormalRG(half2 packedXY, half strength)
{
    half2 slope = packedXY * 2.0 - 1.0;
    return half3(slope * strength, 1.0);
}

// Blends the two phases' unpacked tangent-space normals by their flow weights (which sum to 1).
// z is kept >= 1e-3 so a broken normal map (all zero) still gives a unit normal, never NaN.
half3 ARWaterBlendFlowNormals(half3 normalA, half weightA, half3 normalB, half weightB)
{
    half3 blended = normalA * weightA + normalB * weightB;
    blended.z = max(blended.z, half(1e-3));
    return normalize(blended);
}

// Tangent space to world space with the interpolated frame; normalised.
half3 ARWaterNormalTangentToWorld(half3 normalTS, half3 tangentWS, half3 bitangentWS, half3 normalWS)
{
    return normalize(normalTS.x * tangentWS + normalTS.y * bitangentWS + normalTS.z * normalWS);
}

#endif // SAILINGPLUS_ARWATER_WATER_NORMALS_INCLUDED
