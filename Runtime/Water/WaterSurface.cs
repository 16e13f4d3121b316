using System;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;

namespace SailingPlus.ARWater
{
    /// <summary>
    /// The water: a flow-distorted, reflecting, refracting plane through this transform (its up is the plane's normal)
    /// of <see cref="size"/> metres, rendered with its own copy of the water material. It renders in Edit Mode too,
    /// with the analytic reflection (the planar one needs Play Mode).
    /// </summary>
    [ExecuteAlways]
    [DisallowMultipleComponent]
    [RequireComponent(typeof(MeshFilter), typeof(MeshRenderer))]
    [AddComponentMenu("Sailing+/AR Water/Water Surface")]
    public sealed partial class WaterSurface : MonoBehaviour
    {
        #region Public state

        /// <summary>
        /// The copy of the water material the water renders with (null while disabled or without a material).
        /// </summary>
        public Material runtimeMaterial => _instance;

        /// <summary>The effects that run: the toggles, capped by the quality tier and by what is missing.</summary>
        public WaterEffects effects => _effects;

        /// <summary>What is wrong with the water's inputs (<see cref="WaterProblems.None"/> when nothing is).</summary>
        public WaterProblems problems => _problems;

        /// <summary>What the refraction sampled for the last Game camera that drew the water.</summary>
        public RefractionSource refractionSource => _gameCameraSource;

        /// <summary>
        /// The real world's depth the last Game camera drew the water with (None on a phone without depth).
        /// </summary>
        public EnvironmentDepthLevel environmentDepth => _gameCameraDepth;

        /// <summary>True while enabled with a material and a valid plane and size.</summary>
        public bool isReady => _instance != null && (_problems & WaterProblems.Fatal) == 0;

        /// <summary>The water's layer (its GameObject's); the planar reflection never draws it.</summary>
        public int layer => gameObject.layer;

        /// <summary>A point on the water's plane: the transform's position.</summary>
        public Vector3 center => transform.position;

        /// <summary>The plane's normal: the transform's up.</summary>
        public Vector3 up => transform.up;

        /// <summary>Width and length in world units (<see cref="size"/> times the transform's scale).</summary>
        public Vector2 worldSize
        {
            get
            {
                Vector3 scale = transform.lossyScale;
                return new Vector2(Mathf.Abs(_size.x * scale.x), Mathf.Abs(_size.y * scale.z));
            }
        }

        /// <summary>The water's plane (normal <see cref="up"/>, through <see cref="center"/>).</summary>
        /// <param name="plane">The plane; a zero plane when the result is false.</param>
        /// <returns>False when the transform's pose is not finite.</returns>
        public bool TryGetPlane(out Plane plane)
        {
            bool valid = TryGetPlaneVector(out Vector4 p);
            plane = new Plane(new Vector3(p.x, p.y, p.z), p.w);
            return valid;
        }

        // The same as (a, b, c, d) with ax + by + cz + d = 0: the form the reflection math and the shaders take.
        internal bool TryGetPlaneVector(out Vector4 plane) => PlanarReflectionMath.TryMakePlane(center, up, out plane);

        /// <summary>
        /// The surface current at a point, for boats that drift with the water (the drift the shader gives the ripples
        /// there).
        /// </summary>
        /// <param name="worldPosition">A world point; it is projected onto the water along <see cref="up"/>.</param>
        /// <returns>
        /// Metres a second along the water's plane; zero off the water, while it is not ready, without a flow map, or
        /// when the flow map has no Read/Write (said once in the Console).
        /// </returns>
        public Vector3 SampleFlow(Vector3 worldPosition)
        {
            if (!isReady || !WaterValidation.IsValidSize(_size)) return Vector3.zero;
            Transform t = transform;
            Vector2 uv = SurfaceCurrent.MeshUV(t.InverseTransformPoint(worldPosition), _size);
            if (!(uv.x >= 0f && uv.x <= 1f && uv.y >= 0f && uv.y <= 1f)) return Vector3.zero;
            if (!(_instance.GetTexture(ShaderIDs.FlowMap) is Texture2D flowMap)) return Vector3.zero;
            if (!flowMap.isReadable)
            {
                if (!_flowMapUnreadableSaid)
                {
                    _flowMapUnreadableSaid = true;
                    Debug.LogWarning("[Sailing+ AR Water] " + name + ": SampleFlow needs Read/Write on the flow map '" + flowMap.name + "' (its import settings); it returns no current meanwhile.", this);
                }
                return Vector3.zero;
            }
            Vector2 current = SurfaceCurrent.FromFlowSample(flowMap.GetPixelBilinear(uv.x, uv.y),
                _instance.GetFloat(ShaderIDs.FlowStrength), _instance.GetFloat(ShaderIDs.FlowSpeed));
            // Metres along the water's own axes (the shader's uv is the mesh UV times the size in metres).
            return t.TransformVector(Vector3.right).normalized * current.x + t.TransformVector(Vector3.forward).normalized * current.y;
        }

        /// <summary>
        /// The world corners of the water's rectangle: (-x, -z), (-x, +z), (+x, +z), (+x, -z) in its local axes.
        /// </summary>
        /// <param name="c0">The corner at local (-x, -z).</param>
        /// <param name="c1">The corner at local (-x, +z).</param>
        /// <param name="c2">The corner at local (+x, +z).</param>
        /// <param name="c3">The corner at local (+x, -z).</param>
        public void GetCorners(out Vector3 c0, out Vector3 c1, out Vector3 c2, out Vector3 c3)
        {
            float hx = _size.x * 0.5f, hz = _size.y * 0.5f;
            Transform t = transform;
            c0 = t.TransformPoint(new Vector3(-hx, 0f, -hz));
            c1 = t.TransformPoint(new Vector3(-hx, 0f, hz));
            c2 = t.TransformPoint(new Vector3(hx, 0f, hz));
            c3 = t.TransformPoint(new Vector3(hx, 0f, -hz));
        }

        /// <summary>
        /// Raised every frame after the water pushed its flow phase to its material (CausticsPlane copies it then).
        /// </summary>
        public event Action<WaterSurface> flowUpdated;

        /// <summary>Raised when <see cref="problems"/> changes (the first time in the first LateUpdate).</summary>
        public event Action<WaterSurface> problemsChanged;

        /// <summary>Raised when <see cref="effects"/> changes: a toggle, the quality tier or a problem.</summary>
        public event Action<WaterSurface> effectsChanged;

        /// <summary>
        /// Raised when <see cref="environmentDepth"/> changes, before the Game camera that brought the change renders.
        /// </summary>
        public event Action<WaterSurface> environmentDepthChanged;

        #endregion

        #region Private state

        MeshFilter _filter;
        MeshRenderer _renderer;
        Mesh _originalMesh;
        Material _originalMaterial;
        Material _template;
        Material _instance;
        Mesh _mesh;
        Vector2 _meshSize;
        bool _hasFlowMap, _hasNormalMap;
        bool _flowMapUnreadableSaid;
        bool _dirty = true;
        WaterProblems _problems;
        WaterEffects _effects;
        WaterKeywords _keywords;
        bool _keywordsApplied;
        RefractionSource _gameCameraSource;
        EnvironmentDepthLevel _gameCameraDepth;
        ProblemReport _problemReport;
        ProblemReport _sourceReport;
        int _planarReflections;
        bool _resolvedInPlayMode;
        readonly CameraDataCache _cameraData = new CameraDataCache();
        Action<ScriptableRenderContext, Camera> _onBeginCameraRendering;

        #endregion

        #region PlanarReflection registration

        // PlanarReflection tells the water it exists, so the planar tier falls back to analytic without it.
        internal void AddPlanarReflection()
        {
            _planarReflections++;
            _dirty = true;
        }

        internal void RemovePlanarReflection()
        {
            _planarReflections = Math.Max(0, _planarReflections - 1);
            _dirty = true;
        }

        #endregion

        #region MonoBehaviour implementation

        void OnEnable()
        {
            _filter = GetComponent<MeshFilter>();
            _renderer = GetComponent<MeshRenderer>();
            _originalMesh = _filter.sharedMesh;
            _originalMaterial = _renderer.sharedMaterial;
            _dirty = true;
            // Compiles every effect variant now rather than on the frame an effect is first switched on (the Editor
            // compiles them as they are needed).
            if (Application.isPlaying && _shaderVariants != null && !_shaderVariants.isWarmedUp) _shaderVariants.WarmUp();
            _onBeginCameraRendering ??= OnBeginCameraRendering;
            RenderPipelineManager.beginCameraRendering += _onBeginCameraRendering;
#if UNITY_EDITOR
            _editModeSave ??= new EditModeSave(TakeOutForSave, PutBackAfterSave);
            _editModeSave.Enable();
#endif
            // No report yet: a PlanarReflection on this object may enable after the water and register only then.
            Refresh();
        }

        void OnDisable()
        {
            RenderPipelineManager.beginCameraRendering -= _onBeginCameraRendering;
#if UNITY_EDITOR
            _editModeSave.Disable();
#endif
            ReleaseMaterial();
            ReleaseMesh();
            _cameraData.Clear();
            _problemReport.Reset();
            _sourceReport.Reset();
            _effects = default;
            _problems = WaterProblems.None;
            _gameCameraDepth = EnvironmentDepthLevel.None;
        }

        void LateUpdate()
        {
#if UNITY_EDITOR
            _editModeSave.PutBack();
            SyncTemplateEdits();
#endif
            Refresh();
            // Every component enabled with the water has registered by the first LateUpdate. In Edit Mode the
            // inspector shows the problems; the console would repeat them after every script reload.
            if (Application.isPlaying && _problemReport.Changed((int)_problems))
                _problemReport.Report((int)_problems, WaterValidation.Describe(_problems), this);
            if (!isReady) return;
            PushFrameValues();
            flowUpdated?.Invoke(this);
        }

        void PushFrameValues()
        {
            _instance.SetVector(ShaderIDs.FlowPhase, FlowProperties.Phase(Time.timeAsDouble, _instance));
            // Per-metre tiling: the ripples keep their size when the water is resized or pinched.
            Vector2 metres = worldSize;
            _instance.SetVector(ShaderIDs.WaterSize, new Vector4(metres.x, metres.y, 0f, 0f));
        }

        #endregion

        #region Material, mesh and effects

        void Refresh()
        {
            // What the renderer was given since (AddComponent, then a material and a mesh) is its own again.
            Material assigned = _renderer.sharedMaterial;
            if (assigned != _instance) _originalMaterial = assigned;
            if (_mesh != null && _filter.sharedMesh != _mesh)
            {
                _originalMesh = _filter.sharedMesh;
                _filter.sharedMesh = _mesh;
            }
            Material template = _material != null ? _material : _originalMaterial;
            if (template != _template || (_instance == null && template != null))
            {
                ReleaseMaterial();
                _template = template;
                if (template != null) CreateMaterial(template);
                _dirty = true;
            }

            if (_dirty && _template != null)
            {
                _hasFlowMap = _template.GetTexture(ShaderIDs.FlowMap) != null;
                _hasNormalMap = _template.GetTexture(ShaderIDs.NormalMap) != null;
            }

            bool playing = Application.isPlaying;
            if (playing != _resolvedInPlayMode) _dirty = true;
            _resolvedInPlayMode = playing;
            Transform t = transform;
            WaterProblems problems = WaterValidation.Validate(_template != null, _hasFlowMap, _hasNormalMap, _size,
                t.position, t.up, GraphicsSettings.currentRenderPipeline is UniversalRenderPipelineAsset,
                _quality, _reflection, _planarReflections > 0);
            if (!playing) problems = WaterValidation.InEditMode(problems);
            bool problemsChange = problems != _problems;
            if (problemsChange) _dirty = true;
            _problems = problems;
            if (problemsChange) problemsChanged?.Invoke(this);

            if (!_dirty) return;
            _dirty = false;
            WaterEffects effects = WaterEffects.Resolve(_quality, toggles, problems);
            if (!playing) effects = WaterEffects.InEditMode(effects);
            bool effectsChange = !effects.Equals(_effects);
            _effects = effects;
            if (effectsChange) effectsChanged?.Invoke(this);
            _keywordsApplied = false;
            if (WaterValidation.IsValidSize(_size)) UpdateMesh();
        }

#if UNITY_EDITOR
        // The material asset edited in Play Mode (the inspector marks it dirty) reaches the runtime copy: its values
        // and keywords, then the component's own per-frame and per-camera values over them again. Editor only.
        MaterialEdits _templateEdits;
        EditModeSave _editModeSave;

        bool SyncTemplateEdits()
        {
            if (_template == null || _instance == null || !_templateEdits.Changed(_template)) return false;
            _instance.CopyPropertiesFromMaterial(_template);
            _keywordsApplied = false;
            _dirty = true;
            return true;
        }

        // Before a save in Edit Mode: the renderer gets its own mesh and material back.
        void TakeOutForSave()
        {
            ReleaseMaterial();
            ReleaseMesh();
        }

        void PutBackAfterSave()
        {
            _dirty = true;
            Refresh();
            if (!isReady) return;
            PushFrameValues();
            flowUpdated?.Invoke(this);
        }
#endif

        void CreateMaterial(Material template)
        {
            _instance = RuntimeMaterial.Copy(template);
            _renderer.sharedMaterial = _instance;
#if UNITY_EDITOR
            _templateEdits.Reset(template);
#endif
        }

        void ReleaseMaterial()
        {
            if (_renderer != null && _instance != null && _renderer.sharedMaterial == _instance)
                _renderer.sharedMaterial = _originalMaterial;
            ObjectUtility.Destroy(_instance);
            _instance = null;
            _template = null;
            _keywordsApplied = false;
        }

        void UpdateMesh()
        {
            if (_mesh != null && _meshSize == _size) return;
            if (_mesh == null) _mesh = QuadMesh.Create("Sailing+ AR Water", QuadMesh.Horizontal(_size));
            else QuadMesh.Apply(_mesh, QuadMesh.Horizontal(_size));
            _meshSize = _size;
            _filter.sharedMesh = _mesh;
        }

        void ReleaseMesh()
        {
            if (_filter != null && _mesh != null && _filter.sharedMesh == _mesh)
                _filter.sharedMesh = _originalMesh;
            ObjectUtility.Destroy(_mesh);
            _mesh = null;
        }

        #endregion

        #region Per-camera refraction source

        void OnBeginCameraRendering(ScriptableRenderContext context, Camera camera)
        {
            if (!isReady) return;
            CameraType type = camera.cameraType;
            if (type != CameraType.Game && type != CameraType.SceneView) return;
#if UNITY_EDITOR
            // Edit Mode runs LateUpdate only when the scene changes; a material edit repaints the views.
            if (!Application.isPlaying && SyncTemplateEdits()) PushFrameValues();
#endif

            bool hasData = _cameraData.TryGet(camera, out UniversalAdditionalCameraData data);
            UniversalRenderPipelineAsset pipeline = UniversalRenderPipeline.asset;
            bool opaque = CameraOverride.Resolve(hasData,
                hasData ? data.requiresColorOption : CameraOverrideOption.UsePipelineSettings,
                pipeline != null && pipeline.supportsCameraOpaqueTexture);
            RefractionSource source = RefractionRules.Choose(_effects.refraction, opaque, CameraFeedTexture.isAvailable);
            // Tells ARCameraFeed whether this camera's water reads the feed (its copy of the next frame depends on it).
            CameraFeedDemand.Report(Time.frameCount, CameraFeedDemand.WaterReaders(_effects.reflection, _effects.refraction, opaque));
            EnvironmentDepthLevel depth = EnvironmentDepth.For(camera);
            bool depthTexture = CameraOverride.Resolve(hasData, hasData ? data.requiresDepthOption : CameraOverrideOption.UsePipelineSettings,
                pipeline != null && pipeline.supportsCameraDepthTexture);

            // One material, several cameras a frame: the keywords follow the camera about to render.
            WaterKeywords keywords = WaterKeywords.For(_effects, source, depth, depthTexture, _causticsTarget);
            if (!_keywordsApplied || keywords != _keywords)
            {
                keywords.ApplyTo(_instance);
                _keywords = keywords;
                _keywordsApplied = true;
            }
            // Where the real world's depth is in the depth buffer, the water tests its depth nearer the camera, so the
            // real surface it lies on does not hide it; elsewhere (the paper's phone, the Scene view) its own depth.
            float bias = EnvironmentDepth.TestBias(depth, _instance.GetFloat(ShaderIDs.EdgeSoftness));
            if (_instance.GetFloat(ShaderIDs.DepthTestBias) != bias) _instance.SetFloat(ShaderIDs.DepthTestBias, bias);

            if (type != CameraType.Game) return;
            _gameCameraSource = source;
            bool depthChange = depth != _gameCameraDepth;
            _gameCameraDepth = depth;
            if (depthChange) environmentDepthChanged?.Invoke(this);
            if (Application.isPlaying && _effects.refraction && _sourceReport.Changed((int)source))
                _sourceReport.Report((int)source, RefractionRules.Describe(source), this, warning: source == RefractionSource.None);
        }

        #endregion

        #region Gizmos

#if UNITY_EDITOR
        void OnDrawGizmosSelected()
        {
            GetCorners(out Vector3 c0, out Vector3 c1, out Vector3 c2, out Vector3 c3);
            Gizmos.color = new Color(0.2f, 0.7f, 1f, 1f);
            GizmoShapes.DrawQuad(c0, c1, c2, c3);
            Vector3 middle = center;
            Gizmos.DrawLine(middle, middle + up * (0.25f * Mathf.Max(worldSize.x, worldSize.y)));
        }
#endif

        #endregion
    }
}
