#ifndef SAILINGPLUS_ARWATER_ANALYTIC_BACKGROUND_INCLUDED
#define SAILINGPLUS_ARWATER_ANALYTIC_BACKGROUND_INCLUDED

// The paper's "first solution" for reflecting the real world (3.2.1, AR specific extensions): the camera
// image is treated as lying on a vertical background plane; the view ray is reflected at the water and
// intersected with that plane, and the camera image is looked up where it meets it. The image lies on the
// plane as the planar tier's background quad shows it (same pose, size and UV layout), so both tiers
// reflect the same picture. A low tier that needs no second camera.

// For flat water the reflected view ray through a water point p comes from the camera's mirror image C', so the point
// where it meets the plane, H = C' + (p - C') k / w, and the quad UV there are projective in p: their numerators and
// the denominator w are affine in p and interpolate exactly across the water. The vertex stage computes them
// (ARWaterBackgroundUVVertex), the fragment stage divides (ARWaterBackgroundUVFragment); the ripples move the lookup
// by an offset, as the planar tier's. A handful of instructions per fragment instead of a ray-plane intersection.

// plane = (n.xyz, d) with unit n towards the camera: points p on it satisfy dot(n, p) + d = 0; u, v = the water's
// _BackgroundU/V (BackgroundOrbit.PlaneUVMapping): the quad UV at a world point H on the plane is
// (dot(H, u.xyz) + u.w, dot(H, v.xyz) + v.w). waterNormalWS: the water plane's unit normal (the mesh's).
// Returns (u * w, v * w, w, side): w = dot(n, p - C') < 0 where the mirrored ray heads into the plane, side =
// dot(n, p) + d >= 0 where the water point is on the camera's side of it. Float throughout: metres-away hits.
float4 ARWaterBackgroundUVVertex(float3 positionWS, float3 cameraWS, float3 waterNormalWS, float4 plane, float4 u, float4 v)
{
    float3 mirrored = cameraWS - 2.0 * dot(cameraWS - positionWS, waterNormalWS) * waterNormalWS;
    float3 ray = positionWS - mirrored;
    float w = dot(plane.xyz, ray);
    float k = -(dot(plane.xyz, mirrored) + plane.w);
    float3 hitTimesW = mirrored * w + ray * k;
    return float4(dot(hitTimesW, u.xyz) + u.w * w, dot(hitTimesW, v.xyz) + v.w * w, w, dot(plane.xyz, positionWS) + plane.w);
}

// The interpolated ARWaterBackgroundUVVertex divided out, moved by offset (the ripples: normalWS.xz times
// _ReflectionDistortion); edgeFade = width of the fade towards the quad's edges in UV (_BackgroundFade).
// Returns xy = uv clamped to [0, 1], z = visibility: 0 where the mirrored ray misses the plane (or meets it behind the
// water point) or lands off the quad, rising to 1 over edgeFade inside its edges.
float3 ARWaterBackgroundUVFragment(float4 homogeneous, float2 offset, half edgeFade)
{
    float hit = step(homogeneous.z, -1e-6) * step(0.0, homogeneous.w);
    float2 uv = homogeneous.xy / min(homogeneous.z, -1e-6) + offset;
    float2 edge = min(uv, 1.0 - uv);
    float fade = saturate(min(edge.x, edge.y) / max(float(edgeFade), 1e-4));
    return float3(saturate(uv), fade * hit);
}

#endif // SAILINGPLUS_ARWATER_ANALYTIC_BACKGROUND_INCLUDED
