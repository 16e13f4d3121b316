#ifndef SAILINGPLUS_ARWATER_RIPPLES_NORMAL_INCLUDED
#define SAILINGPLUS_ARWATER_RIPPLES_NORMAL_INCLUDED

// The ripple simulation's slope added to a tangent-space normal (the water's flow normal, or the flat one): the
// surface z = h(x, y) has the normal (-dh/dx, -dh/dy, 1), and adding slopes keeps both the flow's and the
// ripples' detail (partial-derivative blending). slope: dh/dx and dh/dy along the tangent and bitangent, world units.
half3 ARWaterAddRippleSlope(half3 normalTS, half2 slope)
{
    return normalize(half3(normalTS.xy * (1.0 / max(normalTS.z, 1e-3)) - slope, 1.0));
}

// The flow's lookup (metres across the water) moved by the ripples, so the caustics the normal map carries move as
// the light a slope s refracts, which lands depth * s * (1 - 1 / 1.33) away; the water pretends the 0.2 m depth of
// CausticsPlane's default. Without ripples (slope 0) the lookup is the flow's own.
#define ARWATER_RIPPLE_FLOW_SHIFT (0.2 * (1.0 - 1.0 / 1.33))

float2 ARWaterRippleFlowUV(float2 uv, half2 slope)
{
    return uv + float2(slope) * ARWATER_RIPPLE_FLOW_SHIFT;
}

#endif // SAILINGPLUS_ARWATER_RIPPLES_NORMAL_INCLUDED
