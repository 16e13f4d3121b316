#ifndef SAILINGPLUS_ARWATER_CAUSTICS_PASS_INCLUDED
#define SAILINGPLUS_ARWATER_CAUSTICS_PASS_INCLUDED

// The caustics plane on the ground (paper 3.2.3), the alternative to the water's own caustics: C# places it just
// under the water (in AR the water stands on the real ground), parallel to it and with the water's size and UV
// layout. Drawn additively (Blend One One): light only adds, never paints or darkens. The light is tinted by URP's
// main light (colour times intensity), so a dim or warm estimated light dims or warms it, and no light gives none.
// _CAUSTICSMODE_BAKED (default): the caustics baked into the normal map's B, moved by the flow as on the water (flow
// map 1 + normal map 2 = 3 samples). _CAUSTICSMODE_SUNMAP: the paper's sun-map ray: the vertical ray from a ground
// fragment meets the water at the same UV, the water normal there refracts the sunlight, and the refracted ray
// picks where on the sun map the fragment looks, pretending the ground lies _CausticsDepth under the surface (flow
// map 1 + normal map 2 with _DISTORTION, sun map 1 = 4). The sun map is read at LOD 0: the lookup's UV jumps with
// the normal, so its derivatives would pick a blurred mip on a phone that the preview and the paper never show.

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
  #if defined(_CAUSTICSMODE_SUNMAP)
    #if defined(_DISTORTION)
    float4 flowSample = SAMPLE_TEXTURE2D(_FlowMap, sampler_FlowMap, input.uv);
    half unusedCaustics;
    half3 normalTS = ARWaterFlowNormalTS(TEXTURE2D_ARGS(_NormalMap, sampler_NormalMap), input.uv * _WaterSize.xy, flowSample,
                                         _FlowPhase, float2(_JumpU, _JumpV), _Tiling, _FlowStrength, _FlowOffset, _NormalStrength,
                                         unusedCaustics);
    half3 waterNormalWS = ARWaterNormalTangentToWorld(normalTS, input.tangentWS, input.bitangentWS, input.normalWS);
    #else
    half3 waterNormalWS = normalize(input.normalWS);
    #endif
    float3 ray = ARWaterCausticsRay(waterNormalWS, _RefractiveIndex);
    float2 sunUV = ARWaterSunMapUV(ray, _CausticsDepth, _SunMapScale);
    half3 light = SAMPLE_TEXTURE2D_LOD(_SunMap, sampler_SunMap, sunUV, 0).rgb;
  #else
    float4 flowSample = SAMPLE_TEXTURE2D(_FlowMap, sampler_FlowMap, input.uv);
    half caustics;
    ARWaterFlowNormalTS(TEXTURE2D_ARGS(_NormalMap, sampler_NormalMap), input.uv * _WaterSize.xy, flowSample,
                        _FlowPhase, float2(_JumpU, _JumpV), _Tiling, _FlowStrength, _FlowOffset, _NormalStrength, caustics);
    half3 light = caustics;
  #endif
    return half4(light * _CausticsColor.rgb * (_CausticsColor.a * max(_CausticsStrength, 0.0)) * GetMainLight().color, 0.0);
#else
    return half4(0.0, 0.0, 0.0, 0.0);
#endif
}

#endif // SAILINGPLUS_ARWATER_CAUSTICS_PASS_INCLUDED
