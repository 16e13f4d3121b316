// Caustics on a ground plane (Tools~/DESIGN.md, "Caustics material"), the alternative to the water's own caustics
// (WaterSurface's Caustics Placement). Queue AlphaTest (2450): URP draws it with the opaques, so its opaque texture,
// which the water refracts, already holds the caustics. Additive: light never darkens what lies under it.
Shader "Sailing+/AR Water/Caustics"
{
    Properties
    {
        // The water's flow map (RG flow, A time offset). Import as linear.
        [NoScaleOffset] _FlowMap("Flow Map (RG flow, A time offset)", 2D) = "grey" {}
        // The water's normal map: tangent-space normals in RG, the light their ripples focus in B (Baked mode), moved
        // by the flow as on the water. Import as linear data, Repeat.
        [NoScaleOffset] _NormalMap("Normal Map (RG normal, B caustics)", 2D) = "grey" {}
        // Brightness of the added light (times Caustics Color and the main light).
        _CausticsStrength("Caustics Strength", Range(0, 4)) = 0.3
        // The sun seen from under water, straight above (GPU Gems), for the paper's Sun Map mode. Import as linear, clamped.
        [NoScaleOffset] _SunMap("Sun Map", 2D) = "black" {}
        // Tint (rgb) and intensity (a) of the caustics.
        _CausticsColor("Caustics Color", Color) = (1, 1, 1, 1)
        // Water depth the sun-map lookup pretends, world units; set by C# (CausticsPlane.depth). The quad itself
        // lies just under the surface, on the real ground the AR water stands on.
        _CausticsDepth("Sun Map Water Depth (m)", Range(0, 2)) = 0.2
        // Sun-map UV per unit of refracted-ray slope and depth: the lookup leaves the centre by slope * depth * scale.
        // The shipped normal map refracts the sunlight to slopes of about 0.06 (RMS), so at the default depth 0.2
        // a scale of 20 moves the lookup by ~0.25, beyond the sun disk's radius of 0.1 for most fragments: cells
        // of light on a mostly transparent ground (Figure 18). At 1 it moves by ~0.01, always inside the disk,
        // and the whole plane is white.
        _SunMapScale("Sun Map Scale", Range(1, 100)) = 20
        // Refractive index of water over air.
        _RefractiveIndex("Refractive Index", Range(1, 2)) = 1.33
        // As the water: normal-map tiles per metre (CausticsPlane copies the water's value every frame).
        _Tiling("Tiling (per metre)", Range(0.05, 20)) = 1
        // As the water: flow cycles per second, read by C# for _FlowPhase.
        _FlowSpeed("Flow Speed", Range(0, 2)) = 0.375
        // As the water: flow-map distortion.
        _FlowStrength("Flow Strength", Range(0, 0.5)) = 0.1
        // As the water: flow offset.
        _FlowOffset("Flow Offset", Range(-1, 1)) = -0.5
        // As the water: UV jump per phase along U, read by C# for _FlowPhase.
        _JumpU("Flow Jump U", Range(-0.5, 0.5)) = 0.24
        // As the water: UV jump per phase along V.
        _JumpV("Flow Jump V", Range(-0.5, 0.5)) = 0.2
        // As the water: normal-map strength.
        _NormalStrength("Normal Strength", Range(0, 2)) = 0.4
        // As the water: its world size in metres, copied by C# with the flow block (UV times it: per-metre tiling).
        [HideInInspector] _WaterSize("Water Size (m)", Vector) = (1, 1, 0, 0)
        // Flow phase, written by C# every frame, the same as the water's so both move alike.
        [HideInInspector] _FlowPhase("Flow Phase", Vector) = (0, 0, 0, 0)
        // Written by C# per camera: the water's _EdgeSoftness where the real world's depth is in the depth buffer
        // (the quad lies under the real surface, so it tests its depth that fraction of its distance nearer the
        // camera, as the water does), else 0.
        [HideInInspector] _DepthTestBias("Depth Test Bias", Float) = 0
        // Inspector toggle of _DISTORTION (animated normals); not set from C#.
        [Toggle(_DISTORTION)] _Distortion("Distortion", Float) = 1
        // Inspector toggle of _CAUSTICS (off: adds nothing, no texture sample); not set from C#.
        [Toggle(_CAUSTICS)] _Caustics("Caustics", Float) = 1
        // Inspector choice of the light: the caustics baked into the normal map (default) or the paper's sun-map ray; not set from C#.
        [KeywordEnum(Baked, SunMap)] _CausticsMode("Caustics Mode", Float) = 0
    }

    SubShader
    {
        Tags
        {
            "RenderPipeline" = "UniversalPipeline"
            "RenderType" = "TransparentCutout"
            "Queue" = "AlphaTest"
            "IgnoreProjector" = "True"
        }

        Pass
        {
            Name "ARWaterCaustics"
            Tags { "LightMode" = "UniversalForward" }

            Blend One One
            ZWrite Off
            Cull Back

            HLSLPROGRAM
            #pragma target 3.0
            #pragma vertex CausticsPassVertex
            #pragma fragment CausticsPassFragment

            #pragma shader_feature_local_fragment _DISTORTION
            #pragma shader_feature_local_fragment _CAUSTICS
            #pragma shader_feature_local_fragment _CAUSTICSMODE_BAKED _CAUSTICSMODE_SUNMAP

            #include "Packages/com.sailingplus.arwater/Shaders/CausticsInput.hlsl"
            #include "Packages/com.sailingplus.arwater/Shaders/CausticsPass.hlsl"
            ENDHLSL
        }
    }

    Fallback Off
}
