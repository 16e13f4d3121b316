using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    // As AR Foundation 6.0.8's ARPlaneMeshVisualizer: builds a mesh from the plane's boundary (ARPlaneMeshGenerator)
    // when enabled and when the boundary changes, gives it to the GameObject's MeshFilter, and enables the
    // MeshRenderer only while this component is enabled, the plane's tracking state is at least the threshold, the
    // session is past Ready and (with hideSubsumed) the plane is not subsumed. No LineRenderer or MeshCollider is
    // emulated.
    [RequireComponent(typeof(ARPlane))]
    public sealed class ARPlaneMeshVisualizer : MonoBehaviour
    {
        [SerializeField]
        TrackingState m_TrackingStateVisibilityThreshold = TrackingState.Limited;

        [SerializeField]
        bool m_HideSubsumed = true;

        ARPlane m_Plane;

        public Mesh mesh { get; private set; }

        public TrackingState trackingStateVisibilityThreshold
        {
            get => m_TrackingStateVisibilityThreshold;
            set
            {
                m_TrackingStateVisibilityThreshold = value;
                UpdateVisibility();
            }
        }

        public bool hideSubsumed
        {
            get => m_HideSubsumed;
            set
            {
                m_HideSubsumed = value;
                UpdateVisibility();
            }
        }

        void OnBoundaryChanged(ARPlaneBoundaryChangedEventArgs eventArgs)
        {
            if (!ARPlaneMeshGenerator.TryGenerateMesh(mesh, m_Plane.m_Boundary))
                return;
            var meshFilter = GetComponent<MeshFilter>();
            if (meshFilter != null)
                meshFilter.sharedMesh = mesh;
        }

        void DisableComponents()
        {
            enabled = false;
            UpdateVisibility();
        }

        void UpdateVisibility()
        {
            bool visible = enabled
                && m_Plane.trackingState >= m_TrackingStateVisibilityThreshold
                && ARSession.state > ARSessionState.Ready
                && (!m_HideSubsumed || m_Plane.subsumedBy == null);
            var meshRenderer = GetComponent<MeshRenderer>();
            if (meshRenderer)
                meshRenderer.enabled = visible;
        }

        void Awake()
        {
            mesh = new Mesh();
            m_Plane = GetComponent<ARPlane>();
        }

        void OnEnable()
        {
            m_Plane.boundaryChanged += OnBoundaryChanged;
            UpdateVisibility();
            OnBoundaryChanged(default(ARPlaneBoundaryChangedEventArgs));
        }

        void OnDisable()
        {
            m_Plane.boundaryChanged -= OnBoundaryChanged;
            UpdateVisibility();
        }

        void Update()
        {
            if (m_Plane.subsumedBy != null)
                DisableComponents();
            else
                UpdateVisibility();
        }
    }
}
