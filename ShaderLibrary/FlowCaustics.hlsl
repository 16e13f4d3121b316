#ifndef SAILINGPLUS_ARWATER_FLOW_CAUSTICS_INCLUDED
#define SAILINGPLUS_ARWATER_FLOW_CAUSTICS_INCLUDED

// The baked caustic map (Textures/Caustics.png: light focused by the normal map's own ripples), moved like the
// normals: the same flow vector and two phases half a period apart, cross-faded by their weights, so the network
// of light drifts with the surface and never pops. Its own scale (tiles across the water) and phase (C# computes
// _CausticsPhase from _CausticsSpeed with WaterClock, as _FlowPhase). 2 caustic-map samples; the flow-map sample
// comes from the caller. Pure: textures and values arrive as arguments.

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Flow.hlsl"

// uv: untiled UV (the water passes its mesh UV times its size in metres); flowSample = the flow map (read at the mesh
// UV by the caller); causticsPhase = _CausticsPhase (x = phase, yz = jump
// base); jump = (_JumpU, _JumpV); scale = _CausticsScale. Returns the focused light above the mean, >= 0 (the map's R).
half ARWaterSampleFlowCaustics(TEXTURE2D_PARAM(causticsMap, sampler_causticsMap), float2 uv, float4 flowSample,
                               float4 causticsPhase, float2 jump, float scale, float flowStrength, float flowOffset)
{
    float2 flow = ARWaterDecodeFlow(flowSample.rg) * flowStrength;
    float3 uvwA = ARWaterFlowUVW(uv, flow, jump, causticsPhase.yz, flowOffset, scale, causticsPhase.x, flowSample.a, 0.0);
    float3 uvwB = ARWaterFlowUVW(uv, flow, jump, causticsPhase.yz, flowOffset, scale, causticsPhase.x, flowSample.a, 0.5);
    half a = SAMPLE_TEXTURE2D(causticsMap, sampler_causticsMap, uvwA.xy).r;
    half b = SAMPLE_TEXTURE2D(causticsMap, sampler_causticsMap, uvwB.xy).r;
    return max(a * half(uvwA.z) + b * half(uvwB.z), 0.0);
}

#endif // SAILINGPLUS_ARWATER_FLOW_CAUSTICS_INCLUDED
