// The ripple simulation (Tools~/DESIGN.md, "Ripples"), run by WaterRipples with CommandBuffer.Blit into a small
// RGBA half-float render texture over the water: r the height now, g a step ago (millimetres), ba the slope of the
// height of g (per metre, scaled by the component's strength), which the water reads with one sample (_RIPPLES).
// A fragment pass, not compute: GLES 3.0 has none. Not drawn in any camera: no queue, no LightMode.
Shader "Hidden/Sailing+/AR Water/Ripples"
{
    Properties
    {
        // The state a step ago, bound by Blit.
        [HideInInspector] _MainTex("State", 2D) = "black" {}
        // Written by C# (RippleSimulation.Coefficients): kx, kz, damping per step inside, damping per step on the edge cells.
        [HideInInspector] _RippleCoefficients("Coefficients", Vector) = (0, 0, 0, 0)
        // Written by C# (WaterRipples): the grid's cells across x and y (xy), the state texture's size.
        [HideInInspector] _RippleGrid("Grid (cells)", Vector) = (8, 8, 0, 0)
        // Written by C#: the slope per cell difference in x and z (strength / (1000 * cell size)): heights are millimetres.
        [HideInInspector] _RippleSlopeScale("Slope Scale", Vector) = (0, 0, 0, 0)
    }

    SubShader
    {
        Tags { "RenderPipeline" = "UniversalPipeline" "RenderType" = "Opaque" "IgnoreProjector" = "True" "PreviewType" = "Plane" }

        ZWrite Off
        ZTest Always
        Cull Off

        // Pass 0: one step of the wave equation.
        Pass
        {
            Name "ARWaterRippleStep"

            HLSLPROGRAM
            #pragma target 3.0
            #pragma vertex RipplesPassVertex
            #pragma fragment RipplesStepFragment

            #include "Packages/com.sailingplus.arwater/Shaders/WaterRipplesInput.hlsl"
            #include "Packages/com.sailingplus.arwater/Shaders/WaterRipplesPass.hlsl"
            ENDHLSL
        }

        // Pass 1: up to 16 sources added to the surface (a batch of boats and drops, one pass).
        Pass
        {
            Name "ARWaterRippleSources"

            HLSLPROGRAM
            #pragma target 3.0
            #pragma vertex RipplesPassVertex
            #pragma fragment RipplesSourcesFragment

            #include "Packages/com.sailingplus.arwater/Shaders/WaterRipplesInput.hlsl"
            #include "Packages/com.sailingplus.arwater/Shaders/WaterRipplesPass.hlsl"
            ENDHLSL
        }
    }

    Fallback Off
}
