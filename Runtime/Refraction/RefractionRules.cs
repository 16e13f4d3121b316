namespace SailingPlus.ARWater
{
    internal static class RefractionRules
    {
        // The opaque texture holds the camera image and the boats and caustics under the water, so it wins;
        // the camera-feed copy is the fallback; with neither, refraction would sample nothing and is off.
        public static RefractionSource Choose(bool refractionWanted, bool opaqueTextureAvailable, bool cameraFeedAvailable)
        {
            if (!refractionWanted) return RefractionSource.None;
            if (opaqueTextureAvailable) return RefractionSource.OpaqueTexture;
            if (cameraFeedAvailable) return RefractionSource.CameraFeed;
            return RefractionSource.None;
        }

        public static string Describe(RefractionSource source)
        {
            switch (source)
            {
                case RefractionSource.OpaqueTexture:
                    return "Refraction samples URP's opaque texture: the camera image with the boats and caustics under the water.";
                case RefractionSource.CameraFeed:
                    return "Refraction samples the AR camera-feed copy (URP's Opaque Texture is off): boats and caustics under the water are not refracted.";
                default:
                    return "Refraction is off: URP's Opaque Texture is off and there is no AR camera feed (add ARCameraFeed to the AR camera).";
            }
        }
    }
}
