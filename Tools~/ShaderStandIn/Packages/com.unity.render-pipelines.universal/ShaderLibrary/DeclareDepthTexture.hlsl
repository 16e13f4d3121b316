// Stand-in of URP 17's DeclareDepthTexture.hlsl: the camera's depth texture (URP's "Depth Texture"), raw device
// depth (reversed Z on Vulkan). Simplification: SampleSceneDepth samples at the given UV; URP also clamps it for
// dynamic resolution (ClampAndScaleUVForBilinear with _CameraDepthTexture_TexelSize) and transforms it for XR,
// both identities for the package's cameras.
#ifndef UNITY_DECLARE_DEPTH_TEXTURE_INCLUDED
#define UNITY_DECLARE_DEPTH_TEXTURE_INCLUDED

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"
#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/GlobalSamplers.hlsl"

TEXTURE2D_X_FLOAT(_CameraDepthTexture);

float SampleSceneDepth(float2 uv)
{
    return SAMPLE_TEXTURE2D_X(_CameraDepthTexture, sampler_PointClamp, uv).r;
}

#endif // UNITY_DECLARE_DEPTH_TEXTURE_INCLUDED
