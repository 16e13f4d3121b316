using UnityEngine.SubsystemsImplementation;

namespace UnityEngine.XR.ARSubsystems
{
    public class XROcclusionSubsystemDescriptor : SubsystemDescriptorWithProvider<XROcclusionSubsystem, XROcclusionSubsystem.Provider>
    {
        XROcclusionSubsystemDescriptor() { }

        public Supported environmentDepthImageSupported => throw StandInEngine.Missing();
        public Supported environmentDepthTemporalSmoothingSupported => throw StandInEngine.Missing();
    }
}
