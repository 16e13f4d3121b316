// The camera image on the orbiting background plane (Tools~/DESIGN.md, "Background plane material").
// Unlit and opaque; its layer is culled from the main camera, so only the reflection camera draws it.
Shader "Sailing+/AR Water/Background Plane"
{
    Properties
    {
        // Multiplies the camera image (the reflection of a bright room can be toned down).
        _Brightness("Camera Image Brightness", Range(0, 4)) = 1
    }

    SubShader
    {
        Tags
        {
            "RenderPipeline" = "UniversalPipeline"
            "RenderType" = "Opaque"
            "Queue" = "Geometry"
            "IgnoreProjector" = "True"
        }

        Pass
        {
            Name "ARWaterBackgroundPlane"
            Tags { "LightMode" = "UniversalForward" }

            ZWrite On
            // Two-sided: the reflection camera renders with inverted culling.
            Cull Off

            HLSLPROGRAM
            #pragma target 3.0
            #pragma vertex BackgroundPlanePassVertex
            #pragma fragment BackgroundPlanePassFragment

            #include "Packages/com.sailingplus.arwater/Shaders/BackgroundPlaneInput.hlsl"
            #include "Packages/com.sailingplus.arwater/Shaders/BackgroundPlanePass.hlsl"
            ENDHLSL
        }
    }

    Fallback Off
}
