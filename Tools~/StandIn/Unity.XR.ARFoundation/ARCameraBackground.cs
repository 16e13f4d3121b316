using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    public class ARCameraBackground : MonoBehaviour
    {
        public Material material => throw StandInEngine.Missing();
        public bool backgroundRenderingEnabled => throw StandInEngine.Missing();
        public XRCameraBackgroundRenderingMode currentRenderingMode => throw StandInEngine.Missing();
    }
}
