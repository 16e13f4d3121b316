using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    // As AR Foundation 6.0.8's ARAnchor: its pose is the provider's (ARAnchorManager sets it each update); disabled
    // (destroyed included), it asks the manager to remove it from the provider. An ARAnchor added as a component by
    // a script (ARAnchorManager.TryAddAnchor from OnEnable) is not emulated: it stays unknown to the provider.
    [DisallowMultipleComponent]
    public sealed class ARAnchor : ARTrackable<XRAnchor, ARAnchor>
    {
        void OnDisable()
        {
            if (ARAnchorManager.instance is ARAnchorManager manager)
            {
                manager.TryRemoveAnchor(this);
            }
        }
    }
}
