using UnityEngine.SubsystemsImplementation;

namespace UnityEngine.XR.ARSubsystems
{
    public class XROcclusionSubsystem : SubsystemWithProvider<XROcclusionSubsystem, XROcclusionSubsystemDescriptor, XROcclusionSubsystem.Provider>
    {
        public XROcclusionSubsystem() => throw StandInEngine.Missing();

        public EnvironmentDepthMode requestedEnvironmentDepthMode { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public EnvironmentDepthMode currentEnvironmentDepthMode => throw StandInEngine.Missing();

        public abstract class Provider : SubsystemProvider<XROcclusionSubsystem>
        {
        }
    }
}
