#ifndef SAILINGPLUS_ARWATER_ANALYTIC_BACKGROUND_INCLUDED
#define SAILINGPLUS_ARWATER_ANALYTIC_BACKGROUND_INCLUDED

// The paper's "first solution" for reflecting the real world (3.2.1, AR specific extensions): the camera
// image is treated as lying on a vertical background plane; the view ray is reflected at the water and
// intersected with that plane, and the camera image is looked up where it meets it. The image lies on the
// plane as the planar tier's background quad shows it (same pose, size and UV layout), so both tiers
// reflect the same picture. A low tier that needs no second camera.

// plane = (n.xyz, d) with unit n towards the camera: points p on it satisfy dot(n, p) + d = 0. incidentWS: the unit
// view ray from the camera to the water point (the pass's -viewDirWS, not normalised again here).
// Returns xyz = hit point, w = 1 when the reflected ray meets the plane in front of the water point, else 0.
float4 ARWaterAnalyticBackgroundHit(float3 positionWS, float3 incidentWS, half3 normalWS, float4 plane)
{
    float3 reflected = reflect(incidentWS, float3(normalWS));
    float towards = -dot(plane.xyz, reflected);          // > 0: the ray heads into the plane
    float side = dot(plane.xyz, positionWS) + plane.w;     // > 0: the water point is on the camera side
    float t = side / max(towards, 1e-5);
    float hit = step(1e-5, towards) * step(0.0, side);
    return float4(positionWS + reflected * t, hit);
}

// The background quad's UV at a world point on the plane: uv = (dot(p, u.xyz) + u.w, dot(p, v.xyz) + v.w)
// (u, v = the water's _BackgroundU/V, BackgroundOrbit.PlaneUVMapping); edgeFade = width of the fade towards the
// quad's edges in UV (_BackgroundFade). Float throughout: hit points metres away need the precision.
// Returns xy = uv clamped to [0, 1], z = visibility: 0 off the quad, rising to 1 over edgeFade inside its edges.
float3 ARWaterBackgroundUV(float3 hitWS, float4 u, float4 v, half edgeFade)
{
    float2 uv = float2(dot(hitWS, u.xyz) + u.w, dot(hitWS, v.xyz) + v.w);
    float2 edge = min(uv, 1.0 - uv);
    float fade = saturate(min(edge.x, edge.y) / max(float(edgeFade), 1e-4));
    return float3(saturate(uv), fade);
}

#endif // SAILINGPLUS_ARWATER_ANALYTIC_BACKGROUND_INCLUDED
