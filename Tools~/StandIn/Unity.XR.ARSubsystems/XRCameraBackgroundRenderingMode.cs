namespace UnityEngine.XR.ARSubsystems
{
    public enum XRCameraBackgroundRenderingMode : byte
    {
        None = 0,
        BeforeOpaques,
        AfterOpaques,
    }
}
