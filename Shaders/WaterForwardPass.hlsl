#ifndef SAILINGPLUS_ARWATER_WATER_FORWARD_PASS_INCLUDED
#define SAILINGPLUS_ARWATER_WATER_FORWARD_PASS_INCLUDED

// The water's forward pass. Output is premultiplied (Blend One OneMinusSrcAlpha) so that one formula
// covers both bodies: with refraction the water shows what is behind it itself (alpha 1); without, the
// blend shows the framebuffer through the tint. The reflection goes over either by k = Fresnel * strength,
// and the main light's glint is added on top in every variant (light, no alpha: it shows over what the
// water lets through as well), so distortion alone already animates it.
// Texture samples per fragment: flow map 1 + normal map 2 (_DISTORTION), scene 1 (_REFRACTION),
// reflection 1 (_REFLECTION_PLANAR or _REFLECTION_ANALYTIC): 5 at most for the paper's effects, and URP's depth
// texture 1 with the optional depth tier (_DEPTH): 6. No loops, no branches.
//
// Depth (ShaderLibrary/WaterDepth.hlsl): where the real world's depth is in the depth buffer (AR Foundation's
// occlusion), C# sets _DepthTestBias and the vertex stage tests the water's depth that fraction of its distance
// nearer the camera, so the real surface the water lies on never hides it; real objects in front of it hide it by
// the depth test alone. Where URP's depth texture holds that depth too, C# also sets _DEPTH: the fragment reads the
// real surface behind it and scales the refraction and the tint's cover by the water's thickness, and fades out
// where an object rises through the surface.

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/DeclareOpaqueTexture.hlsl"
#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/DeclareDepthTexture.hlsl"
#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/RealtimeLights.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/FlowNormals.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Refraction.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Fresnel.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/PlanarReflection.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/AnalyticBackground.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Specular.hlsl"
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
    float3 positionWS : TEXCOORD1;
    half3 normalWS : TEXCOORD2;
    half3 tangentWS : TEXCOORD3;
    half3 bitangentWS : TEXCOORD4;
    float4 screenPos : TEXCOORD5;
};

Varyings WaterPassVertex(Attributes input)
{
    VertexPositionInputs position = GetVertexPositionInputs(input.positionOS.xyz);
    VertexNormalInputs frame = GetVertexNormalInputs(input.normalOS, input.tangentOS);
    Varyings output;
    // The depth test's position (0 bias: exactly the water's); screenPos keeps the water's own eye depth in w.
    output.positionCS = TransformWorldToHClip(ARWaterDepthTestPosition(position.positionWS, _WorldSpaceCameraPos, _DepthTestBias));
    output.uv = input.uv;
    output.positionWS = position.positionWS;
    output.normalWS = half3(frame.normalWS);
    output.tangentWS = frame.tangentWS;
    output.bitangentWS = frame.bitangentWS;
    output.screenPos = ARWaterScreenPosition(position.positionCS, _ProjectionParams.x);
    return output;
}

// The world normal every effect uses: flow-distorted with _DISTORTION, else the geometric one.
half3 WaterSurfaceNormal(Varyings input)
{
#if defined(_DISTORTION)
    half3 normalTS = ARWaterSampleFlowNormalTS(TEXTURE2D_ARGS(_FlowMap, sampler_FlowMap),
                                               TEXTURE2D_ARGS(_NormalMap, sampler_NormalMap),
                                               input.uv, _FlowPhase, _Jump.xy, _Tiling, _FlowStrength,
                                               _FlowOffset, _NormalStrength);
    return ARWaterNormalTangentToWorld(normalTS, input.tangentWS, input.bitangentWS, input.normalWS);
#else
    return normalize(input.normalWS);
#endif
}

// What is seen through the water: URP's opaque texture (camera image + opaque virtual objects +
// caustics) or, with _REFRACTION_FEED (opaque texture off), the camera feed alone.
half3 WaterSceneBehind(float2 uv)
{
#if defined(_REFRACTION_FEED)
    return SAMPLE_TEXTURE2D(_ARWaterCameraFeedTex, sampler_ARWaterCameraFeedTex, uv).rgb;
#else
    return half3(SampleSceneColor(uv));
#endif
}

half4 WaterPassFragment(Varyings input) : SV_Target
{
    half3 normalWS = WaterSurfaceNormal(input);
    float2 screenUV = ARWaterScreenUV(input.screenPos);
    // World positions stay float: a mediump difference of metres-scale positions would band.
    float3 toCamera = _WorldSpaceCameraPos - input.positionWS;
    float3 viewDirWS = normalize(toCamera);

#if defined(_DEPTH)
    // The real surface behind this fragment (URP's depth texture at its own screen UV) against its eye depth.
    float viewDistance = length(toCamera);
    // Where the depth image has no estimate the depth texture holds the far clip value: unknown, not deep water.
    float rawSceneDepth = SampleSceneDepth(screenUV);
    float thickness = ARWaterThickness(LinearEyeDepth(rawSceneDepth, _ZBufferParams), input.screenPos.w, viewDistance)
                    * ARWaterDepthKnown(rawSceneDepth, UNITY_RAW_FAR_CLIP_VALUE);
    half edge = ARWaterDepthEdge(thickness, viewDistance, _DepthTestBias);
    half refractionStrength = _RefractionStrength * edge * ARWaterDepthRefraction(thickness, _DepthRefractionScale);
    half cover = ARWaterAbsorbedCover(_WaterColor.a, thickness, _Absorption);
#else
    half edge = 1.0;
    half refractionStrength = _RefractionStrength;
    half cover = _WaterColor.a;
#endif

#if defined(_REFRACTION)
    half3 behind = WaterSceneBehind(ARWaterRefractionUV(screenUV, normalWS, refractionStrength));
    half3 body = lerp(behind, _WaterColor.rgb, cover);
    half bodyAlpha = 1.0;
#else
    half3 body = _WaterColor.rgb * cover;
    half bodyAlpha = cover;
#endif

#if defined(_REFLECTION_PLANAR) || defined(_REFLECTION_ANALYTIC)
    half k = saturate(ARWaterFresnelSchlick(half(dot(float3(normalWS), viewDirWS)), _FresnelF0) * _ReflectionStrength);
  #if defined(_REFLECTION_PLANAR)
    float2 reflectionUV = ARWaterReflectionUV(screenUV, normalWS, _ReflectionDistortion);
    half3 reflection = SAMPLE_TEXTURE2D(_ReflectionTex, sampler_ReflectionTex, reflectionUV).rgb;
  #else
    float4 hit = ARWaterAnalyticBackgroundHit(input.positionWS, _WorldSpaceCameraPos, normalWS, _BackgroundPlane);
    float3 image = ARWaterBackgroundUV(hit.xyz, _BackgroundU, _BackgroundV, _BackgroundFade);
    half3 reflection = SAMPLE_TEXTURE2D(_ARWaterCameraFeedTex, sampler_ARWaterCameraFeedTex, image.xy).rgb;
    // Where the reflected ray misses the background or meets it off the quad there is nothing to reflect:
    // the water shows what is behind it instead of the paper's black.
    k *= half(hit.w * image.z);
  #endif
#else
    half k = 0.0;
    half3 reflection = 0.0;
#endif

    // URP's main light without shadows (the water receives none): a dim estimated light dims the glint.
    Light mainLight = GetMainLight();
    half3 glint = ARWaterSpecular(normalWS, viewDirWS, mainLight.direction, mainLight.color, _Shininess, _SpecularStrength);

    half3 color = body * (1.0 - k) + reflection * k + glint;
    half alpha = 1.0 - (1.0 - bodyAlpha) * (1.0 - k);
    // Premultiplied, so the soft edge scales colour and alpha alike (1 without the depth tier).
    return half4(color, alpha) * edge;
}

#endif // SAILINGPLUS_ARWATER_WATER_FORWARD_PASS_INCLUDED
