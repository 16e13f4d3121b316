using System;
using UnityEngine;
using UnityEngine.Rendering;

namespace SailingPlus.ARWater
{
    /// <summary>
    /// The paper's caustics plane: light focused by the water's ripples, added onto the real ground under the water
    /// (used when the water's Caustics Target is Plane). It renders in Edit Mode too, where it stays where it was placed.
    /// </summary>
    [ExecuteAlways]
    [DisallowMultipleComponent]
    [RequireComponent(typeof(MeshFilter), typeof(MeshRenderer))]
    [AddComponentMenu("Sailing+/AR Water/Caustics Plane")]
    public sealed partial class CausticsPlane : MonoBehaviour
    {
        /// <summary>The material this plane renders with this session.</summary>
        public Material runtimeMaterial => _instance;

        /// <summary>Whether the caustics draw (the water's effects allow them and there is a material).</summary>
        public bool isActive => _renderer != null && _renderer.enabled && _instance != null;

        WaterSurface _source;
        MeshFilter _filter;
        MeshRenderer _renderer;
        Mesh _originalMesh;
        Material _originalMaterial;
        Material _template;
        Material _instance;
        // The runtime material's own queue, as copied from the template.
        int _materialQueue;
        Mesh _mesh;
        Vector2 _meshSize;
        bool _rendererWasEnabled;
        bool _dirty = true;
        ProblemReport _report;
        Action<WaterSurface> _onFlowUpdated;
        Action<ScriptableRenderContext, Camera> _onBeginCameraRendering;

        void OnEnable()
        {
            _filter = GetComponent<MeshFilter>();
            _renderer = GetComponent<MeshRenderer>();
            _originalMesh = _filter.sharedMesh;
            _originalMaterial = _renderer.sharedMaterial;
            _rendererWasEnabled = _renderer.enabled;
            _onFlowUpdated ??= OnFlowUpdated;
            _onBeginCameraRendering ??= OnBeginCameraRendering;
            RenderPipelineManager.beginCameraRendering += _onBeginCameraRendering;
#if UNITY_EDITOR
            _editModeSave ??= new EditModeSave(Release, PutBackAfterSave);
            _editModeSave.Enable();
#endif
            _dirty = true;
            Bind();
        }

        void OnDisable()
        {
            RenderPipelineManager.beginCameraRendering -= _onBeginCameraRendering;
#if UNITY_EDITOR
            _editModeSave.Disable();
#endif
            Unbind();
            Release();
            _report.Reset();
        }

        // The renderer's own mesh, material and enabled state back; the copies destroyed.
        void Release()
        {
            if (_renderer != null)
            {
                if (_instance != null && _renderer.sharedMaterial == _instance) _renderer.sharedMaterial = _originalMaterial;
                _renderer.enabled = _rendererWasEnabled;
            }
            if (_filter != null && _mesh != null && _filter.sharedMesh == _mesh) _filter.sharedMesh = _originalMesh;
            ObjectUtility.Destroy(_instance);
            ObjectUtility.Destroy(_mesh);
            _instance = null;
            _template = null;
            _mesh = null;
        }

        void Update()
        {
#if UNITY_EDITOR
            _editModeSave.PutBack();
#endif
            // A material the renderer was given since (AddComponent, then the material) is its own again.
            Material assigned = _renderer.sharedMaterial;
            if (assigned != _instance && assigned != _originalMaterial)
            {
                _originalMaterial = assigned;
                _dirty = true;
            }
            // Rebinding only when the reference changes: no GetComponent per frame.
            if (_dirty) Bind();
#if UNITY_EDITOR
            SyncTemplateEdits();
#endif
        }

#if UNITY_EDITOR
        // The material asset edited in Play Mode (the inspector marks it dirty) reaches the runtime copy; the flow
        // values the water pushes each frame are written over it again. Editor only.
        MaterialEdits _templateEdits;
        EditModeSave _editModeSave;

        void SyncTemplateEdits()
        {
            if (_template == null || _instance == null || !_templateEdits.Changed(_template)) return;
            _instance.CopyPropertiesFromMaterial(_template);
        }

        void PutBackAfterSave()
        {
            _dirty = true;
            Bind();
            if (_source != null && _source.isReady) OnFlowUpdated(_source);
        }
#endif

        void Bind()
        {
            _dirty = false;
            WaterSurface water = _water != null ? _water : GetComponentInParent<WaterSurface>();
            if (water != _source)
            {
                Unbind();
                _source = water;
                if (_source != null) _source.flowUpdated += _onFlowUpdated;
            }

            Material template = _material != null ? _material : _originalMaterial;
            if (template != _template)
            {
                if (_instance != null && _renderer.sharedMaterial == _instance) _renderer.sharedMaterial = _originalMaterial;
                ObjectUtility.Destroy(_instance);
                _instance = null;
                _template = template;
                if (template != null)
                {
                    _instance = RuntimeMaterial.Copy(template);
                    _materialQueue = _instance.renderQueue;
                    _renderer.sharedMaterial = _instance;
#if UNITY_EDITOR
                    _templateEdits.Reset(template);
#endif
                }
            }

            int problem = _source == null ? 1 : _template == null ? 2 : 0;
            // In Edit Mode the inspector shows it; the console would repeat it after every script reload.
            if (Application.isPlaying && _report.Changed(problem))
                _report.Report(problem, problem == 1 ? "No WaterSurface to follow: set one, or put the caustics under the water. Caustics are off."
                    : problem == 2 ? "No caustics material: assign one on the CausticsPlane or its MeshRenderer. Caustics are off." : null, this);
            if (problem != 0) _renderer.enabled = false;
        }

        void Unbind()
        {
            if (_source != null) _source.flowUpdated -= _onFlowUpdated;
            _source = null;
        }

        // Runs right after the water pushed its flow phase for this frame.
        void OnFlowUpdated(WaterSurface water)
        {
            if (_instance == null) return;
            // The water draws its own caustics unless its target is this plane.
            bool on = water.effects.caustics && water.causticsTarget == CausticsTarget.Plane;
            if (_renderer.enabled != on) _renderer.enabled = on;
            if (!on) return;

            Transform waterTransform = water.transform;
            Transform t = transform;
            // In Edit Mode a written transform would be saved with the scene (and differ from a prefab by rounding).
            if (Application.isPlaying)
                t.SetPositionAndRotation(CausticsPlacement.PlanePosition(waterTransform.position, waterTransform.up), waterTransform.rotation);

            // The water's world size in this plane's own units: right under any parent, not only under the water.
            Vector2 size = CausticsPlacement.MeshSize(water.worldSize, t.lossyScale);
            Mesh assigned = _filter.sharedMesh;
            if (_mesh == null || assigned != _mesh || _meshSize != size)
            {
                if (assigned != _mesh) _originalMesh = assigned;
                if (_mesh == null) _mesh = QuadMesh.Create("Sailing+ AR Water Caustics", QuadMesh.Horizontal(size));
                else QuadMesh.Apply(_mesh, QuadMesh.Horizontal(size));
                _meshSize = size;
                _filter.sharedMesh = _mesh;
            }

            Material source = water.runtimeMaterial;
            FlowProperties.Copy(source, _instance);
            _instance.SetFloat(ShaderIDs.CausticsDepth, CausticsPlacement.LookupDepth(_depth));
            CausticsKeywords.ApplyTo(_instance, water.effects);
        }

        // The water's own material holds the user's Edge Softness; the level is this camera's, whatever order the
        // cameras' callbacks run in.
        void OnBeginCameraRendering(ScriptableRenderContext context, Camera camera)
        {
            if (_instance == null || _source == null || !_renderer.enabled) return;
            Material water = _source.runtimeMaterial;
            if (water == null) return;
            EnvironmentDepthLevel level = EnvironmentDepth.For(camera);
            float bias = EnvironmentDepth.TestBias(level, water.GetFloat(ShaderIDs.EdgeSoftness));
            if (_instance.GetFloat(ShaderIDs.DepthTestBias) != bias) _instance.SetFloat(ShaderIDs.DepthTestBias, bias);
            int queue = CausticsPlacement.DrawQueue(level, _materialQueue);
            if (_instance.renderQueue != queue) _instance.renderQueue = queue;
        }
    
#if UNITY_EDITOR
        // The quad that renders, just under the surface, and the ground the lookup pretends, `depth` under the water.
        void OnDrawGizmosSelected()
        {
            WaterSurface water = _water != null ? _water : GetComponentInParent<WaterSurface>();
            if (water == null) return;
            water.GetCorners(out Vector3 c0, out Vector3 c1, out Vector3 c2, out Vector3 c3);
            Vector3 under = CausticsPlacement.PlanePosition(water.center, water.up) - water.center;
            Vector3 down = -water.up * CausticsPlacement.LookupDepth(_depth);
            Gizmos.color = new Color(1f, 0.9f, 0.4f, 1f);
            GizmoShapes.DrawQuad(c0 + under, c1 + under, c2 + under, c3 + under);
            Gizmos.color = new Color(1f, 0.9f, 0.4f, 0.5f);
            GizmoShapes.DrawQuad(c0 + down, c1 + down, c2 + down, c3 + down);
            Gizmos.DrawLine(c0, c0 + down);
            Gizmos.DrawLine(c2, c2 + down);
        }
#endif
    }
}
