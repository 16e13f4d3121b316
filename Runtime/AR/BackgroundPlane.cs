using System;
using Unity.XR.CoreUtils;
using UnityEngine;

namespace SailingPlus.ARWater.AR
{
    /// <summary>
    /// The paper's background plane: a quad showing the camera image that orbits the water, turned by the camera's yaw,
    /// so the planar reflection mirrors the room; the main camera never draws it.
    /// </summary>
    // Placed in PlanarReflection.beforeReflectionRender: after AR Foundation's pose driver (onBeforeRender), per
    // camera.
    [DisallowMultipleComponent]
    [RequireComponent(typeof(MeshFilter), typeof(MeshRenderer))]
    [AddComponentMenu("Sailing+/AR Water/Background Plane")]
    public sealed partial class BackgroundPlane : MonoBehaviour
    {
        /// <summary>
        /// What is wrong with the plane's setup (<see cref="BackgroundPlaneProblems.None"/> when nothing is).
        /// </summary>
        public BackgroundPlaneProblems problems => _problems;

        /// <summary>The reflection in use (the field, or the one found for an empty field).</summary>
        public PlanarReflection boundReflection => _boundReflection;

        /// <summary>
        /// The main camera in use (the field, or the XR Origin's or MainCamera-tagged camera for an empty field).
        /// </summary>
        public Camera boundMainCamera => _camera;

        MeshFilter _filter;
        MeshRenderer _renderer;
        Mesh _originalMesh;
        Mesh _mesh;
        PlanarReflection _boundReflection;
        Camera _camera;
        int _removedLayer = LayerRules.NoLayer;
        int _appliedLayer = LayerRules.NoLayer;
        int _cameraLookupFrame;
        int _layerBeforeEnable = LayerRules.NoLayer;
        string _sharedWith = string.Empty;
        bool _dirty = true;
        BackgroundPlaneProblems _problems;
        ProblemReport _report;
        Action<Camera, Pose> _onBeforeReflectionRender;

        void OnEnable()
        {
            _filter = GetComponent<MeshFilter>();
            _renderer = GetComponent<MeshRenderer>();
            _originalMesh = _filter.sharedMesh;
            _mesh = QuadMesh.Create("Sailing+ AR Water Background Plane", QuadMesh.Vertical());
            _filter.sharedMesh = _mesh;
            _onBeforeReflectionRender ??= OnBeforeReflectionRender;
            // A layer the project named for the plane wins over the prefab's (user layer 8 may be taken).
            int layer = BackgroundPlaneRules.ChooseLayer(gameObject.layer, LayerMask.NameToLayer(LayerRules.BackgroundLayerName));
            if (layer != gameObject.layer)
            {
                _layerBeforeEnable = gameObject.layer;
                gameObject.layer = layer;
            }
            _dirty = true;
            Bind();
            Check();
        }

        void OnDisable()
        {
            BindReflection(null);
            RestoreMainCameraMask();
            _camera = null;
            _appliedLayer = LayerRules.NoLayer;
            if (_layerBeforeEnable != LayerRules.NoLayer) gameObject.layer = _layerBeforeEnable;
            _layerBeforeEnable = LayerRules.NoLayer;
            _sharedWith = string.Empty;
            if (_filter != null && _filter.sharedMesh == _mesh) _filter.sharedMesh = _originalMesh;
            ObjectUtility.Destroy(_mesh);
            _mesh = null;
            _report.Reset();
        }

        void LateUpdate()
        {
            // Without a camera (an XR Origin spawned after this plane, or the bound one destroyed) the lookup is
            // retried, throttled: each try searches the scene.
            if (_dirty || gameObject.layer != _appliedLayer
                || (_camera == null && BackgroundPlaneRules.ShouldLookUpCamera(Time.frameCount, _cameraLookupFrame)))
                Bind();
            Check();
        }

        void Bind()
        {
            _dirty = false;
            BindReflection(_reflection != null ? _reflection : GetComponentInParent<PlanarReflection>());
            Camera camera = _mainCamera;
            if (camera == null)
            {
                camera = FindMainCamera();
                _cameraLookupFrame = Time.frameCount;
            }
            if (camera != _camera)
            {
                RestoreMainCameraMask();
                _camera = camera;
            }
            ApplyLayer();
        }

        static Camera FindMainCamera()
        {
            var origin = FindAnyObjectByType<XROrigin>();
            if (origin != null && origin.Camera != null) return origin.Camera;
            return Camera.main;
        }

        void BindReflection(PlanarReflection reflection)
        {
            if (reflection == _boundReflection) return;
            if (_boundReflection != null)
            {
                _boundReflection.beforeReflectionRender -= _onBeforeReflectionRender;
                if (_boundReflection.backgroundLayer == _appliedLayer) _boundReflection.backgroundLayer = LayerRules.NoLayer;
                _boundReflection.backgroundMinimumSize = PlanarReflection.DefaultBackgroundMinimumSize;
            }
            _boundReflection = reflection;
            if (_boundReflection != null) _boundReflection.beforeReflectionRender += _onBeforeReflectionRender;
        }

        // The analytic tier sizes its picture of the plane as this quad is sized (BackgroundOrbit.ReflectedPlaneSize
        // with the same minimum), so the low tier reflects what the planar tier would.
        void PublishMinimumSize()
        {
            if (_boundReflection != null) _boundReflection.backgroundMinimumSize = _minimumSize;
        }

        void ApplyLayer()
        {
            int layer = gameObject.layer;
            _appliedLayer = layer;
            _sharedWith = RenderersSharingLayer(gameObject);
            if (_boundReflection != null) _boundReflection.backgroundLayer = layer;
            PublishMinimumSize();

            int waterLayer = WaterLayer();
            bool safe = BackgroundPlaneRules.MayEditMainCameraMask(BackgroundPlaneRules.Check(layer, waterLayer, true, 0, true, true, true));
            if (!_manageMainCameraMask || !safe || _camera == null)
            {
                RestoreMainCameraMask();
                return;
            }
            if (_removedLayer == layer) return;
            RestoreMainCameraMask();
            if (!LayerRules.Contains(_camera.cullingMask, layer)) return;
            _camera.cullingMask = LayerRules.MainCameraMask(_camera.cullingMask, layer);
            _removedLayer = layer;
        }

        // Puts back only what this component took out.
        void RestoreMainCameraMask()
        {
            if (_camera != null && _removedLayer != LayerRules.NoLayer)
                _camera.cullingMask |= LayerRules.Bit(_removedLayer);
            _removedLayer = LayerRules.NoLayer;
        }

        /// <summary>
        /// The other renderers (active or not) on the plane's layer, named (BackgroundPlaneRules.Names); empty on
        /// Default or when none. It searches the scene: the component calls it at enable and when the layer changes.
        /// </summary>
        public static string RenderersSharingLayer(GameObject plane)
        {
            int layer = plane.layer;
            if (layer == 0) return string.Empty;
            var names = new string[BackgroundPlaneRules.SharedNamesShown];
            int count = 0;
            foreach (Renderer r in FindObjectsByType<Renderer>(FindObjectsInactive.Include, FindObjectsSortMode.None))
            {
                if (r.gameObject == plane || r.gameObject.layer != layer) continue;
                if (count < names.Length) names[count] = r.name;
                count++;
            }
            return BackgroundPlaneRules.Names(names, count);
        }

        int WaterLayer()
        {
            WaterSurface water = _boundReflection != null ? _boundReflection.water : null;
            return water != null ? water.layer : LayerRules.NoLayer;
        }

        // Cheap every frame (no allocation): notices a user or script putting the layer back on the main camera.
        void Check()
        {
            WaterSurface water = _boundReflection != null ? _boundReflection.water : null;
            bool planar = water != null && water.effects.needsReflectionCamera;
            _problems = BackgroundPlaneRules.Check(gameObject.layer, WaterLayer(), _camera != null,
                _camera != null ? _camera.cullingMask : 0, _boundReflection != null, planar || water == null || !water.isReady,
                _renderer.sharedMaterial != null, _sharedWith.Length > 0);
            // An idle plane under a non-planar tier is a valid choice: shown in the inspector, not logged.
            BackgroundPlaneProblems logged = _problems & ~BackgroundPlaneProblems.NotPlanar;
            if (_report.Changed((int)logged))
                _report.Report((int)logged, BackgroundPlaneRules.Describe(logged, _sharedWith), this);
        }

        void OnBeforeReflectionRender(Camera camera, Pose pose)
        {
            Transform t = transform;
            t.SetPositionAndRotation(pose.position, pose.rotation);
            // Sized for the reflection camera's mirrored view, pitch included; the analytic tier gets the same size.
            WaterSurface water = _boundReflection != null ? _boundReflection.water : null;
            // TryGetPlane leaves a zero plane ("none": the camera's own view) when the water has none.
            Vector4 plane = Vector4.zero;
            if (water != null && water.TryGetPlane(out Plane p)) plane = new Vector4(p.normal.x, p.normal.y, p.normal.z, p.distance);
            Vector2 size = BackgroundOrbit.ReflectedPlaneSize(pose, camera.worldToCameraMatrix, camera.projectionMatrix, plane, _minimumSize);
            Vector3 parentScale = t.parent != null ? t.parent.lossyScale : Vector3.one;
            t.localScale = new Vector3(size.x / NonZero(parentScale.x), size.y / NonZero(parentScale.y), 1f);
        }

        static float NonZero(float value) => Mathf.Abs(value) > 1e-6f ? value : 1f;
    
#if UNITY_EDITOR
        // The orbit circle (paper, Figure 11) and the plane's current pose.
        void OnDrawGizmosSelected()
        {
            PlanarReflection reflection = _reflection != null ? _reflection : GetComponentInParent<PlanarReflection>();
            WaterSurface water = reflection != null ? reflection.GetComponent<WaterSurface>() : null;
            if (water == null) return;
            float radius = BackgroundOrbit.Radius(reflection.backgroundRadius, water.worldSize);
            Vector3 orbitCenter = water.center + water.up * reflection.backgroundHeight;
            Gizmos.color = new Color(1f, 0.5f, 0.9f, 1f);
            GizmoShapes.DrawCircle(orbitCenter, water.up, radius);
            GizmoShapes.DrawCircle(water.center, water.up, radius);

            Transform t = transform;
            Vector3 right = t.right * (0.5f * t.lossyScale.x), top = t.up * (0.5f * t.lossyScale.y);
            Vector3 p = t.position;
            GizmoShapes.DrawQuad(p - right - top, p - right + top, p + right + top, p + right - top);
            Gizmos.DrawLine(orbitCenter, p);
        }
#endif
    }
}
