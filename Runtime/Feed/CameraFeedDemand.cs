using System;

namespace SailingPlus.ARWater
{
    /// <summary>What reads _ARWaterCameraFeedTex this frame.</summary>
    [Flags]
    public enum CameraFeedReaders
    {
        /// <summary>Nothing reads the copy.</summary>
        None = 0,

        /// <summary>
        /// The background plane, drawn only by a planar reflection that renders (reads it at the reflection's size).
        /// </summary>
        BackgroundPlane = 1 << 0,
        /// <summary>The analytic reflection (the low tier): the water samples the feed across its pixels.</summary>
        AnalyticReflection = 1 << 1,
        /// <summary>Refraction without URP's opaque texture (_REFRACTION_FEED).</summary>
        Refraction = 1 << 2,
    }

    // Who reads the camera-feed copy: readers report while frame N renders, frame N + 1's copy decides from that.
    internal static class CameraFeedDemand
    {
        // A reader missing for this many frames stops the copy (a camera skipped for a frame does not).
        public const int GraceFrames = 2;

        static int s_Frame = int.MinValue;
        static CameraFeedReaders s_Readers;
        static float s_ReflectionScale;

        // Play Mode entered without a domain reload keeps statics: the last session's readers are gone.
        [UnityEngine.RuntimeInitializeOnLoadMethod(UnityEngine.RuntimeInitializeLoadType.SubsystemRegistration)]
        static void ResetStatics()
        {
            s_Frame = int.MinValue;
            s_Readers = CameraFeedReaders.None;
            s_ReflectionScale = 0f;
        }

        // The last frame any reader reported, what read it, and the background plane's largest reflection scale (0:
        // none).
        public static int lastFrame => s_Frame;
        public static CameraFeedReaders lastReaders => s_Readers;
        public static float lastReflectionScale => s_ReflectionScale;

        // Called by the readers while a camera renders; None records nothing.
        public static void Report(int frame, CameraFeedReaders readers, float reflectionScale = 0f)
        {
            if (readers == CameraFeedReaders.None) return;
            if (frame != s_Frame)
            {
                s_Frame = frame;
                s_Readers = CameraFeedReaders.None;
                s_ReflectionScale = 0f;
            }
            s_Readers |= readers;
            if ((readers & CameraFeedReaders.BackgroundPlane) != 0 && reflectionScale > s_ReflectionScale) s_ReflectionScale = reflectionScale;
        }

        // The analytic reflection, and refraction without URP's opaque texture (whether or not a copy exists yet).
        public static CameraFeedReaders WaterReaders(ReflectionMode reflection, bool refraction, bool opaqueTextureAvailable)
        {
            var readers = CameraFeedReaders.None;
            if (reflection == ReflectionMode.Analytic) readers |= CameraFeedReaders.AnalyticReflection;
            if (refraction && !opaqueTextureAvailable) readers |= CameraFeedReaders.Refraction;
            return readers;
        }

        // Copies while a reader reported, or the copier was enabled, within GraceFrames.
        public static bool IsNeeded(int frame, int lastReaderFrame, int enabledFrame)
            => Within(frame, lastReaderFrame) || Within(frame, enabledFrame);

        // The readers of the last frame that had any, if that is within GraceFrames of `frame`; else None.
        public static CameraFeedReaders Recent(int frame, int lastReaderFrame, CameraFeedReaders lastReaders)
            => Within(frame, lastReaderFrame) ? lastReaders : CameraFeedReaders.None;

        static bool Within(int frame, int since) => since != int.MinValue && frame - since >= 0 && frame - since <= GraceFrames;

        // The reflections' share of the size they are seen at: both the analytic reflection and the background plane
        // (in the planar one) show the image through the Fresnel weight and the ripples, so half the copy's size
        // changes under 1 % of a phone-size frame by more than 2/255 and no pixel by more than 16/255 (DESIGN.md).
        public const float ReflectedImageFactor = 0.5f;

        // The largest size a reader needs: refraction the configured scale; the analytic reflection half of it; the
        // background plane half the reflection texture it is seen through, at most half the configured scale (an
        // unknown reflection scale: the configured one); nobody yet, the configured scale.
        public static float Scale(float configuredScale, CameraFeedReaders readers, float reflectionScale)
        {
            if (readers == CameraFeedReaders.None) return configuredScale;
            float need = 0f;
            if ((readers & CameraFeedReaders.Refraction) != 0) need = configuredScale;
            if ((readers & CameraFeedReaders.AnalyticReflection) != 0) need = Math.Max(need, configuredScale * ReflectedImageFactor);
            if ((readers & CameraFeedReaders.BackgroundPlane) != 0)
                need = Math.Max(need, reflectionScale > 0f ? Math.Min(configuredScale, reflectionScale) * ReflectedImageFactor : configuredScale);
            return need;
        }
    }
}
