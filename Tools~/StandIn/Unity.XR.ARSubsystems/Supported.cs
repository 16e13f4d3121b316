namespace UnityEngine.XR.ARSubsystems
{
    public enum Supported
    {
        Unknown,
        Unsupported,
        Supported,
    }
}
