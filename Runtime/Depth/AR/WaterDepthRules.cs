using System;
using System.Collections.Generic;
using System.Text;
using UnityEngine.Rendering.Universal;
using UnityEngine.XR.ARFoundation;
using UnityEngine.XR.ARSubsystems;

namespace SailingPlus.ARWater.AR
{
    /// <summary>
    /// Why a camera renders the water with less of the real world's depth than the full depth tier (<see
    /// cref="ARWaterDepth.problems"/>).
    /// </summary>
    // The first group keeps depth out of the depth buffer (level None), the second out of URP's depth texture
    // (DepthBuffer).

    [Flags]
    public enum WaterDepthProblems
    {
        /// <summary>Nothing does: the camera renders with the depth texture.</summary>
        None = 0,

        /// <summary>No AROcclusionManager on this camera (or assigned): nobody asks AR Foundation for depth.</summary>
        NoOcclusionManager = 1 << 0,
        /// <summary>The AROcclusionManager is disabled.</summary>
        OcclusionManagerDisabled = 1 << 1,
        /// <summary>Its Environment Depth Mode is Disabled.</summary>
        NotRequested = 1 << 2,
        /// <summary>
        /// This device has no depth (its occlusion descriptor says Unsupported, or it has no AR at all).
        /// </summary>
        Unsupported = 1 << 3,
        /// <summary>Not known yet: ARCore tells only once its session runs.</summary>
        SupportUnknown = 1 << 4,
        /// <summary>
        /// Supported and requested, but no depth is produced (yet): currentEnvironmentDepthMode is Disabled.
        /// </summary>
        NotRunning = 1 << 5,
        /// <summary>Its Occlusion Preference Mode is No Occlusion: the background pass then writes no depth.</summary>
        NoOcclusionPreferred = 1 << 6,
        /// <summary>
        /// No ARCameraBackground drawing (none, disabled, or no camera frame yet): nothing writes the depth.
        /// </summary>
        NoCameraBackground = 1 << 7,
        /// <summary>
        /// The AROcclusionManager is on another GameObject than the ARCameraBackground, which takes the one on its own
        /// GameObject (in Awake): this one never gives the background its depth.
        /// </summary>
        OcclusionManagerElsewhere = 1 << 14,

        /// <summary>The background renders after the opaques: URP has copied its depth texture by then.</summary>
        BackgroundAfterOpaques = 1 << 8,
        /// <summary>URP's Depth Texture is off for this camera.</summary>
        DepthTextureOff = 1 << 9,
        /// <summary>The camera's renderer is not a Universal Renderer whose settings can be read.</summary>
        UnknownRenderer = 1 << 10,
        /// <summary>
        /// The renderer's Depth Texture Mode is After Transparents: the copy comes after the water has drawn.
        /// </summary>
        DepthCopyAfterTransparents = 1 << 11,
        /// <summary>
        /// Force Prepass, forced depth priming or a renderer feature that needs a depth(-normals) prepass (SSAO): the
        /// depth texture comes from a prepass of the virtual objects only.
        /// </summary>
        DepthPrepass = 1 << 12,
        /// <summary>
        /// MSAA: URP cannot copy multisampled depth on OpenGL ES (ARCore 6.0's API) and renders a prepass instead.
        /// </summary>
        Msaa = 1 << 13,

        /// <summary>No real-world depth in the depth buffer.</summary>
        NoDepth = NoOcclusionManager | OcclusionManagerDisabled | NotRequested | Unsupported | SupportUnknown | NotRunning
                  | NoOcclusionPreferred | NoCameraBackground | OcclusionManagerElsewhere,
        /// <summary>Depth in the buffer, not in URP's depth texture.</summary>
        NoDepthTexture = BackgroundAfterOpaques | DepthTextureOff | UnknownRenderer | DepthCopyAfterTransparents | DepthPrepass | Msaa,
        /// <summary>
        /// States of the device or of the session's start, not of the project's setup: told, not warned about.
        /// </summary>
        Informational = Unsupported | SupportUnknown | NotRunning | NoCameraBackground | OcclusionManagerDisabled,
        /// <summary>
        /// What a session that is still starting shows on every phone: not told until WaterDepthReporting judges it.
        /// </summary>
        Transient = SupportUnknown | NotRunning | NoCameraBackground,
    }

    // What ARWaterDepth reads each frame, as plain values.
    internal struct WaterDepthInputs
    {
        public ARSessionState sessionState;
        public bool hasOcclusionManager;
        // The occlusion manager and the ARCameraBackground are on different GameObjects.
        public bool occlusionManagerElsewhere;
        public bool occlusionManagerEnabled;
        public EnvironmentDepthMode requestedMode;
        public EnvironmentDepthMode currentMode;
        // descriptor.environmentDepthImageSupported, Unknown without a descriptor.
        public Supported support;
        public OcclusionPreferenceMode preference;
        // An enabled ARCameraBackground with backgroundRenderingEnabled, and its currentRenderingMode.
        public bool backgroundRendering;
        public XRCameraBackgroundRenderingMode renderingMode;
        // URP's Depth Texture for this camera (CameraOverride.Resolve of requiresDepthOption and the asset's setting).
        public bool depthTexture;
        // The camera's renderer, when it is a Universal Renderer.
        public bool rendererKnown;
        public CopyDepthMode copyDepthMode;
        public DepthPrimingMode depthPrimingMode;
        // The renderer data has an active feature that makes URP render a depth(-normals) prepass (PrepassFeature).
        public bool prepassFeature;
        // The camera renders with MSAA (Camera.allowMSAA and the asset's sample count above 1).
        public bool msaa;
    }

    // The depth tier's decision (ARWaterDepth), pure; how AR Foundation 6.0.8 / ARCore 6.0.7 / URP 17.0.4 get the real
    // world's
    // depth into the depth buffer and URP's depth texture: Tools~/DESIGN.md ("WaterDepthRules").
    internal static class WaterDepthRules
    {
        public static WaterDepthProblems Check(WaterDepthInputs s)
        {
            var problems = WaterDepthProblems.None;
            if (!s.hasOcclusionManager) problems |= WaterDepthProblems.NoOcclusionManager;
            else if (s.occlusionManagerElsewhere) problems |= WaterDepthProblems.OcclusionManagerElsewhere;
            else if (!s.occlusionManagerEnabled) problems |= WaterDepthProblems.OcclusionManagerDisabled;
            // A phone without (known) depth reads Disabled whatever is requested
            // (AROcclusionManager.requestedEnvironmentDepthMode, 6.0.8).
            else if (s.sessionState == ARSessionState.Unsupported || s.support == Supported.Unsupported) problems |= WaterDepthProblems.Unsupported;
            else if (s.support != Supported.Supported) problems |= WaterDepthProblems.SupportUnknown;
            else if (s.requestedMode == EnvironmentDepthMode.Disabled) problems |= WaterDepthProblems.NotRequested;
            else if (s.currentMode == EnvironmentDepthMode.Disabled) problems |= WaterDepthProblems.NotRunning;
            else if (s.preference == OcclusionPreferenceMode.NoOcclusion) problems |= WaterDepthProblems.NoOcclusionPreferred;
            if (!s.backgroundRendering || s.renderingMode == XRCameraBackgroundRenderingMode.None) problems |= WaterDepthProblems.NoCameraBackground;

            if (s.renderingMode == XRCameraBackgroundRenderingMode.AfterOpaques) problems |= WaterDepthProblems.BackgroundAfterOpaques;
            if (!s.depthTexture) problems |= WaterDepthProblems.DepthTextureOff;
            if (!s.rendererKnown) problems |= WaterDepthProblems.UnknownRenderer;
            else
            {
                if (s.copyDepthMode == CopyDepthMode.AfterTransparents) problems |= WaterDepthProblems.DepthCopyAfterTransparents;
                if (s.copyDepthMode == CopyDepthMode.ForcePrepass || s.depthPrimingMode == DepthPrimingMode.Forced || s.prepassFeature)
                    problems |= WaterDepthProblems.DepthPrepass;
            }
            if (s.msaa) problems |= WaterDepthProblems.Msaa;
            return problems;
        }

        // The setup as a phone with depth would run it (the setup checker): only the setup's problems, never the
        // device's.
        public static WaterDepthInputs OnAPhoneWithDepth(WaterDepthInputs setup, CameraBackgroundRenderingMode requestedRenderMode)
        {
            setup.sessionState = ARSessionState.SessionTracking;
            setup.support = Supported.Supported;
            setup.currentMode = setup.requestedMode;
            setup.renderingMode = setup.backgroundRendering
                ? requestedRenderMode == CameraBackgroundRenderingMode.AfterOpaques ? XRCameraBackgroundRenderingMode.AfterOpaques : XRCameraBackgroundRenderingMode.BeforeOpaques
                : XRCameraBackgroundRenderingMode.None;
            return setup;
        }

        // A depth prepass holds only virtual objects; any active SSAO forces one (URP 17.0.4
        // UniversalRendererRenderGraph.RequireDepthPrepass).
        public static bool PrepassFeature(List<ScriptableRendererFeature> features)
        {
            if (features == null) return false;
            int count = features.Count;
            for (int i = 0; i < count; i++)
            {
                if (features[i] is ScreenSpaceAmbientOcclusion ambientOcclusion && ambientOcclusion.isActive) return true;
            }
            return false;
        }

        public static EnvironmentDepthLevel Level(WaterDepthProblems problems)
        {
            if ((problems & WaterDepthProblems.NoDepth) != 0) return EnvironmentDepthLevel.None;
            if ((problems & WaterDepthProblems.NoDepthTexture) != 0) return EnvironmentDepthLevel.DepthBuffer;
            return EnvironmentDepthLevel.DepthTexture;
        }

        // Texture problems matter only where there is depth at all.
        public static bool IsWarning(WaterDepthProblems problems)
        {
            if ((problems & WaterDepthProblems.NoDepth & ~WaterDepthProblems.Informational) != 0) return true;
            return Level(problems) == EnvironmentDepthLevel.DepthBuffer;
        }

        // The first missing piece, in order: occlusion manager and device depth, camera background, depth texture
        // setup.
        public static WaterDepthProblems Relevant(WaterDepthProblems problems)
        {
            const WaterDepthProblems occlusion = WaterDepthProblems.NoDepth & ~WaterDepthProblems.NoCameraBackground;
            if ((problems & occlusion) != 0) return problems & occlusion;
            if ((problems & WaterDepthProblems.NoCameraBackground) != 0) return WaterDepthProblems.NoCameraBackground;
            return problems;
        }

        public static string Describe(WaterDepthProblems problems)
        {
            problems = Relevant(problems);
            if (problems == WaterDepthProblems.None)
                return "The real world's depth is in URP's depth texture: the water's refraction and colour follow its depth, and it fades where real objects rise through it.";
            var text = new StringBuilder();
            ProblemText.Append(text, problems, WaterDepthProblems.NoOcclusionManager,
                "No AROcclusionManager on the AR camera: no depth is requested. Add one (Environment Depth Mode Fastest or Medium, Occlusion Preference Mode Prefer Environment Occlusion); the water works without it, as the paper's.");
            ProblemText.Append(text, problems, WaterDepthProblems.OcclusionManagerElsewhere,
                "The AROcclusionManager is not on the AR camera's GameObject: the ARCameraBackground uses only the one on its own GameObject, so this one never gives it the depth and the water renders without it. Put the AROcclusionManager on the AR camera, next to the ARCameraBackground.");
            ProblemText.Append(text, problems, WaterDepthProblems.OcclusionManagerDisabled,
                "The AROcclusionManager is disabled: the water renders without depth, as the paper's.");
            ProblemText.Append(text, problems, WaterDepthProblems.NotRequested,
                "The AROcclusionManager's Environment Depth Mode is Disabled: set Fastest or Medium to use the phone's depth.");
            ProblemText.Append(text, problems, WaterDepthProblems.Unsupported,
                "This device has no depth: the water works without it (as the paper's).");
            ProblemText.Append(text, problems, WaterDepthProblems.SupportUnknown,
                "Whether this device has depth is not known yet (ARCore tells once its session runs): the water renders without it until then.");
            ProblemText.Append(text, problems, WaterDepthProblems.NotRunning,
                "Depth is requested but not produced yet: the water renders without it until it is.");
            ProblemText.Append(text, problems, WaterDepthProblems.NoOcclusionPreferred,
                "The AROcclusionManager's Occlusion Preference Mode is No Occlusion: the camera background writes no depth. Choose Prefer Environment Occlusion.");
            ProblemText.Append(text, problems, WaterDepthProblems.NoCameraBackground,
                "The AR camera background is not drawing (no ARCameraBackground, disabled, or no camera frame yet): nothing writes the real world's depth.");
            ProblemText.Append(text, problems, WaterDepthProblems.BackgroundAfterOpaques,
                "The camera background renders after the opaques, after URP copied its depth texture: real objects hide the water, but its depth tier is off. Set the ARCameraManager's Render Mode to Before Opaques (or Any).");
            ProblemText.Append(text, problems, WaterDepthProblems.DepthTextureOff,
                "URP's Depth Texture is off for the AR camera: real objects hide the water, but its depth tier is off. Turn on Depth Texture (URP asset, or the camera's Rendering settings).");
            ProblemText.Append(text, problems, WaterDepthProblems.UnknownRenderer,
                "The AR camera's renderer is not a Universal Renderer: whether its depth texture holds the real world's depth is unknown, so the depth tier is off.");
            ProblemText.Append(text, problems, WaterDepthProblems.DepthCopyAfterTransparents,
                "The AR camera's renderer copies depth After Transparents, after the water has drawn: set its Depth Texture Mode to After Opaques for the depth tier.");
            ProblemText.Append(text, problems, WaterDepthProblems.DepthPrepass,
                "The AR camera's renderer fills its depth texture from a depth prepass (Depth Texture Mode Force Prepass, Depth Priming Forced, or a Screen Space Ambient Occlusion feature), which has only the virtual objects: use After Opaques, no forced depth priming and no SSAO on the AR camera's renderer for the depth tier.");
            ProblemText.Append(text, problems, WaterDepthProblems.Msaa,
                "MSAA is on: URP cannot copy multisampled depth on OpenGL ES and renders a depth prepass of the virtual objects instead, so the depth tier is off. Turn MSAA off for AR.");
            return text.ToString();
        }
    }

    // Tells once per change, not while the session starts with transient problems only (Tools~/DESIGN.md); no
    // allocation.
    internal struct WaterDepthReporting
    {
        // ARCore reports depth support once its session runs, and the first depth image a few frames later.
        public const int FramesBeforeJudging = 30;

        int _trackingFrames;
        WaterDepthProblems _reported;
        bool _hasReported;

        // Call once a frame. True when `report` (the relevant problems) should be told now.
        public bool Next(WaterDepthProblems problems, ARSessionState state, out WaterDepthProblems report)
        {
            if (state == ARSessionState.SessionTracking && _trackingFrames < FramesBeforeJudging) _trackingFrames++;
            report = WaterDepthRules.Relevant(problems);
            bool starting = _trackingFrames < FramesBeforeJudging && state != ARSessionState.Unsupported;
            if (starting && (report & WaterDepthProblems.Transient) != 0) return false;
            if (_hasReported && report == _reported) return false;
            _reported = report;
            _hasReported = true;
            return true;
        }

        // Forget what was told (the component was disabled): the next state is told again.
        public void Reset() => this = default;
    }
}
