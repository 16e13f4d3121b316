using System;
using System.Text;
using UnityEngine;
using UnityEngine.Experimental.Rendering;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.AR
{
    /// <summary>What keeps the AR camera image from being copied (<see cref="ARCameraFeed.problems"/>).</summary>
    [Flags]
    public enum CameraFeedProblems
    {
        /// <summary>Nothing does.</summary>
        None = 0,
        /// <summary>ARSession.state is None: no ARSession in the scene, or it is disabled.</summary>
        NoSession = 1 << 0,
        /// <summary>ARSession.state is Unsupported: this device has no AR.</summary>
        Unsupported = 1 << 1,
        /// <summary>The ARCameraBackground on this camera is disabled.</summary>
        CameraBackgroundDisabled = 1 << 2,
        /// <summary>
        /// ARCameraBackground has no material (no camera subsystem, or a custom material left empty).
        /// </summary>
        NoBackgroundMaterial = 1 << 3,
        /// <summary>
        /// Image stabilization (EIS): ARCore's background shader reads 3-component UVs of its stabilized mesh and
        /// divides by z; a blit quad has none, so the copy would be garbage. The copy is refused.
        /// </summary>
        ImageStabilization = 1 << 4,
        /// <summary>
        /// Tracking, but the background material holds no camera texture under any property the frames name.
        /// </summary>
        NoCameraImage = 1 << 5,

        /// <summary>The problems with which nothing is copied.</summary>
        Blocking = NoSession
 | Unsupported | CameraBackgroundDisabled | NoBackgroundMaterial | ImageStabilization | NoCameraImage,
    }

    internal static class CameraFeedRules
    {
        public static CameraFeedProblems Check(ARSessionState state, bool cameraBackgroundEnabled, bool hasBackgroundMaterial, bool imageStabilization,
            bool hasCameraImage = true)
        {
            var problems = CameraFeedProblems.None;
            if (state == ARSessionState.None) problems |= CameraFeedProblems.NoSession;
            else if (state == ARSessionState.Unsupported) problems |= CameraFeedProblems.Unsupported;
            if (!cameraBackgroundEnabled) problems |= CameraFeedProblems.CameraBackgroundDisabled;
            // The material only exists once the camera subsystem runs; before tracking that is not a problem yet.
            else if (!hasBackgroundMaterial && state == ARSessionState.SessionTracking) problems |= CameraFeedProblems.NoBackgroundMaterial;
            else if (hasBackgroundMaterial && !hasCameraImage && state == ARSessionState.SessionTracking) problems |= CameraFeedProblems.NoCameraImage;
            if (imageStabilization) problems |= CameraFeedProblems.ImageStabilization;
            return problems;
        }

        // Copy this frame only when nothing blocks it and AR Foundation draws the background (it has a frame).
        public static bool CanCopy(CameraFeedProblems problems, bool backgroundRenderingEnabled, bool hasMaterial, bool hasCameraTexture)
            => (problems & CameraFeedProblems.Blocking) == 0 && backgroundRenderingEnabled && hasMaterial && hasCameraTexture;

        // The copy is screen-aligned (display matrix applied), so it has the camera's aspect, reduced.
        public static Vector2Int Size(int cameraPixelWidth, int cameraPixelHeight, float scale)
            => ReflectionTextureSize.Compute(cameraPixelWidth, cameraPixelHeight, scale);

        // The ARCore background shader outputs linear colour in a linear project and gamma colour in a gamma
        // one; an sRGB target in a linear project (plain UNorm in gamma) stores each the way Unity samples it.
        public static GraphicsFormat Format(bool linearColorSpace)
            => linearColorSpace ? GraphicsFormat.R8G8B8A8_SRGB : GraphicsFormat.R8G8B8A8_UNorm;

        public static string Describe(CameraFeedProblems problems)
        {
            if (problems == CameraFeedProblems.None) return string.Empty;
            var text = new StringBuilder();
            ProblemText.Append(text, problems, CameraFeedProblems.NoSession, "No active ARSession: there is no camera image to copy. Refraction uses URP's opaque texture if it is on; the background plane is black.");
            ProblemText.Append(text, problems, CameraFeedProblems.Unsupported, "AR is not supported on this device: no camera image. Refraction uses URP's opaque texture if it is on; the background plane is black.");
            ProblemText.Append(text, problems, CameraFeedProblems.CameraBackgroundDisabled, "The ARCameraBackground on this camera is disabled: no camera image to copy.");
            ProblemText.Append(text, problems, CameraFeedProblems.NoBackgroundMaterial, "ARCameraBackground has no material (no camera subsystem running, or its custom material is empty): no camera image to copy.");
            ProblemText.Append(text, problems, CameraFeedProblems.ImageStabilization, "Image stabilization is on: ARCore draws the camera image through its stabilized mesh, which a copy cannot reproduce, so there is no copy (the background plane is black; refraction uses URP's opaque texture if it is on). Turn Image Stabilization off on the ARCameraManager.");
            ProblemText.Append(text, problems, CameraFeedProblems.NoCameraImage, "The camera background's material has no camera texture (none under the property names its frames give): nothing to copy.");
            return text.ToString();
        }
    }
}
