#ifndef SAILINGPLUS_ARWATER_WATER_RIPPLES_PASS_INCLUDED
#define SAILINGPLUS_ARWATER_WATER_RIPPLES_PASS_INCLUDED

// The ripple simulation's passes (Shaders/WaterRipples.shader). Blit draws a quad over the whole target, the same size
// as the source: each fragment is one cell, found from Blit's UV (its centre lies at (cell + 0.5) / size; not
// SV_Position, which Mesa's offline Adreno compiler cannot take), and reads its cells with Load (integer texel, no
// filtering or wrap mode to depend on). The missing neighbour of an edge cell is the cell itself (clamped index): the
// edges reflect.

#include "Packages/com.sailingplus.arwater/ShaderLibrary/RipplesStep.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/RipplesSources.hlsl"

struct Attributes
{
    float4 positionOS : POSITION;
    float2 uv : TEXCOORD0;
};

struct Varyings
{
    float4 positionCS : SV_POSITION;
    float2 uv : TEXCOORD0;
};

// Blit's quad with the ortho matrices it sets up (GL.LoadOrtho).
Varyings RipplesPassVertex(Attributes input)
{
    Varyings output;
    output.positionCS = TransformObjectToHClip(input.positionOS.xyz);
    output.uv = input.uv;
    return output;
}

// The grid's size from C# (_RippleGrid), not a texture-size query: one fewer instruction per cell, and Mesa's Adreno
// compiler (22.3) crashes on the query with texelFetch.
int2 RipplesSize()
{
    return int2(_RippleGrid.xy);
}

float4 RipplesLoad(int2 cell, int2 size)
{
    return LOAD_TEXTURE2D(_MainTex, clamp(cell, int2(0, 0), size - 1));
}

float4 RipplesStepFragment(Varyings input) : SV_Target
{
    int2 size = RipplesSize();
    int2 cell = int2(floor(input.uv * _RippleGrid.xy));
    float2 state = RipplesLoad(cell, size).rg;
    float4 neighbours = float4(RipplesLoad(cell - int2(1, 0), size).r, RipplesLoad(cell + int2(1, 0), size).r,
                               RipplesLoad(cell - int2(0, 1), size).r, RipplesLoad(cell + int2(0, 1), size).r);
    float a = ARWaterRippleIsEdge(cell, size) ? _RippleCoefficients.w : _RippleCoefficients.z;
    float next = ARWaterRippleStep(state.r, state.g, neighbours, _RippleCoefficients.xy, a);
    return float4(next, state.r, ARWaterRippleGradient(neighbours) * _RippleSlopeScale.xy);
}

float4 RipplesSourcesFragment(Varyings input) : SV_Target
{
    int2 size = RipplesSize();
    int2 cell = int2(floor(input.uv * _RippleGrid.xy));
    float4 state = RipplesLoad(cell, size);
    // Unrolled, no branch: C# zeroes the unused entries, whose height (w) 0 adds nothing.
    float added = 0.0;
    [unroll]
    for (int i = 0; i < ARWATER_RIPPLE_SOURCES_PER_PASS; i++)
    {
        float4 source = _RippleSources[i];
        added += ARWaterRippleSourceWeight(float2(cell), source.xy, source.z) * source.w;
    }
    return float4(state.rg + added, state.ba);
}

#endif // SAILINGPLUS_ARWATER_WATER_RIPPLES_PASS_INCLUDED
