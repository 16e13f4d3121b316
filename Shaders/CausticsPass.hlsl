#ifndef SAILINGPLUS_ARWATER_CAUSTICS_PASS_INCLUDED
#define SAILINGPLUS_ARWATER_CAUSTICS_PASS_INCLUDED

// The caustics plane on the ground (paper 3.2.3). C# places it just under the water (in AR the water stands
// on the real ground), parallel to it and with the water's size and UV layout, so the vertical ray from a
// ground fragment meets the water at the same UV and the plane's own tangent frame is the water's. The
// lookup pretends that ground lies _CausticsDepth under the surface. The cells are sunlight: tinted by URP's main
// light (colour times intensity), so a dim or warm estimated light dims or warms them, and no light gives none.
// Texture samples per fragment: flow map 1 + normal map 2 (_DISTORTION), sun map 1 (_CAUSTICS): 4 at most.

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/RealtimeLights.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/FlowNormals.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Caustics.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/WaterDepth.hlsl"

struct Attributes
{
    float4 positionOS : POSITION;
    float3 normalOS : NORMAL;
    float4 tangentOS : TANGENT;
    float2 uv : TEXCOORD0;
};

struct Varyings
{
    float4 positionCS : SV_POSITION;
    float2 uv : TEXCOORD0;
    half3 normalWS : TEXCOORD1;
    half3 tangentWS : TEXCOORD2;
    half3 bitangentWS : TEXCOORD3;
};

Varyings CausticsPassVertex(Attributes input)
{
    VertexNormalInputs frame = GetVertexNormalInputs(input.normalOS, input.tangentOS);
    Varyings output;
    // The depth test's position: under the real surface the water lies on, the quad would be hidden by its depth
    // (AR Foundation's occlusion); 0 bias (no real-world depth) is exactly the quad's.
    output.positionCS = TransformWorldToHClip(ARWaterDepthTestPosition(TransformObjectToWorld(input.positionOS.xyz), _WorldSpaceCameraPos, _DepthTestBias));
    output.uv = input.uv;
    output.normalWS = half3(frame.normalWS);
    output.tangentWS = frame.tangentWS;
    output.bitangentWS = frame.bitangentWS;
    return output;
}

half4 CausticsPassFragment(Varyings input) : SV_Target
{
#if defined(_CAUSTICS)
  #if defined(_DISTORTION)
    half3 normalTS = ARWaterSampleFlowNormalTS(TEXTURE2D_ARGS(_FlowMap, sampler_FlowMap),
                                               TEXTURE2D_ARGS(_NormalMap, sampler_NormalMap),
                                               input.uv, _FlowPhase, _Jump.xy, _Tiling, _FlowStrength,
                                               _FlowOffset, _NormalStrength);
    half3 waterNormalWS = ARWaterNormalTangentToWorld(normalTS, input.tangentWS, input.bitangentWS, input.normalWS);
  #else
    half3 waterNormalWS = normalize(input.normalWS);
  #endif
    float3 ray = ARWaterCausticsRay(waterNormalWS, _RefractiveIndex);
    float2 sunUV = ARWaterSunMapUV(ray, _CausticsDepth, _SunMapScale);
    half3 color = SAMPLE_TEXTURE2D(_SunMap, sampler_SunMap, sunUV).rgb * _CausticsColor.rgb * GetMainLight().color;
    return half4(color, ARWaterCausticsAlpha(color) * _CausticsColor.a);
#else
    return half4(0.0, 0.0, 0.0, 0.0);
#endif
}

#endif // SAILINGPLUS_ARWATER_CAUSTICS_PASS_INCLUDED
