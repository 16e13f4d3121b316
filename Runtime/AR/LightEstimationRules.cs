using System;
using System.Text;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.AR
{
    /// <summary>
    /// What keeps AR light estimates from reaching the light (<see cref="ARLightEstimation.problems"/>).
    /// </summary>
    [Flags]
    public enum LightEstimationProblems
    {
        /// <summary>Nothing does.</summary>
        None = 0,

        /// <summary>
        /// No ARCameraManager on this GameObject (or assigned): there are no frames to read estimates from.
        /// </summary>
        NoCameraManager = 1 << 0,
        /// <summary>ARCameraManager.requestedLightEstimation is None: AR Foundation estimates nothing.</summary>
        NotRequested = 1 << 1,
        /// <summary>
        /// Frames arrive, but the provider estimates none of what was requested (or the device has no AR).
        /// </summary>
        NotSupported = 1 << 2,
        /// <summary>
        /// It estimates only part of what was requested (ARCore has one mode at a time: ambient intensity, or
        /// Environmental HDR); the rest keeps the scene's values.
        /// </summary>
        PartlySupported = 1 << 3,
        /// <summary>
        /// No target light and no RenderSettings.sun: only the ambient probe can follow the estimate.
        /// </summary>
        NoTargetLight = 1 << 4,
        /// <summary>
        /// The target light is not directional: URP's main light, which the water's glint and the caustics use, is.
        /// </summary>
        NotDirectional = 1 << 5,

        /// <summary>Nothing to apply at all.</summary>
        Blocking = NoCameraManager | NotRequested | NotSupported,
    }

    internal static class LightEstimationRules
    {
        // Frames to wait before judging what the device estimates: the provider may start a mode a few frames after
        // the session (a judgement at the first frame would warn and then take it back).
        public const int FramesBeforeJudgingSupport = 30;

        public static LightEstimationProblems Check(bool hasCameraManager, LightEstimation requested, LightEstimation current,
            ARSessionState state, int framesReceived, bool hasTargetLight, bool targetIsDirectional)
        {
            var problems = LightEstimationProblems.None;
            if (!hasCameraManager) problems |= LightEstimationProblems.NoCameraManager;
            else if (requested == LightEstimation.None) problems |= LightEstimationProblems.NotRequested;
            else if (state == ARSessionState.Unsupported) problems |= LightEstimationProblems.NotSupported;
            else if (framesReceived >= FramesBeforeJudgingSupport)
            {
                if ((current & requested) == LightEstimation.None) problems |= LightEstimationProblems.NotSupported;
                else if ((requested & ~current) != LightEstimation.None) problems |= LightEstimationProblems.PartlySupported;
            }
            if (!hasTargetLight) problems |= LightEstimationProblems.NoTargetLight;
            else if (!targetIsDirectional) problems |= LightEstimationProblems.NotDirectional;
            return problems;
        }

        // Whether to warn (or only inform) about these problems.
        public static bool IsWarning(LightEstimationProblems problems) => (problems & ~LightEstimationProblems.PartlySupported) != 0;

        public static string Describe(LightEstimationProblems problems, LightEstimation requested, LightEstimation current)
        {
            if (problems == LightEstimationProblems.None) return string.Empty;
            var text = new StringBuilder();
            ProblemText.Append(text, problems, LightEstimationProblems.NoCameraManager,
                "No ARCameraManager on this GameObject and none assigned: there is no light estimate to apply. Put the component on the AR camera.");
            ProblemText.Append(text, problems, LightEstimationProblems.NotRequested,
                "The ARCameraManager requests no light estimation: set its Light Estimation (e.g. Main Light Direction, Main Light Intensity and Ambient Spherical Harmonics, ARCore's Environmental HDR).");
            ProblemText.Append(text, problems, LightEstimationProblems.NotSupported,
                "This device estimates none of the requested light (" + requested + "): the scene keeps its own light.");
            ProblemText.Append(text, problems, LightEstimationProblems.PartlySupported,
                "This device estimates " + current + " of the requested " + requested + "; the rest keeps the scene's values.");
            ProblemText.Append(text, problems, LightEstimationProblems.NoTargetLight,
                "No target light and no sun in the Lighting settings: only the ambient light follows the estimate. Assign the scene's Directional Light.");
            ProblemText.Append(text, problems, LightEstimationProblems.NotDirectional,
                "The target light is not directional: URP's main light, which lights the water's glint and the caustics, is a directional light.");
            return text.ToString();
        }
    }
}
