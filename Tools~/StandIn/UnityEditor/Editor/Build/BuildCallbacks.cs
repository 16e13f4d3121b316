using System;
using UnityEditor.Build.Reporting;

namespace UnityEditor.Build
{
    public interface IOrderedCallback
    {
        int callbackOrder { get; }
    }

    public interface IPreprocessBuildWithReport : IOrderedCallback
    {
        void OnPreprocessBuild(BuildReport report);
    }

    // Thrown by a build callback to stop the build (Scripting Reference, BuildFailedException).
    public class BuildFailedException : Exception
    {
        public BuildFailedException(string message) : base(message) { }
        public BuildFailedException(Exception innerException) : base(null, innerException) { }
    }
}

namespace UnityEditor.Build.Reporting
{
    public sealed class BuildReport : UnityEngine.Object
    {
        internal BuildReport(BuildTargetGroup group) => summary = new BuildSummary(group);

        public BuildSummary summary { get; }
    }

    public struct BuildSummary
    {
        internal BuildSummary(BuildTargetGroup group) => platformGroup = group;

        public BuildTargetGroup platformGroup { get; }
    }
}
