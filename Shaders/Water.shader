// The AR water surface (Tools~/DESIGN.md, "Water material"). Transparent, drawn after URP has copied the
// opaque texture, so refraction sees the camera image, the opaque virtual objects and the caustics.
// Each effect is a material keyword, so the paper's per-effect frame rates (Table 1) can be repeated.
Shader "Sailing+/AR Water/Water"
{
    Properties
    {
        // Flow map: R = U, G = V flow in [0, 1] (0.5 = still), A = per-pixel time offset. Import as linear.
        [NoScaleOffset] _FlowMap("Flow Map (RG flow, A time offset)", 2D) = "grey" {}
        // Tangent-space water normals in RG (z rebuilt) and the light their ripples focus in B (Textures/WaterWaves.png,
        // baked by Tools~/tool textures), sampled twice per fragment (once per flow phase). Import as linear data, not
        // as a Normal map, which would drop B. Default: flat, no caustics.
        [NoScaleOffset] _NormalMap("Normal Map (RG normal, B caustics)", 2D) = "grey" {}
        // Base tint (sRGB as authored; a Linear project linearises it); alpha is how much of it covers what is seen
        // through the water. With refraction it is absorption: what is behind is multiplied by lerp(1, tint, alpha), so
        // the floor keeps its colour, a little darker and cooler (a quarter of this teal: about 20 % less red, 15 %
        // less blue light); without refraction it is painted over the framebuffer by alpha (the paper's base shader).
        _WaterColor("Water Color", Color) = (0.20, 0.55, 0.60, 0.25)
        // Normal-map tiles per metre (world units: C# writes the water's size, _WaterSize, so a 0.5 m and a 3 m water
        // have the same ripples). 1 gives ripples of about 2 to 17 cm (1/48 to 1/6 of a tile) beside the sample's
        // 24 cm boats; 3 gives a crumpled-foil look.
        _Tiling("Tiling (per metre)", Range(0.05, 20)) = 1
        // Flow cycles per second; read by C# to compute _FlowPhase, not by the shader. 0.375: the calm ripples still
        // drift visibly (the glints move on within a quarter second), and a day is 32,400 cycles, a multiple of 25, so
        // the default jump returns to its start and the water after a day is the same frame.
        _FlowSpeed("Flow Speed", Range(0, 2)) = 0.375
        // How far the flow map distorts the normal-map UVs.
        _FlowStrength("Flow Strength", Range(0, 0.5)) = 0.1
        // Shifts the distortion of each cycle (Catlike Coding's flow offset; -0.5 centres it).
        _FlowOffset("Flow Offset", Range(-1, 1)) = -0.5
        // UV jump per phase along U, so the still movement never looks directional; read by C# for _FlowPhase.
        _JumpU("Flow Jump U", Range(-0.5, 0.5)) = 0.24
        // UV jump per phase along V.
        _JumpV("Flow Jump V", Range(-0.5, 0.5)) = 0.2
        // Normal-map strength: 0.4 tilts the ripples by about 7 degrees (RMS), calm shallow water; the map's own 17
        // degrees (1) reads as wind-whipped foil under the glint.
        _NormalStrength("Normal Strength", Range(0, 2)) = 0.4
        // Screen-UV offset of the refraction per unit of world normal xz (0.1 at normal strength 0.4 bends what lies
        // under the water about as far as the paper's 0.05 at full strength: Figure 15's distorted hand).
        _RefractionStrength("Refraction Strength", Range(0, 0.5)) = 0.1
        // Multiplies the Schlick reflectance (k = saturate(Fresnel * strength)), so its angular shape stays. Real
        // water reflects 2-5 % seen 30-50 degrees down, which shows over a lake's dark depths but drowns over a
        // lit table or floor as bright as what it mirrors (the AR case: the boats' reflections vanish). 10 gives
        // 20 % looking straight down, ~35 % at a phone's usual 35 degrees down (the refraction keeps ~65 %) and
        // a full mirror within ~23 degrees of the horizon.
        _ReflectionStrength("Reflection Strength", Range(0, 20)) = 10
        // Screen-UV offset of the reflection lookup per unit of world normal xz.
        _ReflectionDistortion("Reflection Distortion", Range(0, 0.2)) = 0.03
        // Schlick reflectance looking straight down (water: 0.02).
        _FresnelF0("Fresnel F0", Range(0, 1)) = 0.02
        // Analytic background: width of the fade towards the background quad's edges, in its UV.
        _BackgroundFade("Background Edge Fade", Range(0, 0.5)) = 0.1
        // The main light's glint (ShaderLibrary/Specular.hlsl): the water's reflectance towards the light, 0 = no
        // glint. The lobe is normalised, so this is the share of the light reflected whatever the shininess: the
        // glint's peak is about strength * (shininess + 8) / 8 times the light, 0.9 at 0.014 (real water's 0.02 gives
        // 1.3: sparkles clipping to white everywhere the calm surface faces the light).
        _SpecularStrength("Specular Strength", Range(0, 0.1)) = 0.014
        // Blinn-Phong exponent of the glint: higher gives smaller, brighter sparkles carrying the same light.
        _Shininess("Shininess", Range(1, 2048)) = 512
        // Depth tier (_DEPTH, set by C# only where the phone has depth): the water thickness in metres behind the
        // surface at which the refraction offset is 1.5 times the paper's; it stays the paper's on the surface the
        // water lies on and approaches twice it for deep water (objects near the surface move less than deep ones).
        _DepthRefractionScale("Depth Refraction Scale (m)", Range(0.001, 1)) = 0.05
        // Depth tier: Beer-Lambert absorption per metre of water behind the surface; the tint's cover grows from
        // Water Color's alpha with the thickness (3: half the remaining light is absorbed in about 23 cm).
        _Absorption("Absorption (1/m)", Range(0, 20)) = 3
        // Depth tier: how far in front of the water, as a fraction of the camera distance (0.03: 3 cm at 1 m), a real
        // surface may read before it hides the water. Up to half of it (the depth noise of the surface the water lies
        // on) the water stays fully visible; over the other half, where a real object rises through it, the water
        // fades out instead of being cut. At most 0.5 (a larger pull would draw the water halfway to the camera).
        // Read by C#, which sets _DepthTestBias.
        _EdgeSoftness("Edge Softness (fraction of distance)", Range(0, 0.5)) = 0.03
        // Written by C# per camera: _EdgeSoftness where the real world's depth is in the depth buffer (the water
        // then tests its depth that fraction of its distance nearer the camera), else 0.
        [HideInInspector] _DepthTestBias("Depth Test Bias", Float) = 0
        // How much the focused light adds to what is seen through the water: behind * (1 + caustics * strength *
        // light). 0 = none.
        _CausticsStrength("Caustics Strength", Range(0, 4)) = 1.2
        // The soft outline: the width of the band, a fraction of the water's size from each edge, over which the
        // water (refraction offset, tint, reflection, glint, caustics) fades out into what lies under it (0 = a hard
        // edge); not set from C#.
        _OutlineFade("Outline Fade (fraction of size)", Range(0, 0.5)) = 0.06
        // The water's world size in metres (xy), written by C# (WaterSurface.worldSize): the mesh UV times it is the
        // ripples' and caustics' UV, so Tiling is per metre. (1, 1): a 1 m water.
        [HideInInspector] _WaterSize("Water Size (m)", Vector) = (1, 1, 0, 0)
        // Flow phase, written by C# every frame (WaterClock.FlowPhase): x = phase, yz = jump base.
        [HideInInspector] _FlowPhase("Flow Phase", Vector) = (0, 0, 0, 0)
        // The Low tier's analytic background, written by C# per camera (PlanarReflection): its world plane
        // (n.xyz, d), n towards the camera. Per material, so each water has its own.
        [HideInInspector] _BackgroundPlane("Background Plane", Vector) = (0, 0, 0, 0)
        // Written by C# per camera: the camera image's layout on that plane as BackgroundPlane's quad shows it,
        // u = dot(p, U.xyz) + U.w for a world point p on it.
        [HideInInspector] _BackgroundU("Background U", Vector) = (0, 0, 0, 0)
        // Written by C# per camera: v = dot(p, V.xyz) + V.w.
        [HideInInspector] _BackgroundV("Background V", Vector) = (0, 0, 0, 0)
        // This water's planar reflection, set by C# before each camera renders.
        [HideInInspector][NoScaleOffset] _ReflectionTex("Reflection", 2D) = "black" {}
        // Written by C# with it: the part of the full reflection it holds, as screen UV * xy + zw.
        [HideInInspector] _ReflectionUVTransform("Reflection UV Transform", Vector) = (1, 1, 0, 0)
        // Written by C# (WaterRipples): the ripple simulation over the water (ba: the slope of its height), read with _RIPPLES.
        [HideInInspector][NoScaleOffset] _RippleTex("Ripples", 2D) = "black" {}
        // Inspector toggle of _DISTORTION (flow-distorted normals; off = the flat "base shader"); not set from C#.
        [Toggle(_DISTORTION)] _Distortion("Distortion", Float) = 1
        // Inspector toggle of _REFRACTION; not set from C#.
        [Toggle(_REFRACTION)] _Refraction("Refraction", Float) = 1
        // Inspector choice of _REFLECTION_OFF / _PLANAR / _ANALYTIC; not set from C#.
        [KeywordEnum(Off, Planar, Analytic)] _Reflection("Reflection", Float) = 1
        // Inspector toggle of _CAUSTICS (the caustic map lights what refraction shows); not set from C#.
        [Toggle(_CAUSTICS)] _Caustics("Caustics", Float) = 1
    }

    SubShader
    {
        Tags
        {
            "RenderPipeline" = "UniversalPipeline"
            "RenderType" = "Transparent"
            "Queue" = "Transparent"
            "IgnoreProjector" = "True"
        }

        Pass
        {
            Name "ARWaterForward"
            Tags { "LightMode" = "UniversalForward" }

            Blend One OneMinusSrcAlpha
            ZWrite Off
            Cull Back

            HLSLPROGRAM
            #pragma target 3.0
            #pragma vertex WaterPassVertex
            #pragma fragment WaterPassFragment

            // Material keywords: one per effect.
            #pragma shader_feature_local_fragment _DISTORTION
            #pragma shader_feature_local_fragment _REFRACTION
            #pragma shader_feature_local_fragment _REFLECTION_OFF _REFLECTION_PLANAR _REFLECTION_ANALYTIC
            #pragma shader_feature_local_fragment _CAUSTICS
            // Set by C#: _REFRACTION_FEED when URP's opaque texture is off (refract the camera feed instead);
            // _REFRACTION_DEPTH when it is on and URP's depth texture too (no leaks of virtual objects in front).
            #pragma multi_compile_local_fragment _ _REFRACTION_FEED _REFRACTION_DEPTH
            // Set by C# only where the real world's depth is in URP's depth texture (ARWaterDepth): the depth tier.
            #pragma multi_compile_local_fragment _ _DEPTH
            // Set by C# only while a WaterRipples simulates this water: one more sample, the ripples' slope on the normal.
            #pragma shader_feature_local_fragment _RIPPLES

            #include "Packages/com.sailingplus.arwater/Shaders/WaterInput.hlsl"
            #include "Packages/com.sailingplus.arwater/Shaders/WaterForwardPass.hlsl"
            ENDHLSL
        }
    }

    Fallback Off
}
