using UnityEngine;
using UnityEngine.Rendering.Universal;
using UnityEngine.XR.ARFoundation;
using UnityEngine.XR.ARSubsystems;

namespace SailingPlus.ARWater.AR
{
    /// <summary>
    /// The optional depth tier: where the phone has depth, the water uses it for refraction, colour, soft edges and
    /// occlusion; where it has none, the water renders as without it.
    /// </summary>
    [DisallowMultipleComponent]
    [RequireComponent(typeof(Camera))]
    [AddComponentMenu("Sailing+/AR Water/AR Water Depth")]
    public sealed partial class ARWaterDepth : MonoBehaviour
    {
        /// <summary>Why the camera renders with less of the real world's depth than the depth tier needs.</summary>
        public WaterDepthProblems problems => _problems;

        /// <summary>What this camera renders with this frame.</summary>
        public EnvironmentDepthLevel level => _level;

        /// <summary>Whether this frame's depth image is published (EnvironmentDepthImage).</summary>
        public bool publishesDepthImage => _publishesImage;

        /// <summary>The AROcclusionManager in use (the assigned one, else this GameObject's).</summary>
        public AROcclusionManager boundOcclusionManager => _manager;

        Camera _camera;
        AROcclusionManager _manager;
        ARCameraBackground _background;
        UniversalAdditionalCameraData _cameraData;
        bool _hasCameraData;

        UniversalRenderPipelineAsset _pipeline;
        ScriptableRenderer _renderer;
        UniversalRendererData _rendererData;
        bool _prepassFeature;
        bool _rendererResolved;

        WaterDepthProblems _problems;
        EnvironmentDepthLevel _level;
        bool _publishesImage;
        ProblemReport _report;
        WaterDepthReporting _reporting;

        void OnEnable()
        {
            _camera = GetComponent<Camera>();
            _background = GetComponent<ARCameraBackground>();
            _hasCameraData = TryGetComponent(out _cameraData);
            Bind();
        }

        void OnDisable()
        {
            EnvironmentDepth.Withdraw(this);
            EnvironmentDepthImage.Withdraw(this);
            _level = EnvironmentDepthLevel.None;
            _publishesImage = false;
            _manager = null;
            _pipeline = null;
            _renderer = null;
            _rendererData = null;
            _prepassFeature = false;
            _rendererResolved = false;
            _report.Reset();
            _reporting.Reset();
        }

        void Bind() => _manager = _occlusionManager != null ? _occlusionManager : GetComponent<AROcclusionManager>();

        // After every Update (AROcclusionManager and ARCameraBackground update there), before any camera renders.
        void LateUpdate()
        {
            WaterDepthInputs inputs = ReadInputs();
            _problems = WaterDepthRules.Check(inputs);
            _level = WaterDepthRules.Level(_problems);
            EnvironmentDepth.Publish(this, _camera, _level);
            PublishImage();

            // Once per change, after the session's start (WaterDepthReporting): a phone without depth logs one line.
            if (_reporting.Next(_problems, inputs.sessionState, out WaterDepthProblems report))
                _report.Report((int)report, WaterDepthRules.Describe(report), this, WaterDepthRules.IsWarning(report));
        }

        // The depth image and display transform the background used, only at DepthTexture; none yet: withdrawn.
        void PublishImage()
        {
            Texture2D image = _level == EnvironmentDepthLevel.DepthTexture && _manager != null ? _manager.environmentDepthTexture : null;
            Material background = image != null && _background != null ? _background.material : null;
            _publishesImage = background != null
                && EnvironmentDepthImage.Publish(this, image, background.GetMatrix(ShaderIDs.ARBackgroundDisplayTransform),
                    EnvironmentDepthImage.ForwardScale(transform.localToWorldMatrix));
            if (!_publishesImage) EnvironmentDepthImage.Withdraw(this);
        }

        WaterDepthInputs ReadInputs()
        {
            var s = new WaterDepthInputs { sessionState = ARSession.state };
            AROcclusionManager manager = _manager;
            s.hasOcclusionManager = manager != null;
            s.occlusionManagerElsewhere = s.hasOcclusionManager && _background != null && manager.gameObject != _background.gameObject;
            if (s.hasOcclusionManager)
            {
                s.occlusionManagerEnabled = manager.isActiveAndEnabled;
                s.requestedMode = manager.requestedEnvironmentDepthMode;
                s.currentMode = manager.currentEnvironmentDepthMode;
                XROcclusionSubsystemDescriptor descriptor = manager.descriptor;
                s.support = descriptor != null ? descriptor.environmentDepthImageSupported : Supported.Unknown;
                s.preference = manager.currentOcclusionPreferenceMode;
            }
            s.backgroundRendering = _background != null && _background.isActiveAndEnabled && _background.backgroundRenderingEnabled;
            s.renderingMode = _background != null ? _background.currentRenderingMode : XRCameraBackgroundRenderingMode.None;

            UniversalRenderPipelineAsset pipeline = UniversalRenderPipeline.asset;
            s.depthTexture = CameraOverride.Resolve(_hasCameraData,
                _hasCameraData ? _cameraData.requiresDepthOption : CameraOverrideOption.UsePipelineSettings,
                pipeline != null && pipeline.supportsCameraDepthTexture);
            ResolveRenderer(pipeline);
            s.rendererKnown = _rendererData != null;
            if (s.rendererKnown)
            {
                s.copyDepthMode = _rendererData.copyDepthMode;
                s.depthPrimingMode = _rendererData.depthPrimingMode;
                s.prepassFeature = _prepassFeature;
            }
            s.msaa = pipeline != null && pipeline.msaaSampleCount > 1 && _camera.allowMSAA;
            return s;
        }

        // The camera's renderer data and its prepass features, read when the renderer or asset changes (or on enable).
        void ResolveRenderer(UniversalRenderPipelineAsset pipeline)
        {
            ScriptableRenderer renderer = pipeline == null ? null : _hasCameraData ? _cameraData.scriptableRenderer : pipeline.scriptableRenderer;
            if (_rendererResolved && pipeline == _pipeline && ReferenceEquals(renderer, _renderer)) return;
            _pipeline = pipeline;
            _renderer = renderer;
            _rendererData = null;
            _prepassFeature = false;
            _rendererResolved = true;
            if (pipeline == null || renderer == null) return;
            int count = pipeline.rendererDataList.Length;
            for (int i = 0; i < count; i++)
            {
                if (!ReferenceEquals(pipeline.GetRenderer(i), renderer)) continue;
                _rendererData = pipeline.rendererDataList[i] as UniversalRendererData;
                _prepassFeature = _rendererData != null && WaterDepthRules.PrepassFeature(_rendererData.rendererFeatures);
                return;
            }
        }
    }
}
