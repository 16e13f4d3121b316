// Parity wrapper: runs one ShaderLibrary function (chosen by _Function) on every record of _In and
// writes its result to _Out. A record is 6 float4 arguments; the C# side (ParityCases.cs) packs them
// and holds the reference math. Only files that need no URP include are here.
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Flow.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/WaterNormals.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Refraction.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Outline.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Fresnel.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/PlanarReflection.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/AnalyticBackground.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Caustics.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Specular.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/WaterDepth.hlsl"

cbuffer Parity : register(b0)
{
    uint _Function;
    uint _Count;
};
[[vk::binding(1)]] StructuredBuffer<float4> _In;
[[vk::binding(2)]] RWStructuredBuffer<float4> _Out;

#define RECORD 6

[numthreads(64, 1, 1)]
void main(uint3 id : SV_DispatchThreadID)
{
    if (id.x >= _Count)
        return;
    uint i = id.x * RECORD;
    float4 a = _In[i], b = _In[i + 1], c = _In[i + 2], d = _In[i + 3], e = _In[i + 4], f = _In[i + 5];
    float4 r = 0;
    switch (_Function)
    {
        case 0: r.xy = ARWaterDecodeFlow(a.xy); break;
        case 1: r.xyz = ARWaterFlowUVW(a.xy, a.zw, b.xy, b.zw, c.x, c.y, c.z, c.w, d.x); break;
        case 2: r.xyz = ARWaterBlendFlowNormals(a.xyz, a.w, b.xyz, b.w); break;
        case 3: r.xyz = ARWaterNormalTangentToWorld(a.xyz, b.xyz, c.xyz, d.xyz); break;
        case 4: r = ARWaterScreenPosition(a, b.x); break;
        case 5: r.xy = ARWaterScreenUV(a); break;
        case 6: r.xy = ARWaterRefractionUV(a.xy, b.xyz, a.z); break;
        case 7: r.x = ARWaterFresnelSchlick(a.x, a.y); break;
        case 8: r.xy = ARWaterReflectionUV(a.xy, b.xyz, a.z); break;
        case 9: r = ARWaterBackgroundUVVertex(a.xyz, b.xyz, c.xyz, d, e, f); break;
        case 10: r.xyz = ARWaterBackgroundUVFragment(a, b.xy, b.z); break;
        case 11: r.xyz = ARWaterCausticsRay(a.xyz, a.w); break;
        case 12: r.xy = ARWaterSunMapUV(a.xyz, b.x, b.y); break;
        case 13: r.xyz = ARWaterCausticsLit(a.xyz, a.w, b.x, c.xyz); break;
        case 14: r.xyz = ARWaterSpecular(a.xyz, b.xyz, c.xyz, d.xyz, e.x, e.y); break;
        case 15: r.xyz = ARWaterDepthTestPosition(a.xyz, b.xyz, a.w); break;
        case 16: r.x = ARWaterThickness(a.x, a.y, a.z); break;
        case 17: r.x = ARWaterDepthEdge(a.x, a.y, a.z); break;
        case 18: r.x = ARWaterDepthRefraction(a.x, a.y); break;
        case 19: r.x = ARWaterAbsorbedCover(a.x, a.y, a.z); break;
        case 21: r.x = ARWaterDepthKnown(a.x, a.y); break;
        case 23: r.xy = ARWaterUnleakedUV(a.xy, a.zw, b.x, b.y, b.z); break;
        case 24: r.x = ARWaterOutlineFade(a.xy, a.z); break;
        case 25: r.x = ARWaterReflectionCover(a.x, a.y); break;
        case 26: r.xy = ARWaterEnvironmentDepthUV(a.xy, b, c); break;
        case 27: r.x = ARWaterVirtualInFront(a.x, a.y, a.z, a.w, b.x); break;
        case 28: r.xy = ARWaterReflectionTextureUV(a.xy, b); break;
    }
    _Out[id.x] = r;
}
