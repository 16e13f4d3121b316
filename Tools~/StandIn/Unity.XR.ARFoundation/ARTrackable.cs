using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    public abstract class ARTrackable : MonoBehaviour, ITrackable
    {
        // The emulation's trackable ID (AR Foundation's TrackableId, which the stand-in does not declare).
        internal ulong m_TrackableId;

        public abstract TrackingState trackingState { get; }
    }

    // The trackable's session-relative data, as its manager last set it. The tracking state is the provider's for the
    // trackable: the simulated phone tracks what it found (Tracking) until its manager says otherwise.
    public class ARTrackable<TSessionRelativeData, TTrackable> : ARTrackable
        where TSessionRelativeData : struct, ITrackable
        where TTrackable : ARTrackable<TSessionRelativeData, TTrackable>
    {
        [SerializeField]
        bool m_DestroyOnRemoval = true;

        internal TSessionRelativeData m_SessionRelativeData;
        internal TrackingState m_TrackingState = TrackingState.Tracking;

        // Whether the manager destroys the GameObject when the trackable is removed.
        public bool destroyOnRemoval
        {
            get => m_DestroyOnRemoval;
            set => m_DestroyOnRemoval = value;
        }

        public override TrackingState trackingState => m_TrackingState;
    }
}
