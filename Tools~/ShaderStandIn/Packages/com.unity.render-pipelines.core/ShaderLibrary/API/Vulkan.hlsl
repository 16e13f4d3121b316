// Stand-in of Core RP 17's API/Vulkan.hlsl: only the depth conventions and resource macros the package's shaders use.
// glslang compiles HLSL resources the way Unity's Vulkan path declares them: separate texture and sampler.
#ifndef UNITY_API_VULKAN_INCLUDED
#define UNITY_API_VULKAN_INCLUDED

// The raw depth-buffer value at the far plane: 0, Vulkan being a reversed-Z API in Core RP (UNITY_REVERSED_Z 1, as
// D3D11 and Metal); Core's GLES3.hlsl and GLCore.hlsl (not reversed) define it as 1.
#define UNITY_RAW_FAR_CLIP_VALUE (0.0)

#define CBUFFER_START(name) cbuffer name {
#define CBUFFER_END };

#define TEXTURE2D(textureName) Texture2D textureName
// Core's Vulkan.hlsl: the same as TEXTURE2D (GLES3.hlsl declares Texture2D_float, a highp texture).
#define TEXTURE2D_FLOAT(textureName) TEXTURE2D(textureName)
#define SAMPLER(samplerName) SamplerState samplerName
#define TEXTURE2D_PARAM(textureName, samplerName) TEXTURE2D(textureName), SAMPLER(samplerName)
#define TEXTURE2D_ARGS(textureName, samplerName) textureName, samplerName
#define SAMPLE_TEXTURE2D(textureName, samplerName, coord2) textureName.Sample(samplerName, coord2)
#define SAMPLE_TEXTURE2D_LOD(textureName, samplerName, coord2, lod) textureName.SampleLevel(samplerName, coord2, lod)
// Core's Vulkan.hlsl (and D3D11/GLES3.hlsl): an unfiltered texel fetch at integer coordinates, mip 0.
#define LOAD_TEXTURE2D(textureName, unCoord2) textureName.Load(int3(unCoord2, 0))

#endif // UNITY_API_VULKAN_INCLUDED
