using UnityEngine.SubsystemsImplementation;

namespace UnityEngine.XR.ARFoundation
{
    public class SubsystemLifecycleManager<TSubsystem, TSubsystemDescriptor, TProvider> : MonoBehaviour
        where TSubsystem : SubsystemWithProvider<TSubsystem, TSubsystemDescriptor, TProvider>, new()
        where TSubsystemDescriptor : SubsystemDescriptorWithProvider<TSubsystem, TProvider>
        where TProvider : SubsystemProvider<TSubsystem>
    {
        public TSubsystem subsystem => throw StandInEngine.Missing();
        public TSubsystemDescriptor descriptor => throw StandInEngine.Missing();
    }
}
