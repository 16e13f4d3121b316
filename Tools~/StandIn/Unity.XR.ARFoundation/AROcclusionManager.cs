using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    public sealed class AROcclusionManager : SubsystemLifecycleManager<XROcclusionSubsystem, XROcclusionSubsystemDescriptor, XROcclusionSubsystem.Provider>
    {
        public EnvironmentDepthMode requestedEnvironmentDepthMode { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public EnvironmentDepthMode currentEnvironmentDepthMode => throw StandInEngine.Missing();
        public bool environmentDepthTemporalSmoothingRequested { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public OcclusionPreferenceMode requestedOcclusionPreferenceMode { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public OcclusionPreferenceMode currentOcclusionPreferenceMode => throw StandInEngine.Missing();
    }
}
