namespace UnityEditor
{
    // UnityCsReference 6000.0 (Editor/Mono/BuildTargetGroup.cs): the groups the package names.
    public enum BuildTargetGroup
    {
        Unknown = 0,
        Standalone = 1,
        iOS = 4,
        Android = 7,
        WebGL = 13,
    }
}
