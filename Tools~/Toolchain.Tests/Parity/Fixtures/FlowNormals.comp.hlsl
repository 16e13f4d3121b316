// Parity wrapper for FlowNormals.hlsl, which samples textures and includes URP's Core.hlsl (the stand-in here): runs
// ARWaterFlowNormalTS (20, with the flow map sampled at the record's UV: the normal in xyz, the caustics it carries in
// w) or the flow's motion of the normal-map UV (29) on every record of _In with the maps the C# side binds.
// A record is 3 float4: (uv, tiling, flowStrength), flowPhase, (jump, flowOffset, normalStrength).
// The textures have one mip level, so the implicit-LOD sample the function does reads level 0 in a compute stage too.
#include "Packages/com.sailingplus.arwater/ShaderLibrary/FlowNormals.hlsl"

cbuffer Parity : register(b0)
{
    uint _Function;
    uint _Count;
};
[[vk::binding(1)]] StructuredBuffer<float4> _In;
[[vk::binding(2)]] RWStructuredBuffer<float4> _Out;
[[vk::binding(3)]] Texture2D _FlowMap;
[[vk::binding(4)]] SamplerState sampler_FlowMap;
[[vk::binding(5)]] Texture2D _NormalMap;
[[vk::binding(6)]] SamplerState sampler_NormalMap;

#define RECORD 6

[numthreads(64, 1, 1)]
void main(uint3 id : SV_DispatchThreadID)
{
    if (id.x >= _Count)
        return;
    uint i = id.x * RECORD;
    float4 a = _In[i], b = _In[i + 1], c = _In[i + 2];
    float4 r = 0;
    if (_Function == 20)
    {
        half caustics;
        r.xyz = ARWaterFlowNormalTS(TEXTURE2D_ARGS(_NormalMap, sampler_NormalMap), a.xy, SAMPLE_TEXTURE2D(_FlowMap, sampler_FlowMap, a.xy),
                                    b, c.xy, a.z, a.w, c.z, c.w, caustics);
        r.w = caustics;
    }
    if (_Function == 29)
    {
        // How far the water moves its normal-map UV between two phases of one cycle, at mesh UV a.xy of a water
        // b.xy metres large: the flow as WaterForwardPass reads it (flow map at the mesh UV, noise left out so both
        // phases share the cycle), ARWaterFlowUVW at phases b.z and b.w.
        float2 flow = ARWaterDecodeFlow(SAMPLE_TEXTURE2D_LOD(_FlowMap, sampler_FlowMap, a.xy, 0).rg) * a.w;
        float3 p0 = ARWaterFlowUVW(a.xy * b.xy, flow, 0, 0, 0, a.z, b.z, 0, 0);
        float3 p1 = ARWaterFlowUVW(a.xy * b.xy, flow, 0, 0, 0, a.z, b.w, 0, 0);
        r.xy = p1.xy - p0.xy;
    }
    _Out[id.x] = r;
}
