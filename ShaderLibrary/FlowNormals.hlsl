#ifndef SAILINGPLUS_ARWATER_FLOW_NORMALS_INCLUDED
#define SAILINGPLUS_ARWATER_FLOW_NORMALS_INCLUDED

// The flow-distorted normal map, sampled once per phase: 2 normal-map samples (the flow-map sample comes from the
// caller), which also carry the caustics the same ripples focus (the map's B, Tools~/Toolchain/Textures/CausticMap.cs),
// so the light moves with the surface at no extra fetch. Shared by the water and the caustics plane. Textures and
// material values come in as arguments; nothing here reads engine or material state.

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Flow.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/WaterNormals.hlsl"

// The blended normal from a flow-map sample the caller already holds (the water reads the flow map once for
// its normals and its caustics): 2 normal-map samples. uv: untiled UV (the water passes its mesh UV times its size in
// metres, so tiling is per metre); flowSample = the flow map, read by the caller (at the mesh UV);
// flowPhase = _FlowPhase (x = phase, yz = jump base); jump = (_JumpU, _JumpV). Returns a unit tangent-space normal;
// caustics = the focused light above the mean (>= 0), blended by the same weights.
half3 ARWaterFlowNormalTS(TEXTURE2D_PARAM(normalMap, sampler_normalMap), float2 uv, float4 flowSample, float4 flowPhase,
                          float2 jump, float tiling, float flowStrength, float flowOffset, half normalStrength,
                          out half caustics)
{
    float2 flow = ARWaterDecodeFlow(flowSample.rg) * flowStrength;
    float3 uvwA = ARWaterFlowUVW(uv, flow, jump, flowPhase.yz, flowOffset, tiling, flowPhase.x, flowSample.a, 0.0);
    float3 uvwB = ARWaterFlowUVW(uv, flow, jump, flowPhase.yz, flowOffset, tiling, flowPhase.x, flowSample.a, 0.5);
    half4 texelA = SAMPLE_TEXTURE2D(normalMap, sampler_normalMap, uvwA.xy);
    half4 texelB = SAMPLE_TEXTURE2D(normalMap, sampler_normalMap, uvwB.xy);
    caustics = texelA.b * half(uvwA.z) + texelB.b * half(uvwB.z);
    return ARWaterBlendFlowNormals(ARWaterUnpackNormalRG(texelA.rg, normalStrength), half(uvwA.z),
                                   ARWaterUnpackNormalRG(texelB.rg, normalStrength), half(uvwB.z));
}

#endif // SAILINGPLUS_ARWATER_FLOW_NORMALS_INCLUDED
