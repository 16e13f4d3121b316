using UnityEngine.Rendering.Universal;

namespace SailingPlus.ARWater
{
    internal static class CameraOverride
    {
        // What URP does for a camera setting with a per-camera override (Opaque Texture, Depth Texture): the camera's
        // own override, or the pipeline asset's setting when it has no UniversalAdditionalCameraData (Scene view) or
        // says "Use Pipeline Settings".
        public static bool Resolve(bool hasCameraData, CameraOverrideOption cameraOption, bool pipelineSetting)
        {
            if (!hasCameraData || cameraOption == CameraOverrideOption.UsePipelineSettings) return pipelineSetting;
            return cameraOption == CameraOverrideOption.On;
        }
    }
}
