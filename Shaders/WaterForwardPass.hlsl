#ifndef SAILINGPLUS_ARWATER_WATER_FORWARD_PASS_INCLUDED
#define SAILINGPLUS_ARWATER_WATER_FORWARD_PASS_INCLUDED

// The water's forward pass. Output is premultiplied (Blend One OneMinusSrcAlpha) so that one formula
// covers both bodies: with refraction the water shows what is behind it itself (alpha 1), filtered by the tint
// (absorption: what is behind keeps its colour, a little darker and cooler) and lit by the caustics; without, the
// blend shows the framebuffer through the tint. The reflection goes over either by k = Fresnel * strength (0
// where the reflection texture holds nothing), and the main light's glint is added on top in every variant
// (light, no alpha), so distortion alone already animates it. The whole output fades out over the outline band
// (_OutlineFade), and the refraction offset with it.
// Texture samples per fragment: flow map 1 + normal map 2 (_DISTORTION, or _CAUSTICS with _REFRACTION: the normal
// map's B holds the caustics, so they cost no fetch of their own), scene 1 (_REFRACTION), reflection 1
// (_REFLECTION_PLANAR or _REFLECTION_ANALYTIC): 5 for the effects; URP's depth texture at the refracted UV 1 (_REFRACTION_DEPTH: no leaks) and at the fragment 1 (_DEPTH,
// the optional depth tier) and the real world's depth image at the fragment 1 (_DEPTH): 10 at most; the ripple
// simulation 1 more (_RIPPLES, WaterRipples). No loops, no branches.
//
// Depth (ShaderLibrary/WaterDepth.hlsl): where the real world's depth is in the depth buffer (AR Foundation's
// occlusion), C# sets _DepthTestBias and the vertex stage tests the water's depth that fraction of its distance
// nearer the camera, so the real surface the water lies on never hides it; real objects in front of it hide it by
// the depth test alone. Where URP's depth texture holds that depth too, C# also sets _DEPTH: the fragment reads the
// real surface behind it and scales the refraction and the tint's cover by the water's thickness, and fades out
// where an object rises through the surface; with the real world's depth image (ARWaterDepth publishes it) it
// also hides itself where a virtual object is in front of it, which the pulled test would draw over.

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/DeclareOpaqueTexture.hlsl"
#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/DeclareDepthTexture.hlsl"
#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/RealtimeLights.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/FlowNormals.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Caustics.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Refraction.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Outline.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Fresnel.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/PlanarReflection.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/AnalyticBackground.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/Specular.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/WaterDepth.hlsl"
#include "Packages/com.sailingplus.arwater/ShaderLibrary/RipplesNormal.hlsl"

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
    // The analytic tier's background lookup, homogeneous (ARWaterBackgroundUVVertex); written in every variant (the
    // vertex stage has no reflection keyword), read only by _REFLECTION_ANALYTIC.
    float4 backgroundUV : TEXCOORD6;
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
    output.backgroundUV = ARWaterBackgroundUVVertex(position.positionWS, _WorldSpaceCameraPos, frame.normalWS, _BackgroundPlane, _BackgroundU, _BackgroundV);
    return output;
}

// The caustics light what refraction shows, so without _REFRACTION they have nothing to light and cost nothing.
#if defined(_DISTORTION) || (defined(_CAUSTICS) && defined(_REFRACTION))
  #define ARWATER_FLOW_SAMPLES
#endif

// The ripple simulation's slope at the fragment (_RIPPLES; its texture covers the water's UV), else none.
half2 WaterRippleSlope(Varyings input)
{
#if defined(_RIPPLES)
    return half2(SAMPLE_TEXTURE2D(_RippleTex, sampler_RippleTex, input.uv).ba);
#else
    return 0.0;
#endif
}

// The world normal every effect uses: flow-distorted with _DISTORTION, tilted by the ripples with _RIPPLES, else the
// geometric one; caustics = the light the flow's ripples focus (0 without the flow samples).
half3 WaterSurfaceNormal(Varyings input, half2 rippleSlope, out half caustics)
{
    caustics = 0.0;
#if defined(_DISTORTION) || defined(_RIPPLES)
    half3 normalTS = half3(0.0, 0.0, 1.0);
#endif
#if defined(ARWATER_FLOW_SAMPLES)
    // Ripples in world units: the mesh UV (across the water) times its size in metres, so _Tiling is per metre. The
    // ripple simulation's slope moves the lookup (and the caustics it carries) as its refraction moves the light.
    float4 flowSample = SAMPLE_TEXTURE2D(_FlowMap, sampler_FlowMap, input.uv);
    half3 flowNormalTS = ARWaterFlowNormalTS(TEXTURE2D_ARGS(_NormalMap, sampler_NormalMap), ARWaterRippleFlowUV(input.uv * _WaterSize.xy, rippleSlope),
                                             flowSample, _FlowPhase, float2(_JumpU, _JumpV), _Tiling, _FlowStrength, _FlowOffset,
                                             _NormalStrength, caustics);
  #if defined(_DISTORTION)
    normalTS = flowNormalTS;
  #endif
#endif
#if defined(_DISTORTION) || defined(_RIPPLES)
  #if defined(_RIPPLES)
    normalTS = ARWaterAddRippleSlope(normalTS, rippleSlope);
  #endif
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
    half2 rippleSlope = WaterRippleSlope(input);
    half caustics;
    half3 normalWS = WaterSurfaceNormal(input, rippleSlope, caustics);
    float2 screenUV = ARWaterScreenUV(input.screenPos);
    // World positions stay float: a mediump difference of metres-scale positions would band.
    float3 toCamera = _WorldSpaceCameraPos - input.positionWS;
    float3 viewDirWS = normalize(toCamera);
    half outline = ARWaterOutlineFade(input.uv, _OutlineFade);

#if defined(_DEPTH)
    // The real surface behind this fragment (URP's depth texture at its own screen UV) against its eye depth.
    float viewDistance = length(toCamera);
    // Where the depth image has no estimate the depth texture holds the far clip value: unknown, not deep water.
    float rawSceneDepth = SampleSceneDepth(screenUV);
    float sceneEyeDepth = LinearEyeDepth(rawSceneDepth, _ZBufferParams);
    float thickness = ARWaterThickness(sceneEyeDepth, input.screenPos.w, viewDistance)
                    * ARWaterDepthKnown(rawSceneDepth, UNITY_RAW_FAR_CLIP_VALUE);
    // A virtual object in front of the water is never drawn over (the pulled test alone would within the band).
    float2 depthImageUV = ARWaterEnvironmentDepthUV(screenUV, _ARWaterEnvironmentDepthU, _ARWaterEnvironmentDepthV);
    float realEyeDepth = SAMPLE_TEXTURE2D(_ARWaterEnvironmentDepthTex, sampler_ARWaterEnvironmentDepthTex, depthImageUV).r * _ARWaterEnvironmentDepthParams.y;
    half edge = ARWaterDepthEdge(thickness, viewDistance, _DepthTestBias)
              * (1.0 - ARWaterVirtualInFront(sceneEyeDepth, realEyeDepth, input.screenPos.w,
                                             _ProjectionParams.y, _ARWaterEnvironmentDepthParams.x));
    half refractionStrength = _RefractionStrength * edge * ARWaterDepthRefraction(thickness, _DepthRefractionScale);
    half cover = ARWaterAbsorbedCover(_WaterColor.a, thickness, _Absorption);
#else
    half edge = 1.0;
    half refractionStrength = _RefractionStrength;
    half cover = _WaterColor.a;
#endif
    edge *= outline;

#if defined(_REFRACTION)
    float2 refractedUV = ARWaterRefractionUV(screenUV, normalWS, refractionStrength * outline);
  #if defined(_REFRACTION_DEPTH)
    // What the offset lookup lands on must lie behind the water (URP's depth texture, the virtual objects in it).
    float refractedEyeDepth = LinearEyeDepth(SampleSceneDepth(refractedUV), _ZBufferParams);
    refractedUV = ARWaterUnleakedUV(refractedUV, screenUV, refractedEyeDepth, input.screenPos.w, _DepthTestBias * input.screenPos.w);
  #endif
    half3 behind = WaterSceneBehind(refractedUV);
  #if defined(_CAUSTICS)
    behind = ARWaterCausticsLit(behind, caustics, _CausticsStrength, GetMainLight().color);
  #endif
    // Absorption: the tint filters what is seen through the water instead of painting over it.
    half3 body = behind * lerp(half3(1.0, 1.0, 1.0), _WaterColor.rgb, cover);
    half bodyAlpha = 1.0;
#else
    half3 body = _WaterColor.rgb * cover;
    half bodyAlpha = cover;
#endif

#if defined(_REFLECTION_PLANAR) || defined(_REFLECTION_ANALYTIC)
    half k = saturate(ARWaterFresnelSchlick(half(dot(float3(normalWS), viewDirWS)), _FresnelF0) * _ReflectionStrength);
  #if defined(_REFLECTION_PLANAR)
    float2 reflectionUV = ARWaterReflectionTextureUV(ARWaterReflectionUV(screenUV, normalWS, _ReflectionDistortion), _ReflectionUVTransform);
    half4 reflected = SAMPLE_TEXTURE2D(_ReflectionTex, sampler_ReflectionTex, reflectionUV);
    half3 reflection = reflected.rgb;
    k = ARWaterReflectionCover(k, reflected.a);
  #else
    // The flat water's exact lookup, moved by the ripples as the planar tier's is.
    float3 image = ARWaterBackgroundUVFragment(input.backgroundUV, float2(normalWS.xz) * _ReflectionDistortion, _BackgroundFade);
    half3 reflection = SAMPLE_TEXTURE2D(_ARWaterCameraFeedTex, sampler_ARWaterCameraFeedTex, image.xy).rgb;
    // Where the reflected ray misses the background or meets it off the quad there is nothing to reflect:
    // the water shows what is behind it instead of the paper's black.
    k *= half(image.z);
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
    // Premultiplied, so the depth tier's soft edge and the outline fade scale colour and alpha alike: the water
    // fades to what is behind it.
    return half4(color, alpha) * edge;
}

#endif // SAILINGPLUS_ARWATER_WATER_FORWARD_PASS_INCLUDED
