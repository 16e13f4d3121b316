using System;

namespace UnityEngine.XR.ARFoundation
{
    // As AR Foundation 6.0.8's: the plane whose boundary changed; equal when the planes are.
    public struct ARPlaneBoundaryChangedEventArgs : IEquatable<ARPlaneBoundaryChangedEventArgs>
    {
        public ARPlane plane { get; private set; }

        public ARPlaneBoundaryChangedEventArgs(ARPlane plane)
        {
            if (plane == null)
                throw new ArgumentNullException(nameof(plane));
            this.plane = plane;
        }

        public override int GetHashCode() => plane == null ? 0 : plane.GetHashCode();

        public override bool Equals(object obj) => obj is ARPlaneBoundaryChangedEventArgs other && Equals(other);

        public override string ToString() => plane == null ? "(null)" : plane.name;

        public bool Equals(ARPlaneBoundaryChangedEventArgs other) => plane == other.plane;

        public static bool operator ==(ARPlaneBoundaryChangedEventArgs lhs, ARPlaneBoundaryChangedEventArgs rhs) => lhs.Equals(rhs);

        public static bool operator !=(ARPlaneBoundaryChangedEventArgs lhs, ARPlaneBoundaryChangedEventArgs rhs) => !lhs.Equals(rhs);
    }
}
