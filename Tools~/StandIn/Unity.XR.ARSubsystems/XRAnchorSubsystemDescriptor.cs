using UnityEngine.SubsystemsImplementation;

namespace UnityEngine.XR.ARSubsystems
{
    // ARCore 6.0.7's anchor descriptor: anchors can be attached to trackables (planes) and added synchronously.
    public class XRAnchorSubsystemDescriptor : SubsystemDescriptorWithProvider<XRAnchorSubsystem, XRAnchorSubsystem.Provider>
    {
        internal XRAnchorSubsystemDescriptor() { }

        public bool supportsTrackableAttachments => true;

        public bool supportsSynchronousAdd => true;
    }
}
