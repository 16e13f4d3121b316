using UnityEngine;

namespace SailingPlus.ARWater
{
    // Every shader property ID and keyword name the package sets from C#, cached once.
    // Tools~/DESIGN.md lists them; a headless test checks each against the .shader files.
    internal static class ShaderIDs
    {
        // Water and caustics materials (UnityPerMaterial).
        public static readonly int FlowMap = Shader.PropertyToID("_FlowMap");
        public static readonly int NormalMap = Shader.PropertyToID("_NormalMap");
        public static readonly int WaterColor = Shader.PropertyToID("_WaterColor");
        public static readonly int Tiling = Shader.PropertyToID("_Tiling");
        public static readonly int FlowSpeed = Shader.PropertyToID("_FlowSpeed");
        public static readonly int FlowStrength = Shader.PropertyToID("_FlowStrength");
        public static readonly int FlowOffset = Shader.PropertyToID("_FlowOffset");
        public static readonly int JumpU = Shader.PropertyToID("_JumpU");
        public static readonly int JumpV = Shader.PropertyToID("_JumpV");
        public static readonly int NormalStrength = Shader.PropertyToID("_NormalStrength");
        public static readonly int RefractionStrength = Shader.PropertyToID("_RefractionStrength");
        public static readonly int ReflectionStrength = Shader.PropertyToID("_ReflectionStrength");
        public static readonly int ReflectionDistortion = Shader.PropertyToID("_ReflectionDistortion");
        public static readonly int FresnelF0 = Shader.PropertyToID("_FresnelF0");
        public static readonly int BackgroundFade = Shader.PropertyToID("_BackgroundFade");
        public static readonly int SpecularStrength = Shader.PropertyToID("_SpecularStrength");
        public static readonly int Shininess = Shader.PropertyToID("_Shininess");
        public static readonly int DepthRefractionScale = Shader.PropertyToID("_DepthRefractionScale");
        public static readonly int Absorption = Shader.PropertyToID("_Absorption");
        public static readonly int EdgeSoftness = Shader.PropertyToID("_EdgeSoftness");
        public static readonly int DepthTestBias = Shader.PropertyToID("_DepthTestBias");
        public static readonly int FlowPhase = Shader.PropertyToID("_FlowPhase");
        public static readonly int ReflectionTex = Shader.PropertyToID("_ReflectionTex");
        public static readonly int ReflectionUVTransform = Shader.PropertyToID("_ReflectionUVTransform");
        public static readonly int BackgroundPlane = Shader.PropertyToID("_BackgroundPlane");
        public static readonly int BackgroundU = Shader.PropertyToID("_BackgroundU");
        public static readonly int BackgroundV = Shader.PropertyToID("_BackgroundV");
        public static readonly int CausticsStrength = Shader.PropertyToID("_CausticsStrength");
        public static readonly int WaterSize = Shader.PropertyToID("_WaterSize");

        // Caustics material.
        public static readonly int SunMap = Shader.PropertyToID("_SunMap");
        public static readonly int CausticsColor = Shader.PropertyToID("_CausticsColor");
        public static readonly int CausticsDepth = Shader.PropertyToID("_CausticsDepth");
        public static readonly int SunMapScale = Shader.PropertyToID("_SunMapScale");
        public static readonly int RefractiveIndex = Shader.PropertyToID("_RefractiveIndex");

        // Water material: the ripple simulation's state (WaterRipples).
        public static readonly int RippleTex = Shader.PropertyToID("_RippleTex");

        // Ripple simulation material (WaterRipples.shader).
        public static readonly int RippleCoefficients = Shader.PropertyToID("_RippleCoefficients");
        public static readonly int RippleSlopeScale = Shader.PropertyToID("_RippleSlopeScale");
        public static readonly int RippleGrid = Shader.PropertyToID("_RippleGrid");
        public static readonly int RippleSources = Shader.PropertyToID("_RippleSources");

        // Background plane material.
        public static readonly int Brightness = Shader.PropertyToID("_Brightness");

        // Globals.
        public static readonly int CameraFeedTex = Shader.PropertyToID("_ARWaterCameraFeedTex");
        public static readonly int EnvironmentDepthTex = Shader.PropertyToID("_ARWaterEnvironmentDepthTex");
        public static readonly int EnvironmentDepthU = Shader.PropertyToID("_ARWaterEnvironmentDepthU");
        public static readonly int EnvironmentDepthV = Shader.PropertyToID("_ARWaterEnvironmentDepthV");
        public static readonly int EnvironmentDepthParams = Shader.PropertyToID("_ARWaterEnvironmentDepthParams");

        // AR Foundation's camera background material (ARCameraBackground.material): the camera image it draws.
        public static readonly int ARBackgroundMainTex = Shader.PropertyToID("_MainTex");
        // Its display transform (set by ARCameraBackground each frame), which ARCore's background applies to its UV.
        public static readonly int ARBackgroundDisplayTransform = Shader.PropertyToID("_UnityDisplayTransform");

        // Material keywords (local).
        public const string KeywordDistortion = "_DISTORTION";
        public const string KeywordRefraction = "_REFRACTION";
        public const string KeywordRefractionFeed = "_REFRACTION_FEED";
        public const string KeywordReflectionOff = "_REFLECTION_OFF";
        public const string KeywordReflectionPlanar = "_REFLECTION_PLANAR";
        public const string KeywordReflectionAnalytic = "_REFLECTION_ANALYTIC";
        public const string KeywordDepth = "_DEPTH";
        public const string KeywordCaustics = "_CAUSTICS";
        public const string KeywordRefractionDepth = "_REFRACTION_DEPTH";
        public const string KeywordCausticsModeBaked = "_CAUSTICSMODE_BAKED";
        public const string KeywordCausticsModeSunMap = "_CAUSTICSMODE_SUNMAP";
        public const string KeywordRipples = "_RIPPLES";
    }
}
