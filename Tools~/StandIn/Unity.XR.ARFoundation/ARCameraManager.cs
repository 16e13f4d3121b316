using System;
using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    // Base list shortened to the base class: the stand-in declares no ISerializationCallbackReceiver.
    public sealed class ARCameraManager : SubsystemLifecycleManager<XRCameraSubsystem, XRCameraSubsystemDescriptor, XRCameraSubsystem.Provider>
    {
        public event Action<ARCameraFrameEventArgs> frameReceived
        {
            add => throw StandInEngine.Missing();
            remove => throw StandInEngine.Missing();
        }

        public bool imageStabilizationEnabled => throw StandInEngine.Missing();
        public Material cameraMaterial => throw StandInEngine.Missing();
        public LightEstimation requestedLightEstimation { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public LightEstimation currentLightEstimation => throw StandInEngine.Missing();
        public CameraBackgroundRenderingMode requestedBackgroundRenderingMode { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public XRCameraBackgroundRenderingMode currentRenderingMode => throw StandInEngine.Missing();
    }
}
