namespace UnityEngine.XR.ARFoundation
{
    public enum CameraBackgroundRenderingMode : byte
    {
        Any,
        BeforeOpaques,
        AfterOpaques,
    }
}
