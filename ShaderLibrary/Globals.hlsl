#ifndef SAILINGPLUS_ARWATER_GLOBALS_INCLUDED
#define SAILINGPLUS_ARWATER_GLOBALS_INCLUDED

// The package's global shader inputs (Shader.SetGlobal*, prefixed _ARWater; Tools~/DESIGN.md, "Globals").
// Outside UnityPerMaterial on purpose: they are per frame, not per material.

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"

// Screen-aligned copy of this frame's camera image (ARCameraFeed).
TEXTURE2D(_ARWaterCameraFeedTex);
SAMPLER(sampler_ARWaterCameraFeedTex);

// The depth tier (EnvironmentDepthImage, published by ARWaterDepth): the real world's depth image that AR Foundation's
// camera background wrote into the depth buffer this frame (the occlusion manager's environmentDepthTexture, eye
// depth in metres in r, sampled with its own sampler state as the background samples it; a float texture: highp on
// GLES); its UV from the screen UV (ARWaterEnvironmentDepthUV with the rows U and V of the background's display
// transform); Params x: 1 while an image is published (0 before the first one and without depth: Shader globals never
// set read 0), y: the camera's forward scale the background multiplies the depth by.
TEXTURE2D_FLOAT(_ARWaterEnvironmentDepthTex);
SAMPLER(sampler_ARWaterEnvironmentDepthTex);
float4 _ARWaterEnvironmentDepthU;
float4 _ARWaterEnvironmentDepthV;
float4 _ARWaterEnvironmentDepthParams;

#endif // SAILINGPLUS_ARWATER_GLOBALS_INCLUDED
