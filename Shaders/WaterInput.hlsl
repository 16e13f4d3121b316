#ifndef SAILINGPLUS_ARWATER_WATER_INPUT_INCLUDED
#define SAILINGPLUS_ARWATER_WATER_INPUT_INCLUDED

// The water material's inputs: one UnityPerMaterial CBUFFER for every pass and variant (SRP Batcher),
// holding every non-texture property of Water.shader; nothing in it depends on a keyword.
// Vectors first, then scalars: the HLSL packing then equals std140, so GLES 3.0 gets the same layout.

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Globals.hlsl"

CBUFFER_START(UnityPerMaterial)
    float4 _FlowPhase;
    half4 _WaterColor;
    float _JumpU;
    float _JumpV;
    float4 _BackgroundPlane;
    float4 _BackgroundU;
    float4 _BackgroundV;
    float4 _WaterSize;
    float4 _ReflectionUVTransform;
    float _Tiling;
    float _FlowSpeed;
    float _FlowStrength;
    float _FlowOffset;
    half _NormalStrength;
    half _RefractionStrength;
    half _ReflectionStrength;
    half _ReflectionDistortion;
    half _FresnelF0;
    half _BackgroundFade;
    half _SpecularStrength;
    half _Shininess;
    half _DepthRefractionScale;
    half _Absorption;
    float _EdgeSoftness;
    float _DepthTestBias;
    half _CausticsStrength;
    float _OutlineFade;
    half _Distortion;
    half _Refraction;
    half _Reflection;
    half _Caustics;
CBUFFER_END

TEXTURE2D(_FlowMap);
SAMPLER(sampler_FlowMap);
TEXTURE2D(_NormalMap);
SAMPLER(sampler_NormalMap);
TEXTURE2D(_ReflectionTex);
SAMPLER(sampler_ReflectionTex);
TEXTURE2D(_RippleTex);
SAMPLER(sampler_RippleTex);

#endif // SAILINGPLUS_ARWATER_WATER_INPUT_INCLUDED
