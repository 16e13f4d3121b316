// Full-screen passes of the preview (not part of the package), one triangle from SV_VertexID:
// - Background: draws the camera image behind everything, as AR Foundation's ARCameraBackground does
//   before the opaques (its display transform is the identity here: the image is already screen-aligned).
// - BackgroundDepth: the same with an AROcclusionManager: AR Foundation's background then also writes the real
//   world's depth (ARCore's depth image, eye depth in metres; 0 = none, the far plane) as the fragment's depth.
// - Sensor: the simulated phone camera's image processing: 2x2 supersampled HDR room -> exposure, soft
//   roll-off, vignette and a little sensor noise -> the 8-bit sRGB camera image.
// Screen UV follows _ProjectionParams.x as ARWaterScreenPosition does, so v = 1 is the top of the view.
Shader "Hidden/Sailing+ Preview/Screen"
{
    Properties
    {
        _MainTex("Image", 2D) = "black" {}
        _EnvironmentDepth("Environment Depth (m)", 2D) = "black" {}
        _Exposure("Exposure", Float) = 1
        _Vignette("Vignette", Float) = 0.35
        _Noise("Noise", Float) = 0.012
        _Seed("Noise Seed", Float) = 0
    }

    HLSLINCLUDE
    #include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"

    CBUFFER_START(UnityPerMaterial)
        float _Exposure;
        float _Vignette;
        float _Noise;
        float _Seed;
    CBUFFER_END

    TEXTURE2D(_MainTex);
    SAMPLER(sampler_MainTex);

    struct Varyings
    {
        float4 positionCS : SV_POSITION;
        float2 uv : TEXCOORD0;
    };

    Varyings ScreenVertex(uint vertexID : SV_VertexID)
    {
        float2 p = float2((vertexID << 1) & 2, vertexID & 2);
        Varyings output;
        output.positionCS = float4(p * 2.0 - 1.0, 0.0, 1.0);
        output.uv = float2(p.x, (p.y * 2.0 - 1.0) * _ProjectionParams.x * 0.5 + 0.5);
        return output;
    }
    ENDHLSL

    SubShader
    {
        Tags { "RenderType" = "Opaque" "Queue" = "Background" }

        Pass
        {
            Name "Background"
            ZWrite Off
            ZTest Always
            Cull Off

            HLSLPROGRAM
            #pragma vertex ScreenVertex
            #pragma fragment BackgroundFragment

            float4 BackgroundFragment(Varyings input) : SV_Target
            {
                return float4(SAMPLE_TEXTURE2D(_MainTex, sampler_MainTex, input.uv).rgb, 1.0);
            }
            ENDHLSL
        }

        Pass
        {
            Name "BackgroundDepth"
            ZWrite On
            ZTest Always
            Cull Off

            HLSLPROGRAM
            #pragma vertex ScreenVertex
            #pragma fragment BackgroundDepthFragment

            TEXTURE2D(_EnvironmentDepth);
            SAMPLER(sampler_EnvironmentDepth);

            // Eye depth -> device depth, the inverse of LinearEyeDepth with _ZBufferParams (reversed Z here).
            float4 BackgroundDepthFragment(Varyings input, out float depth : SV_Depth) : SV_Target
            {
                float eye = SAMPLE_TEXTURE2D(_EnvironmentDepth, sampler_EnvironmentDepth, input.uv).r;
                depth = eye > 0.0 ? saturate((1.0 / eye - _ZBufferParams.w) / _ZBufferParams.z) : 0.0;
                return float4(SAMPLE_TEXTURE2D(_MainTex, sampler_MainTex, input.uv).rgb, 1.0);
            }
            ENDHLSL
        }

        Pass
        {
            Name "Sensor"
            ZWrite Off
            ZTest Always
            Cull Off

            HLSLPROGRAM
            #pragma vertex ScreenVertex
            #pragma fragment SensorFragment

            float Hash(float2 p)
            {
                float3 q = frac(float3(p.xyx) * 0.1031);
                q += dot(q, q.yzx + 33.33);
                return frac((q.x + q.y) * q.z);
            }

            float4 SensorFragment(Varyings input) : SV_Target
            {
                float3 color = SAMPLE_TEXTURE2D(_MainTex, sampler_MainTex, input.uv).rgb * _Exposure;
                // Highlights roll off instead of clipping, as a phone's tone curve does.
                color = color / (1.0 + max(color - 0.8, 0.0) * 0.9);
                float2 d = input.uv - 0.5;
                color *= 1.0 - _Vignette * dot(d, d) * 2.0;
                float n = Hash(input.positionCS.xy + _Seed * 17.0) + Hash(input.positionCS.yx * 1.37 + _Seed) - 1.0;
                color += n * _Noise * (0.35 + sqrt(max(color, 0.0)));
                return float4(max(color, 0.0), 1.0);
            }
            ENDHLSL
        }
    }
}
