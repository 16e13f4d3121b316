#ifndef SAILINGPLUS_ARWATER_WATER_DEPTH_INCLUDED
#define SAILINGPLUS_ARWATER_WATER_DEPTH_INCLUDED

// The optional depth tier (Tools~/DESIGN.md, "Depth tier"): what the water does with the real world's depth where
// the phone has one. The paper has none (Discussion: "the angle of refraction could be estimated by the depth
// texture ...", "every object is distorted the same amount"; Figure 1: deeper parts are less visible because the
// water absorbs the light). With an AROcclusionManager, AR Foundation's background pass writes the environment depth
// into the camera's depth buffer before the opaques, so URP's depth texture (copied after the opaques) holds the
// real surface behind each water fragment. Pure functions: the pass reads the depth texture and the camera.
//
// In AR the water lies on the real surface it was placed on, so that surface is about as far as the water itself
// (its depth is noisy by a few centimetres). The water therefore tests its depth against a surface pulled towards
// the camera by the fraction `bias` of its distance (ARWaterDepthTestPosition): the surface it lies on never hides
// it, real objects rising through it hide it only beyond that band, and in the far half of the band it fades
// (ARWaterDepthEdge) instead of being cut, which is the soft edge where an object pierces the surface; the near half
// keeps it fully visible, so the depth noise of the surface it lies on does not dim it.
//
// The pulled test cannot tell the real world's depth from the virtual objects' (both are in the depth buffer), so
// on its own the water would also draw over a virtual object up to the band in front of it (a boat's hull at the
// waterline). Where the real world's depth image is published too, the fragment tells them apart
// (ARWaterVirtualInFront): URP's depth texture holds the nearer of the real world and the virtual objects, the depth
// image the real world alone, the very values the background wrote (so its sensor noise cancels); where the depth
// texture is nearer, a virtual object is there, and if it is in front of the water fragment the water is hidden
// there, exactly as the regular depth test would hide it.

// A water vertex moved towards the camera by the fraction `bias` (in [0, 1]) of its distance: the same screen
// position, the eye depth times (1 - bias). A constant fraction keeps the pulled quad planar in screen space, so
// every fragment tests exactly at (1 - bias) of its own eye depth. bias 0 returns positionWS unchanged.
float3 ARWaterDepthTestPosition(float3 positionWS, float3 cameraPositionWS, float bias)
{
    return positionWS + (cameraPositionWS - positionWS) * saturate(bias);
}

// The signed water thickness along the view ray: how far behind the water fragment (eye depth waterEyeDepth, at
// viewDistance from the camera) the real surface lies (eye depth sceneEyeDepth, URP's LinearEyeDepth of the depth
// texture there). Eye depths scale along one ray by viewDistance / waterEyeDepth. Negative: the surface is in
// front of the water (an object rising through it, within the depth-test band).
float ARWaterThickness(float sceneEyeDepth, float waterEyeDepth, float viewDistance)
{
    return (sceneEyeDepth - waterEyeDepth) * viewDistance / max(waterEyeDepth, 1e-4);
}

// The soft edge: 1 where the real surface lies behind the water, on it or up to half the band bias * viewDistance in
// front of it (the depth image's noise around the surface the water lies on must not dim it), then falling to 0
// where it lies the whole band in front, which is where the pulled depth test hides the water: the water has faded
// out before the test cuts it. The pass multiplies its whole premultiplied output (and its refraction) by it.
half ARWaterDepthEdge(float thickness, float viewDistance, float bias)
{
    return half(saturate(2.0 + 2.0 * thickness / max(bias * viewDistance, 1e-5)));
}

// 1 where the depth texture holds the real world's depth, 0 where it holds the far clip value (rawFarClip:
// UNITY_RAW_FAR_CLIP_VALUE, 0 under reversed Z, 1 without). ARCore's background writes the far value wherever the
// depth image has no estimate (its 0 "unknown"), where a real object is nearer than the near plane, and everywhere
// before the first depth image: not deep water but unknown, so the pass multiplies the thickness by it and the
// water renders there as without depth (thickness 0: edge 1, the paper's refraction and cover). No branch.
float ARWaterDepthKnown(float rawSceneDepth, float rawFarClip)
{
    return step(1e-6, abs(rawSceneDepth - rawFarClip));
}

// Refraction offset factor from the thickness behind the water: 1 (the paper's offset) at the surface the water
// lies on, 1.5 at `scale` metres of water, approaching 2 for deep water (bounded, since a screen-space offset
// that grew with depth would sample far across the screen). Thickness in front of the water counts as 0.
half ARWaterDepthRefraction(float thickness, half scale)
{
    float t = max(thickness, 0.0);
    return half(1.0 + t / (t + max(float(scale), 1e-4)));
}

// Beer-Lambert absorption: how much of the tint covers what is seen through `thickness` metres of water, from the
// material's cover at the surface (the paper's _WaterColor.a): 1 - (1 - cover) * exp(-absorption * thickness).
// Thickness in front of the water counts as 0; a negative absorption as 0.
half ARWaterAbsorbedCover(half cover, float thickness, half absorption)
{
    float transmitted = exp(-max(float(absorption), 0.0) * max(thickness, 0.0));
    return half(1.0 - (1.0 - saturate(float(cover))) * transmitted);
}

// The depth image's UV of a screen UV: AR Foundation's display transform as ARCore's background applies it to its
// full-screen quad's UV ((u, v, 1, 0) * _UnityDisplayTransform, a row vector), given as its rows' first three
// columns: rowU = (m00, m10, m20), rowV = (m01, m11, m21) (EnvironmentDepthImage.DisplayUVRows, which also mirrors
// this function in C#).
float2 ARWaterEnvironmentDepthUV(float2 screenUV, float4 rowU, float4 rowV)
{
    float3 p = float3(screenUV, 1.0);
    return float2(dot(p, rowU.xyz), dot(p, rowV.xyz));
}

// Relative tolerance between the depth texture and the depth image where both hold the real world: the background
// wrote the depth buffer from the same texel, so only the depth buffer's quantisation, the eye-depth round trip and
// the filtering of two nearly equal UVs separate them (about 1e-5 of the distance); a virtual object nearer than
// the real world by more than this share of its distance counts as virtual (1 mm at 1 m: the waterline itself).
#define ARWATER_VIRTUAL_DEPTH_TOLERANCE 0.001

// 1 where the depth texture (sceneEyeDepth, the nearer of the real world and the virtual objects) holds a virtual
// object in front of the water fragment (its eye depth waterEyeDepth), else 0; the pass hides the water there. The
// real world's depth (realEyeDepth, the depth image times the forward scale) counts as the background wrote it:
// nearer than the near plane (nearPlane) or 0 (no estimate) it wrote the far clip value, so there anything the depth
// texture holds nearer than that is virtual. available (0 or 1): whether a depth image is published; 0 changes
// nothing (before the first depth image, or where the depth texture alone is known).
half ARWaterVirtualInFront(float sceneEyeDepth, float realEyeDepth, float waterEyeDepth, float nearPlane, float available)
{
    float realKnown = step(nearPlane, realEyeDepth);
    float isReal = realKnown * step(realEyeDepth * (1.0 - ARWATER_VIRTUAL_DEPTH_TOLERANCE), sceneEyeDepth);
    return half(saturate(available) * (1.0 - isReal) * step(sceneEyeDepth, waterEyeDepth));
}

#endif // SAILINGPLUS_ARWATER_WATER_DEPTH_INCLUDED
