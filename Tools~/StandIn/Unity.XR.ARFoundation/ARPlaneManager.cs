using System.Collections.Generic;
using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    // As AR Foundation 6.0.8's ARPlaneManager: the requested detection mode (everything by default) goes to the
    // plane subsystem when it starts and reads back from it; the current mode is what ARCore detects of it
    // (horizontal and vertical planes) while the subsystem runs. While the session tracks, each surface of the
    // simulated phone that the requested mode covers becomes an ARPlane (the plane prefab's instance where one is
    // set, else a new GameObject "ARPlane <id>") under the origin's TrackablesParent at the surface's pose, and each
    // update after sets its pose and boundary again (a surface moved by ARSimulation: tracking refining it); a surface
    // taken away from the simulation removes its plane. Planes stay when detection is switched off, as ARCore's do.
    [DisallowMultipleComponent]
    [RequireComponent(typeof(Unity.XR.CoreUtils.XROrigin))]
    public sealed class ARPlaneManager : ARTrackableManager<XRPlaneSubsystem, XRPlaneSubsystemDescriptor, XRPlaneSubsystem.Provider, BoundedPlane, ARPlane>
    {
        [SerializeField]
        GameObject m_PlanePrefab;

        [SerializeField]
        PlaneDetectionMode m_DetectionMode = (PlaneDetectionMode)(-1);

        public GameObject planePrefab
        {
            get => m_PlanePrefab;
            set => m_PlanePrefab = value;
        }

        public PlaneDetectionMode requestedDetectionMode
        {
            get => subsystem?.m_RequestedDetectionMode ?? m_DetectionMode;
            set
            {
                m_DetectionMode = value;
                if (enabled && subsystem != null)
                    subsystem.m_RequestedDetectionMode = value;
            }
        }

        public PlaneDetectionMode currentDetectionMode
            => subsystem != null && subsystem.m_Running
                ? subsystem.m_RequestedDetectionMode & (PlaneDetectionMode.Horizontal | PlaneDetectionMode.Vertical)
                : PlaneDetectionMode.None;

        protected override void OnBeforeStart()
        {
            subsystem.m_RequestedDetectionMode = m_DetectionMode;
        }

        internal ARPlane GetPlane(ulong trackableId) => GetTrackable(trackableId);

        internal override void UpdateTrackables()
        {
            foreach (SimulatedSurface surface in ARSimulation.DetectedSurfaces(subsystem))
            {
                if (m_TrackablesById.TryGetValue(surface.trackableId, out ARPlane existing) && existing != null)
                {
                    // ARTrackableManager.CreateOrUpdateTrackable: the session-relative data, then the pose, then the
                    // plane's boundary (ARPlaneManager.OnAfterSetSessionRelativeData).
                    existing.m_SessionRelativeData = surface.ToBoundedPlane();
                    existing.transform.localPosition = surface.pose.position;
                    existing.transform.localRotation = surface.pose.rotation;
                    existing.UpdateBoundary();
                    continue;
                }
                m_TrackablesById[surface.trackableId] = CreatePlane(surface);
            }

            List<ulong> removed = null;
            foreach (KeyValuePair<ulong, ARPlane> entry in m_TrackablesById)
                if (!ARSimulation.surfaces.Exists(s => s.trackableId == entry.Key))
                    (removed ??= new List<ulong>()).Add(entry.Key);
            if (removed == null) return;
            foreach (ulong id in removed)
            {
                ARPlane plane = m_TrackablesById[id];
                m_TrackablesById.Remove(id);
                if (plane != null && plane.destroyOnRemoval) Destroy(plane.gameObject);
            }
        }

        ARPlane CreatePlane(SimulatedSurface surface)
        {
            Transform parent = origin != null && origin.TrackablesParent != null ? origin.TrackablesParent : transform;
            GameObject go = m_PlanePrefab != null ? Instantiate(m_PlanePrefab, parent) : new GameObject();
            if (m_PlanePrefab == null) go.transform.SetParent(parent, false);
            go.name = "ARPlane " + surface.trackableId;
            go.transform.localPosition = surface.pose.position;
            go.transform.localRotation = surface.pose.rotation;
            ARPlane plane = go.GetComponent<ARPlane>();
            if (plane == null) plane = go.AddComponent<ARPlane>();
            plane.m_TrackableId = surface.trackableId;
            plane.m_SessionRelativeData = surface.ToBoundedPlane();
            plane.UpdateBoundary();
            return plane;
        }
    }
}
