using System;
using System.Collections.Generic;
using Unity.XR.CoreUtils;
using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    // As AR Foundation 6.0.8's ARAnchorManager over ARCore's anchors (ARSimulation): AttachAnchor asks the provider for
    // an anchor on a plane at a world pose (taken to session space by the origin's TrackablesParent) and creates its
    // GameObject at once ("Anchor <id>", the anchor prefab's instance where one is set, under TrackablesParent; pending
    // until the provider first reports it); each Update while the subsystem runs sets every anchor's pose from the
    // provider (an anchor on a plane follows the plane) and removes (destroys, with destroyOnRemoval) the anchors the
    // provider no longer has. TryRemoveAnchor removes one from the provider; a pending one is destroyed at once, others
    // at the next Update, as the provider reports them removed. Adding anchors without a plane (TryAddAnchorAsync) and
    // saving or loading them are not emulated.
    [DisallowMultipleComponent]
    [RequireComponent(typeof(XROrigin))]
    public sealed class ARAnchorManager : ARTrackableManager<XRAnchorSubsystem, XRAnchorSubsystemDescriptor, XRAnchorSubsystem.Provider, XRAnchor, ARAnchor>
    {
        [SerializeField]
        GameObject m_AnchorPrefab;

        readonly HashSet<ulong> m_Pending = new HashSet<ulong>();

        // ARTrackableManager.instance: the last manager enabled (ARAnchor asks it to remove itself).
        internal static ARAnchorManager instance { get; private set; }

        public GameObject anchorPrefab
        {
            get => m_AnchorPrefab;
            set => m_AnchorPrefab = value;
        }

        protected override void OnEnable()
        {
            base.OnEnable();
            instance = this;
        }

        public ARAnchor AttachAnchor(ARPlane plane, Pose pose)
        {
            if (!enabled)
                throw new InvalidOperationException("Cannot create an anchor from a disabled anchor manager.");
            if (subsystem == null)
                throw new InvalidOperationException("Anchor manager has no subsystem. Enable the manager first.");
            if (plane == null)
                throw new ArgumentNullException(nameof(plane));

            Transform parent = TrackablesParent();
            // TransformExtensions.InverseTransformPose (XR Core Utilities).
            var sessionRelativePose = new Pose(parent.InverseTransformPoint(pose.position), Quaternion.Inverse(parent.rotation) * pose.rotation);
            if (!ARSimulation.TryAttachAnchor(subsystem, plane.m_TrackableId, sessionRelativePose, out XRAnchor sessionRelativeData))
                return null;
            ARAnchor anchor = CreateAnchor(sessionRelativeData);
            m_Pending.Add(anchor.m_TrackableId);
            return anchor;
        }

        public bool TryRemoveAnchor(ARAnchor anchor)
        {
            if (!enabled)
                throw new InvalidOperationException("Cannot remove an anchor from a disabled anchor manager.");
            if (anchor == null)
                throw new ArgumentNullException(nameof(anchor));
            if (subsystem == null)
                return false;
            if (!ARSimulation.TryRemoveAnchor(subsystem, anchor.m_TrackableId))
                return false;
            // DestroyPendingTrackable.
            if (m_Pending.Remove(anchor.m_TrackableId))
            {
                m_TrackablesById.Remove(anchor.m_TrackableId);
                if (anchor.destroyOnRemoval) Destroy(anchor.gameObject);
            }
            return true;
        }

        internal override void UpdateTrackables()
        {
            foreach (ARSimulation.SimulatedAnchor simulated in ARSimulation.anchors)
                if (m_TrackablesById.TryGetValue(simulated.trackableId, out ARAnchor anchor) && anchor != null)
                {
                    m_Pending.Remove(simulated.trackableId);
                    SetSessionRelativeData(anchor, simulated.ToXRAnchor());
                }

            List<ulong> removed = null;
            foreach (KeyValuePair<ulong, ARAnchor> entry in m_TrackablesById)
                if (!m_Pending.Contains(entry.Key) && !ARSimulation.anchors.Exists(a => a.trackableId == entry.Key))
                    (removed ??= new List<ulong>()).Add(entry.Key);
            if (removed == null) return;
            foreach (ulong id in removed)
            {
                ARAnchor anchor = m_TrackablesById[id];
                m_TrackablesById.Remove(id);
                if (anchor != null && anchor.destroyOnRemoval) Destroy(anchor.gameObject);
            }
        }

        Transform TrackablesParent() => origin.TrackablesParent != null ? origin.TrackablesParent : origin.transform;

        // ARTrackableManager.CreateTrackable: the GameObject made inactive, its data and pose set, then activated.
        ARAnchor CreateAnchor(XRAnchor data)
        {
            GameObject go;
            bool active = true;
            if (m_AnchorPrefab == null)
            {
                go = new GameObject();
                go.SetActive(false);
                go.transform.SetParent(TrackablesParent(), false);
            }
            else
            {
                active = m_AnchorPrefab.activeSelf;
                m_AnchorPrefab.SetActive(false);
                go = Instantiate(m_AnchorPrefab, TrackablesParent());
                m_AnchorPrefab.SetActive(active);
            }
            go.name = "Anchor " + data.m_TrackableId;
            ARAnchor anchor = go.GetComponent<ARAnchor>();
            if (anchor == null) anchor = go.AddComponent<ARAnchor>();
            anchor.m_TrackableId = data.m_TrackableId;
            m_TrackablesById.Add(data.m_TrackableId, anchor);
            SetSessionRelativeData(anchor, data);
            go.SetActive(active);
            return anchor;
        }

        void SetSessionRelativeData(ARAnchor anchor, XRAnchor data)
        {
            anchor.m_SessionRelativeData = data;
            anchor.m_TrackingState = data.m_TrackingState;
            Transform parent = TrackablesParent();
            anchor.transform.SetPositionAndRotation(parent.TransformPoint(data.m_Pose.position), parent.rotation * data.m_Pose.rotation);
        }
    }
}
