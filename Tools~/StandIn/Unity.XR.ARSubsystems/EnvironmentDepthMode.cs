namespace UnityEngine.XR.ARSubsystems
{
    public enum EnvironmentDepthMode
    {
        Disabled = 0,
        Fastest = 1,
        Medium = 2,
        Best = 3,
    }

    // As AR Foundation's: every mode but Disabled produces depth.
    public static class EnvironmentDepthModeExtension
    {
        public static bool Enabled(this EnvironmentDepthMode environmentDepthMode) => environmentDepthMode != EnvironmentDepthMode.Disabled;
    }
}
