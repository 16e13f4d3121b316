// Stand-in of URP 17's Core.hlsl for the package's shaders, compiled by glslang (Tools~/tool shaders).
// Simplification: no XR (TEXTURE2D_X is a plain 2D texture, as URP without stereo), no global mip bias.
#ifndef UNIVERSAL_PIPELINE_CORE_INCLUDED
#define UNIVERSAL_PIPELINE_CORE_INCLUDED

#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/Common.hlsl"
#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Input.hlsl"

#define TEXTURE2D_X(textureName) TEXTURE2D(textureName)
#define TEXTURE2D_X_FLOAT(textureName) TEXTURE2D(textureName)
#define SAMPLE_TEXTURE2D_X(textureName, samplerName, coord2) SAMPLE_TEXTURE2D(textureName, samplerName, coord2)

struct VertexPositionInputs
{
    float3 positionWS;
    float3 positionVS;
    float4 positionCS;
    float4 positionNDC;
};

struct VertexNormalInputs
{
    real3 tangentWS;
    real3 bitangentWS;
    float3 normalWS;
};

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/ShaderVariablesFunctions.hlsl"

#endif // UNIVERSAL_PIPELINE_CORE_INCLUDED
