#ifndef SAILINGPLUS_ARWATER_CAUSTICS_INPUT_INCLUDED
#define SAILINGPLUS_ARWATER_CAUSTICS_INPUT_INCLUDED

// The caustics material's inputs: one UnityPerMaterial CBUFFER (SRP Batcher) with every non-texture
// property of Caustics.shader, the same flow block as the water. Vectors first (HLSL packing = std140).

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"

CBUFFER_START(UnityPerMaterial)
    float4 _FlowPhase;
    float _JumpU;
    float _JumpV;
    half4 _CausticsColor;
    float4 _WaterSize;
    float _Tiling;
    float _FlowSpeed;
    float _FlowStrength;
    float _FlowOffset;
    half _NormalStrength;
    float _CausticsDepth;
    float _SunMapScale;
    half _RefractiveIndex;
    float _DepthTestBias;
    half _CausticsStrength;
    half _Distortion;
    half _Caustics;
    half _CausticsMode;
CBUFFER_END

TEXTURE2D(_FlowMap);
SAMPLER(sampler_FlowMap);
TEXTURE2D(_NormalMap);
SAMPLER(sampler_NormalMap);
TEXTURE2D(_SunMap);
SAMPLER(sampler_SunMap);

#endif // SAILINGPLUS_ARWATER_CAUSTICS_INPUT_INCLUDED
