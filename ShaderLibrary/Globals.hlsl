#ifndef SAILINGPLUS_ARWATER_GLOBALS_INCLUDED
#define SAILINGPLUS_ARWATER_GLOBALS_INCLUDED

// The package's global shader inputs (Shader.SetGlobal*, prefixed _ARWater; Tools~/DESIGN.md, "Globals").
// Outside UnityPerMaterial on purpose: they are per frame, not per material.

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"

// Screen-aligned copy of this frame's camera image (ARCameraFeed).
TEXTURE2D(_ARWaterCameraFeedTex);
SAMPLER(sampler_ARWaterCameraFeedTex);

#endif // SAILINGPLUS_ARWATER_GLOBALS_INCLUDED
