// Stand-in of Core RP 17's Common.hlsl: the precision types of a mobile build and the Vulkan API macros.
// On mobile (SHADER_API_MOBILE) Core makes real = half and, with the unified precision model, half =
// min16float. glslang then decorates half math RelaxedPrecision and spirv-cross writes mediump for
// GLES 3.0, as Unity's mobile compile does. (glslang has no 16-bit half without extra flags, so half and
// float overloads of one function would collide: the stand-in declares one overload each. Only the
// spellings the shaders use are defined; an undefined half2 would still compile, as 32-bit float.)
#ifndef UNITY_COMMON_INCLUDED
#define UNITY_COMMON_INCLUDED

#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/API/Vulkan.hlsl"

#define half min16float
#define half3 min16float3
#define half4 min16float4

#define real half
#define real3 half3
#define real4 half4

// Raw device depth to eye depth (view-space distance along the camera's forward axis), with _ZBufferParams:
// (1 - far/near, far/near, x/far, y/far), or reversed Z (-1 + far/near, 1, x/far, 1/far).
float LinearEyeDepth(float depth, float4 zBufferParam)
{
    return 1.0 / (zBufferParam.z * depth + zBufferParam.w);
}

#endif // UNITY_COMMON_INCLUDED
