#ifndef SAILINGPLUS_ARWATER_WATER_RIPPLES_INPUT_INCLUDED
#define SAILINGPLUS_ARWATER_WATER_RIPPLES_INPUT_INCLUDED

// The ripple simulation material's inputs: one UnityPerMaterial CBUFFER for both passes. The source array is set
// with Material.SetVectorArray (arrays cannot be Properties); the material is only ever blitted, never drawn by the
// SRP Batcher. Vectors first (HLSL packing = std140).

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"

#define ARWATER_RIPPLE_SOURCES_PER_PASS 16

CBUFFER_START(UnityPerMaterial)
    float4 _RippleCoefficients;
    float4 _RippleSlopeScale;
    float4 _RippleGrid;
    // Per source: centre (cells, x and y), radius (cells), height added at the centre (millimetres).
    float4 _RippleSources[ARWATER_RIPPLE_SOURCES_PER_PASS];
CBUFFER_END

TEXTURE2D(_MainTex);

#endif // SAILINGPLUS_ARWATER_WATER_RIPPLES_INPUT_INCLUDED
