using UnityEngine.Rendering.Universal;

namespace SailingPlus.ARWater
{
    internal static class CameraOverride
    {
        // A per-camera override (Opaque or Depth Texture) as URP resolves it; no camera data (Scene view): the
        // pipeline's
        // (URP 17.0.4 UniversalAdditionalCameraData.requiresColorTexture).
        public static bool Resolve(bool hasCameraData, CameraOverrideOption cameraOption, bool pipelineSetting)
        {
            if (!hasCameraData || cameraOption == CameraOverrideOption.UsePipelineSettings) return pipelineSetting;
            return cameraOption == CameraOverrideOption.On;
        }
    }
}
