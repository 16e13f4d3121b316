namespace UnityEngine.XR.ARSubsystems
{
    public enum OcclusionPreferenceMode
    {
        PreferEnvironmentOcclusion = 0,
        PreferHumanOcclusion = 1,
        NoOcclusion = 2,
    }
}
