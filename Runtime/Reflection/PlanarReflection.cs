using System;
using System.Collections.Generic;
using UnityEngine;
using UnityEngine.Experimental.Rendering;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;

namespace SailingPlus.ARWater
{
    /// <summary>
    /// The paper's planar reflection: a hidden camera renders the boats and the background plane mirrored about the
    /// water into a texture the water samples.
    /// </summary>
    [DisallowMultipleComponent]
    [RequireComponent(typeof(WaterSurface))]
    [AddComponentMenu("Sailing+/AR Water/Planar Reflection")]
    public sealed partial class PlanarReflection : MonoBehaviour
    {
        #region Public state

        /// <summary>The hidden camera of this instance (null until the first reflection is rendered).</summary>
        public Camera reflectionCamera => _camera;

        /// <summary>The water this reflection belongs to (on the same GameObject).</summary>
        public WaterSurface water => _water;

        /// <summary>
        /// The background plane's layer, always drawn by the reflection (set by BackgroundPlane; -1: none).
        /// </summary>
        public int backgroundLayer
        {
            get => _backgroundLayer;
            set => _backgroundLayer = LayerRules.IsLayer(value) ? value : LayerRules.NoLayer;
        }

        /// <summary>
        /// The background plane's smallest width and height, set by BackgroundPlane, so the analytic tier matches it.
        /// </summary>
        public float backgroundMinimumSize
        {
            get => _backgroundMinimumSize;
            set => _backgroundMinimumSize = Finite.Is(value) ? Mathf.Max(0f, value) : DefaultBackgroundMinimumSize;
        }

        /// <summary>
        /// The <see cref="backgroundMinimumSize"/> used while no BackgroundPlane sets one (BackgroundPlane's default).
        /// </summary>
        public const float DefaultBackgroundMinimumSize = 1f;

        /// <summary>What the last candidate camera got (for the inspector).</summary>
        public ReflectionDecision lastDecision => _lastDecision;

        /// <summary>The texture format reflections render into on this device.</summary>
        public GraphicsFormat textureFormat => _format;

        /// <summary>
        /// Raised right before the reflection renders for a camera, with that camera and the background plane's pose
        /// for it.
        /// </summary>
        // BackgroundPlane moves its plane here, so the plane faces the very camera (and AR pose) the reflection is for.

        public event Action<Camera, Pose> beforeReflectionRender;

        /// <summary>Whether a camera is any instance's reflection camera.</summary>
        public static bool IsReflectionCamera(Camera camera) => s_ReflectionCameras.Contains(camera);

        #endregion

        #region Private state

        // Every instance's own camera, so that no water renders a reflection for another water's mirror.
        static readonly List<Camera> s_ReflectionCameras = new List<Camera>();

        WaterSurface _water;
        Camera _camera;
        UniversalAdditionalCameraData _cameraData;
        readonly ReflectionTexturePool _texturePool = new ReflectionTexturePool();
        GraphicsFormat _format;
        bool _formatDirty = true;
        bool _rendererDirty = true;
        int _backgroundLayer = LayerRules.NoLayer;
        float _backgroundMinimumSize = DefaultBackgroundMinimumSize;
        ReflectionDecision _lastDecision;
        ProblemReport _matrixReport;
        Camera _matrixFailedCamera;
        ProblemReport _rendererReport;
        UniversalRenderPipelineAsset _rendererPipeline;
        Action<ScriptableRenderContext, Camera> _onBeginCameraRendering;

        #endregion

        #region MonoBehaviour implementation

        void OnEnable()
        {
            _water = GetComponent<WaterSurface>();
            _water.AddPlanarReflection();
            _formatDirty = true;
            _rendererDirty = true;
            _onBeginCameraRendering ??= OnBeginCameraRendering;
            RenderPipelineManager.beginCameraRendering += _onBeginCameraRendering;
        }

        void OnDisable()
        {
            RenderPipelineManager.beginCameraRendering -= _onBeginCameraRendering;
            if (_water != null)
            {
                _water.RemovePlanarReflection();
                if (_water.runtimeMaterial != null)
                {
                    _water.runtimeMaterial.SetTexture(ShaderIDs.ReflectionTex, Texture2D.blackTexture);
                    _water.runtimeMaterial.SetVector(ShaderIDs.ReflectionUVTransform, ReflectionViewport.Whole);
                }
            }
            _texturePool.ReleaseAll();
            ReleaseCamera();
            _matrixReport.Reset();
            _matrixFailedCamera = null;
            _rendererReport.Reset();
            _rendererPipeline = null;
            _lastDecision = ReflectionDecision.Ignore;
        }

        #endregion

        #region Per-camera reflection

        void OnBeginCameraRendering(ScriptableRenderContext context, Camera camera)
        {
            if (_water == null || !_water.isReady) return;
            CameraType type = camera.cameraType;
            if (type == CameraType.SceneView && !_reflectInSceneView) return;
            // RenderSingleCamera raises no beginCameraRendering; this keeps another render of a reflection camera from
            // recursing.
            bool isReflection = IsReflectionCamera(camera);
            bool drawsWater = LayerRules.Contains(camera.cullingMask, _water.layer);
            if (!ReflectionRules.IsCandidate(type, isReflection, drawsWater)) return;

            // The camera's own matrices: on a phone they carry this frame's AR pose and the off-centre AR projection.
            Matrix4x4 view = camera.worldToCameraMatrix;
            Matrix4x4 projection = camera.projectionMatrix;
            bool matricesValid = Finite.Is(view) && Finite.Is(projection);

            bool hasPlane = _water.TryGetPlaneVector(out Vector4 plane);
            Material material = _water.runtimeMaterial;
            Pose background = default;
            if (matricesValid)
            {
                float radius = BackgroundOrbit.Radius(_backgroundRadius, _water.worldSize);
                background = BackgroundOrbit.PlanePose(_water.center, _water.up, radius, _backgroundHeight, ReflectionRules.CameraRotation(view));
                // The analytic tier's plane and image layout, as the BackgroundPlane's quad; per material, as each
                // water has its own.
                Vector2 backgroundSize = BackgroundOrbit.ReflectedPlaneSize(background, view, projection, plane, _backgroundMinimumSize);
                BackgroundOrbit.PlaneUVMapping(background, backgroundSize, out Vector4 u, out Vector4 v);
                material.SetVector(ShaderIDs.BackgroundPlane, BackgroundOrbit.AnalyticPlane(background));
                material.SetVector(ShaderIDs.BackgroundU, u);
                material.SetVector(ShaderIDs.BackgroundV, v);
            }

            if (!_water.effects.needsReflectionCamera) return;

            float height = 0f;
            bool inView = false;
            Rect bounds = Rect.zero;
            if (matricesValid && hasPlane)
            {
                height = PlanarReflectionMath.SignedDistance(plane, ReflectionRules.CameraPosition(view));
                _water.GetCorners(out Vector3 c0, out Vector3 c1, out Vector3 c2, out Vector3 c3);
                Matrix4x4 viewProjection = projection * view;
                inView = ReflectionRules.IsInView(viewProjection, c0, c1, c2, c3);
                // The water reads its screen UV offset by up to the distortion; no bounds (Rect.zero) renders the whole
                // texture.
                if (inView) ScreenBounds.TryCompute(viewProjection, c0, c1, c2, c3, Mathf.Abs(material.GetFloat(ShaderIDs.ReflectionDistortion)), out bounds);
            }

            ReflectionDecision decision = ReflectionRules.Decide(type, isReflection, drawsWater, matricesValid && hasPlane, height, inView);
            ReflectionView reflected = default;
            if (decision == ReflectionDecision.Render
                && !ReflectionSetup.TryCompute(view, projection, _water.center, _water.up, _clipPlaneOffset, out reflected))
                decision = ReflectionDecision.SkipInvalidMatrices;
            _lastDecision = decision;
            // A failed camera since destroyed counts as recovered: its warning must not silence the next camera's.
            bool failedCamera = ReferenceEquals(camera, _matrixFailedCamera)
                || (!ReferenceEquals(_matrixFailedCamera, null) && _matrixFailedCamera == null);
            int matrixReport = ReflectionRules.MatrixReportValue(decision, failedCamera);
            if (matrixReport >= 0 && _matrixReport.Changed(matrixReport))
            {
                _matrixReport.Report(matrixReport, matrixReport == 0 ? null
                    : "No mirror view for camera '" + camera.name + "' (its matrices are not finite, or it is right at the water): its reflection is black meanwhile.", this);
                _matrixFailedCamera = matrixReport == 1 ? camera : null;
            }
            if (decision != ReflectionDecision.Render)
            {
                // Nothing to mirror: a black reflection costs no pass (the same as clearing the texture).
                material.SetTexture(ShaderIDs.ReflectionTex, Texture2D.blackTexture);
                material.SetVector(ShaderIDs.ReflectionUVTransform, ReflectionViewport.Whole);
                return;
            }

            float scale = ReflectionTextureRules.EffectiveScale(_textureScale, _water.effects.maximumReflectionScale);
            Vector2Int size = ReflectionTextureSize.Compute(camera.pixelWidth, camera.pixelHeight, scale);
            // The background plane this reflection draws reads the camera feed, at no more than this texture's size.
            if (LayerRules.IsLayer(_backgroundLayer)) CameraFeedDemand.Report(Time.frameCount, CameraFeedReaders.BackgroundPlane, scale);
            UpdateFormat();
            // Only the water's bounds are rendered, into a texture of at most their texels at the full texture's
            // density.
            ReflectionViewport.Part part = ReflectionViewport.Choose(bounds, size, _texturePool.SizeFor(camera));
            RenderTexture target = _texturePool.Acquire(camera, part.size, _format, Time.frameCount);

            Camera mirror = EnsureCamera();
            UpdateRenderer();
            mirror.targetTexture = target;
            mirror.cullingMask = LayerRules.ReflectionMask(_reflectedLayers, _backgroundLayer, _water.layer);
            mirror.transform.SetPositionAndRotation(reflected.position, reflected.rotation);
            // Lens settings first: setting them after the explicit matrices could make Unity recompute them.
            mirror.fieldOfView = camera.fieldOfView;
            mirror.aspect = camera.aspect;
            mirror.nearClipPlane = camera.nearClipPlane;
            mirror.farClipPlane = camera.farClipPlane;
            mirror.worldToCameraMatrix = reflected.worldToCamera;
            mirror.projectionMatrix = ReflectionViewport.Crop(reflected.projection, part.viewport);

            beforeReflectionRender?.Invoke(camera, background);
            Render(context, mirror);
            material.SetTexture(ShaderIDs.ReflectionTex, target);
            material.SetVector(ShaderIDs.ReflectionUVTransform, ReflectionViewport.UVTransform(part.viewport));
        }

        static void Render(ScriptableRenderContext context, Camera mirror)
        {
            // Mirrored winding, and fog from the oblique depth would be wrong: both are restored afterwards.
            bool invertCulling = GL.invertCulling;
            bool fog = RenderSettings.fog;
            GL.invertCulling = !invertCulling;
            RenderSettings.fog = false;
            try
            {
                // Obsolete in URP 17, but SubmitRenderRequest inside beginCameraRendering fails with "Recursive
                // rendering is not
                // supported in SRP" (Unity-Technologies/BoatAttack issue #206); this renders before the camera, in its
                // context.
#pragma warning disable CS0618
                UniversalRenderPipeline.RenderSingleCamera(context, mirror);
#pragma warning restore CS0618
            }
            finally
            {
                GL.invertCulling = invertCulling;
                RenderSettings.fog = fog;
            }
        }

        #endregion

        #region Camera, renderer and format

        // Play Mode entered without a domain reload keeps statics: the last session's cameras are gone.
        [RuntimeInitializeOnLoadMethod(RuntimeInitializeLoadType.SubsystemRegistration)]
        static void ResetStatics() => s_ReflectionCameras.Clear();

        Camera EnsureCamera()
        {
            if (_camera != null) return _camera;
            // Destroyed by someone else: its entry goes, and a new camera is made.
            if (!ReferenceEquals(_camera, null)) s_ReflectionCameras.Remove(_camera);
            var go = new GameObject("Sailing+ AR Water Reflection (" + name + ")", typeof(Camera), typeof(UniversalAdditionalCameraData))
            {
                hideFlags = HideFlags.HideAndDontSave,
            };
            _camera = go.GetComponent<Camera>();
            // Rendered only through RenderSingleCamera, never by the pipeline's own camera loop.
            _camera.enabled = false;
            _camera.clearFlags = CameraClearFlags.SolidColor;
            _camera.backgroundColor = new Color(0f, 0f, 0f, 0f);
            _camera.allowMSAA = false;
            _camera.allowHDR = true;
            _camera.useOcclusionCulling = false;

            _cameraData = go.GetComponent<UniversalAdditionalCameraData>();
            _cameraData.renderType = CameraRenderType.Base;
            _cameraData.renderShadows = false;
            _cameraData.renderPostProcessing = false;
            _cameraData.antialiasing = AntialiasingMode.None;
            _cameraData.requiresColorOption = CameraOverrideOption.Off;
            _cameraData.requiresDepthOption = CameraOverrideOption.Off;
            _cameraData.allowXRRendering = false;
            _rendererDirty = true;

            s_ReflectionCameras.Add(_camera);
            return _camera;
        }

        void ReleaseCamera()
        {
            if (_camera == null) return;
            s_ReflectionCameras.Remove(_camera);
            _camera.targetTexture = null;
            ObjectUtility.Destroy(_camera.gameObject);
            _camera = null;
            _cameraData = null;
        }

        void UpdateRenderer()
        {
            // A Quality level's own URP asset may have fewer renderers: the index is checked again for each asset.
            UniversalRenderPipelineAsset pipeline = UniversalRenderPipeline.asset;
            if (pipeline != _rendererPipeline) _rendererDirty = true;
            if (!_rendererDirty || _cameraData == null) return;
            _rendererDirty = false;
            _rendererPipeline = pipeline;
            int count = pipeline != null ? pipeline.rendererDataList.Length : 0;
            bool valid = _rendererIndex < count;
            if (_rendererReport.Changed(valid ? 0 : 1))
                _rendererReport.Report(valid ? 0 : 1, valid ? null : "Renderer index " + _rendererIndex + " is not in the URP asset's renderer list (" + count + " renderers): the reflection uses the default renderer.", this);
            // -1 is URP's "default renderer".
            _cameraData.SetRenderer(valid && _rendererIndex >= 0 ? _rendererIndex : -1);
        }

        void UpdateFormat()
        {
            if (!_formatDirty) return;
            _formatDirty = false;
            bool r11g11b10 = SystemInfo.IsFormatSupported(GraphicsFormat.B10G11R11_UFloatPack32, GraphicsFormatUsage.Render);
            _format = ReflectionTextureRules.ChooseFormat(_allowHdr, r11g11b10, QualitySettings.activeColorSpace == ColorSpace.Linear);
        }

        #endregion
    }
}
