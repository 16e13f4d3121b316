using UnityEngine.SubsystemsImplementation;

namespace UnityEngine.XR.ARSubsystems
{
    // ARCore's anchor subsystem over the simulated phone (ARSimulation keeps the anchors, as a provider's native
    // code does).
    public class XRAnchorSubsystem : TrackingSubsystem<XRAnchor, XRAnchorSubsystem, XRAnchorSubsystemDescriptor, XRAnchorSubsystem.Provider>
    {
        public XRAnchorSubsystem() { }

        internal bool m_Running;

        public abstract class Provider : SubsystemProvider<XRAnchorSubsystem>
        {
        }
    }
}
