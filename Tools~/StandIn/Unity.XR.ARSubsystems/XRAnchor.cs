using System;

namespace UnityEngine.XR.ARSubsystems
{
    // An anchor as the provider reports it, in session space. The emulation keeps its trackable ID and pose internal
    // (the stand-in does not declare TrackableId); equal when every field is, as AR Foundation 6.0.8's.
    public struct XRAnchor : ITrackable, IEquatable<XRAnchor>
    {
        internal ulong m_TrackableId;
        internal Pose m_Pose;
        internal TrackingState m_TrackingState;

        internal XRAnchor(ulong trackableId, Pose pose, TrackingState trackingState)
        {
            m_TrackableId = trackableId;
            m_Pose = pose;
            m_TrackingState = trackingState;
        }

        public Pose pose => m_Pose;

        public TrackingState trackingState => m_TrackingState;

        public bool Equals(XRAnchor other)
            => m_TrackableId == other.m_TrackableId && m_Pose.Equals(other.m_Pose) && m_TrackingState == other.m_TrackingState;

        public override bool Equals(object obj) => obj is XRAnchor other && Equals(other);

        public override int GetHashCode()
        {
            unchecked
            {
                int hash = m_TrackableId.GetHashCode();
                hash = hash * 486187739 + m_Pose.GetHashCode();
                hash = hash * 486187739 + ((int)m_TrackingState).GetHashCode();
                return hash;
            }
        }

        public static bool operator ==(XRAnchor lhs, XRAnchor rhs) => lhs.Equals(rhs);

        public static bool operator !=(XRAnchor lhs, XRAnchor rhs) => !lhs.Equals(rhs);
    }
}
