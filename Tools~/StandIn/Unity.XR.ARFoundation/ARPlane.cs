using System;
using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    // As AR Foundation 6.0.8's ARPlane for its shape: the normal is the GameObject's up, the center the plane's
    // center in world space, the size and extents (half the size) its session-relative data's. Its boundary (plane
    // space, x and z of the plane's pose) is the simulated surface's rectangle, in the order ARPlane.UpdateBoundary
    // gives a rectangle; a change beyond vertexChangedThreshold raises boundaryChanged in the plane's next Update.
    // The boundary is kept internal (Unity's is a NativeArray, which the stand-in does not declare); a simulated
    // plane is never subsumed.
    public sealed class ARPlane : ARTrackable<BoundedPlane, ARPlane>
    {
        [SerializeField]
        float m_VertexChangedThreshold = 0.01f;

        internal Vector2[] m_Boundary;
        Vector2[] m_OldBoundary;
        bool m_HasBoundaryChanged;

        public float vertexChangedThreshold
        {
            get => m_VertexChangedThreshold;
            set => m_VertexChangedThreshold = Mathf.Max(0f, value);
        }

        public event Action<ARPlaneBoundaryChangedEventArgs> boundaryChanged;

        public Vector3 normal => transform.up;

        public ARPlane subsumedBy { get; internal set; }

        public Vector2 centerInPlaneSpace => m_SessionRelativeData.m_Center;

        public Vector3 center => transform.TransformPoint(new Vector3(centerInPlaneSpace.x, 0f, centerInPlaneSpace.y));

        public Vector2 size => m_SessionRelativeData.m_Size;

        public Vector2 extents => m_SessionRelativeData.m_Size * 0.5f;

        // ARPlane.UpdateBoundary for a provider without boundary vertices, which is what a rectangle gives: its corners.
        internal void UpdateBoundary()
        {
            m_Boundary ??= new Vector2[4];
            Vector2 e = extents;
            m_Boundary[0] = new Vector2(-e.x, -e.y);
            m_Boundary[1] = new Vector2(-e.x, e.y);
            m_Boundary[2] = new Vector2(e.x, e.y);
            m_Boundary[3] = new Vector2(e.x, -e.y);
            if (boundaryChanged != null)
                CheckForBoundaryChanges();
        }

        void OnValidate()
        {
            vertexChangedThreshold = Mathf.Max(0f, vertexChangedThreshold);
        }

        void CheckForBoundaryChanges()
        {
            if (m_OldBoundary == null || m_Boundary.Length != m_OldBoundary.Length || vertexChangedThreshold == 0f)
            {
                CopyBoundaryAndSetChangedFlag();
                return;
            }
            float thresholdSquared = vertexChangedThreshold * vertexChangedThreshold;
            for (int i = 0; i < m_Boundary.Length; ++i)
                if ((m_Boundary[i] - m_OldBoundary[i]).sqrMagnitude > thresholdSquared)
                {
                    CopyBoundaryAndSetChangedFlag();
                    break;
                }
        }

        void CopyBoundaryAndSetChangedFlag()
        {
            m_OldBoundary = (Vector2[])m_Boundary.Clone();
            m_HasBoundaryChanged = true;
        }

        void Update()
        {
            if (m_HasBoundaryChanged && boundaryChanged != null)
            {
                m_HasBoundaryChanged = false;
                boundaryChanged?.Invoke(new ARPlaneBoundaryChangedEventArgs(this));
            }
        }
    }
}
