using System;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.AR
{
    /// <summary>Which parts of a light an estimate drives.</summary>
    [Flags]
    public enum LightEstimateFields
    {
        /// <summary>None.</summary>
        None = 0,
        /// <summary>The light's intensity.</summary>
        Intensity = 1 << 0,
        /// <summary>The light's colour.</summary>
        Color = 1 << 1,
        /// <summary>The light's colour temperature.</summary>
        ColorTemperature = 1 << 2,
        /// <summary>The light's direction (its rotation).</summary>
        Direction = 1 << 3,
        /// <summary>The ambient light probe (RenderSettings.ambientProbe).</summary>
        AmbientProbe = 1 << 4,
    }

    /// <summary>
    /// The light as the estimate wants it, field by field (only the fields in <c>fields</c> hold a value).
    /// </summary>
    public struct LightEstimate
    {
        /// <summary>The fields that hold a value.</summary>
        public LightEstimateFields fields;
        /// <summary>The light's intensity, as Light.intensity takes it.</summary>
        public float intensity;
        /// <summary>Gamma-space colour, as Light.color takes it (Unity linearises it in a Linear project).</summary>
        public Color color;
        /// <summary>The colour temperature, kelvin, as Light.colorTemperature takes it.</summary>
        public float colorTemperature;
        /// <summary>The light's rotation, from the estimated main light direction.</summary>
        public Quaternion rotation;
        /// <summary>The ambient spherical harmonics, as RenderSettings.ambientProbe takes them.</summary>
        public SphericalHarmonicsL2 ambientProbe;

        /// <summary>Whether the estimate holds a field.</summary>
        /// <param name="field">The field or fields asked about.</param>
        /// <returns>True when every field asked about holds a value.</returns>
        public bool Has(LightEstimateFields field) => (fields & field) == field;

    }

    // The part of a Light (and its transform) the estimate drives.
    internal struct LightSettings
    {
        public Quaternion rotation;
        public Color color;
        public float intensity;
        public bool useColorTemperature;
        public float colorTemperature;
    }

    // AR Foundation's light estimate -> the scene's directional light and ambient probe. Pure functions; the
    // ARLightEstimation component reads the frame's ARLightEstimationData, calls these and writes the results.
    //
    // How AR Foundation 6.0 means the values (its manual's camera components page, ARLightEstimationData and
    // XRCameraFrame, the samples' HDR light estimation):
    // - mainLightDirection points away from the light, the way the light shines: the light's forward.
    // - averageMainLightBrightness (mainLightIntensityLumens / 2000, in [0, 1]) is the main light's intensity.
    // - averageBrightness (ambient intensity mode) is the frame's mean pixel value in gamma space: linearised and taken
    //   relative to photographic middle grey (18 %), the level a camera's auto-exposure aims at, so a normally exposed
    //   room gives the multiplier itself and a room too dark for the camera less. Used only without a main light value.
    // - mainLightColor, else colorCorrection. Light.color is a gamma-space colour in both colour spaces: URP 17.0.4 sets
    //   GraphicsSettings.lightsUseLinearIntensity in a Linear project, so Unity lights with color.linear * intensity,
    //   and a Gamma project shades in gamma space with color * intensity.
    //   - mainLightColor is the main light's per-channel intensity (AR Foundation's ToString: "Main Light Channel
    //     Intensity"; ARCore's Environmental HDR main light intensity, which ARCore's own HDR sample shader uses as
    //     linear radiance and converts to sRGB only at the end): linear, and its brightness is the intensity's job,
    //     so it is divided by its largest channel and gamma-encoded (MainLightColor).
    //   - colorCorrection is in gamma space (ARCore: "Color correction values are reported in gamma color space",
    //     green = 1): assigned as it is; its alpha (platform-specific) is dropped.
    // - averageColorTemperature (Kelvin) goes to Light.colorTemperature with useColorTemperature on.
    // - ambientSphericalHarmonics is already Unity's SphericalHarmonicsL2: it becomes RenderSettings.ambientProbe.
    // Values that are not finite are ignored (the field keeps its last value).
    internal static class LightEstimateMapping
    {
        // Linear reflectance of photographic middle grey.
        public const float MiddleGrey = 0.18f;
        public const float MaximumIntensity = 8f;
        // Light.colorTemperature's range in the inspector.
        public const float MinimumColorTemperature = 1000f;
        public const float MaximumColorTemperature = 20000f;

        // The fields of `data` that have a usable value, merged into `target` (fields absent this frame keep their
        // last value, so a light estimate that skips a frame does not make the light jump back). Returns the fields
        // this frame provided.
        public static LightEstimateFields Merge(ref LightEstimate target, ARLightEstimationData data, float intensityMultiplier)
        {
            var provided = LightEstimateFields.None;

            float? main = data.averageMainLightBrightness;
            float? ambient = data.averageBrightness;
            if (main.HasValue && IsFinite(main.Value))
            {
                target.intensity = IntensityFromMainLight(main.Value, intensityMultiplier);
                provided |= LightEstimateFields.Intensity;
            }
            else if (ambient.HasValue && IsFinite(ambient.Value))
            {
                target.intensity = IntensityFromBrightness(ambient.Value, intensityMultiplier);
                provided |= LightEstimateFields.Intensity;
            }

            Color? mainColor = data.mainLightColor;
            Color? correction = data.colorCorrection;
            if (mainColor.HasValue && TryColor(mainColor.Value, out Color c1))
            {
                target.color = MainLightColor(c1);
                provided |= LightEstimateFields.Color;
            }
            else if (correction.HasValue && TryColor(correction.Value, out Color c2))
            {
                target.color = c2;
                provided |= LightEstimateFields.Color;
            }

            float? kelvin = data.averageColorTemperature;
            if (kelvin.HasValue && IsFinite(kelvin.Value))
            {
                target.colorTemperature = Mathf.Clamp(kelvin.Value, MinimumColorTemperature, MaximumColorTemperature);
                provided |= LightEstimateFields.ColorTemperature;
            }

            Vector3? direction = data.mainLightDirection;
            if (direction.HasValue && TryRotation(direction.Value, out Quaternion rotation))
            {
                target.rotation = rotation;
                provided |= LightEstimateFields.Direction;
            }

            SphericalHarmonicsL2? probe = data.ambientSphericalHarmonics;
            if (probe.HasValue && IsFinite(probe.Value))
            {
                target.ambientProbe = probe.Value;
                provided |= LightEstimateFields.AmbientProbe;
            }

            target.fields |= provided;
            return provided;
        }

        // averageMainLightBrightness in [0, 1] times the multiplier, in [0, MaximumIntensity].
        public static float IntensityFromMainLight(float averageMainLightBrightness, float multiplier)
            => ClampIntensity(Mathf.Clamp01(averageMainLightBrightness) * multiplier);

        // The frame's gamma-space mean pixel value, linearised, over middle grey, times the multiplier.
        public static float IntensityFromBrightness(float averageBrightness, float multiplier)
            => ClampIntensity(Mathf.GammaToLinearSpace(Mathf.Clamp01(averageBrightness)) / MiddleGrey * multiplier);

        static float ClampIntensity(float intensity) => IsFinite(intensity) ? Mathf.Clamp(intensity, 0f, MaximumIntensity) : 0f;

        // The light's rotation for a direction it shines in: forward = the direction, up as close to world up as it
        // can be (world forward when shining straight up or down). False for a zero or non-finite direction.
        public static bool TryRotation(Vector3 direction, out Quaternion rotation)
        {
            rotation = Quaternion.identity;
            if (!IsFinite(direction.x) || !IsFinite(direction.y) || !IsFinite(direction.z)) return false;
            float length = direction.magnitude;
            if (!(length > 1e-6f) || !IsFinite(length)) return false;
            Vector3 forward = direction / length;
            Vector3 up = Mathf.Abs(forward.y) > 0.999f ? Vector3.forward : Vector3.up;
            rotation = Quaternion.LookRotation(forward, up);
            return true;
        }

        // Colour components clamped to >= 0, alpha 1; false when one is not finite.
        // A linear per-channel light intensity (non-negative) as Light.color: divided by its largest channel (the hue
        // only; the intensity comes from the main light's brightness), then gamma-encoded. The same in Linear and Gamma
        // projects, since Light.color is gamma-space in both. All channels 0: black.
        public static Color MainLightColor(Color linearIntensity)
        {
            float max = Mathf.Max(linearIntensity.r, Mathf.Max(linearIntensity.g, linearIntensity.b));
            if (!(max > 0f)) return new Color(0f, 0f, 0f, 1f);
            return new Color(
                Mathf.LinearToGammaSpace(linearIntensity.r / max),
                Mathf.LinearToGammaSpace(linearIntensity.g / max),
                Mathf.LinearToGammaSpace(linearIntensity.b / max),
                1f);
        }

        public static bool TryColor(Color color, out Color result)
        {
            result = Color.white;
            if (!IsFinite(color.r) || !IsFinite(color.g) || !IsFinite(color.b)) return false;
            result = new Color(Mathf.Max(color.r, 0f), Mathf.Max(color.g, 0f), Mathf.Max(color.b, 0f), 1f);
            return true;
        }

        // The share of the way to the target one step of dt covers under exponential smoothing with time constant
        // smoothingTime: 1 - exp(-dt / smoothingTime). Frame-rate independent (two steps of dt / 2 cover what one of
        // dt does). dt <= 0 or NaN: 0 (nothing moves); smoothingTime <= 0 or NaN: 1 (snap).
        public static float SmoothingFactor(float dt, float smoothingTime)
        {
            if (!(dt > 0f)) return 0f;
            if (!(smoothingTime > 0f) || float.IsPositiveInfinity(dt)) return 1f;
            return 1f - Mathf.Exp(-dt / smoothingTime);
        }

        // One smoothing step from `current` towards `target` by t (SmoothingFactor). A field the target has and the
        // current estimate not yet (the first estimate of it) is taken at once: there is nothing to smooth from.
        public static LightEstimate Step(LightEstimate current, LightEstimate target, float t)
        {
            t = Mathf.Clamp01(IsFinite(t) ? t : 0f);
            var next = current;
            next.fields = current.fields | target.fields;
            next.intensity = Blend(current, target, LightEstimateFields.Intensity, current.intensity, target.intensity, t);
            if (target.Has(LightEstimateFields.Color))
                next.color = current.Has(LightEstimateFields.Color) ? Color.Lerp(current.color, target.color, t) : target.color;
            next.colorTemperature = Blend(current, target, LightEstimateFields.ColorTemperature, current.colorTemperature, target.colorTemperature, t);
            if (target.Has(LightEstimateFields.Direction))
                next.rotation = current.Has(LightEstimateFields.Direction) ? Quaternion.Slerp(current.rotation, target.rotation, t) : target.rotation;
            if (target.Has(LightEstimateFields.AmbientProbe))
                next.ambientProbe = current.Has(LightEstimateFields.AmbientProbe) ? current.ambientProbe * (1f - t) + target.ambientProbe * t : target.ambientProbe;
            return next;
        }

        static float Blend(LightEstimate current, LightEstimate target, LightEstimateFields field, float from, float to, float t)
        {
            if (!target.Has(field)) return from;
            return current.Has(field) ? Mathf.Lerp(from, to, t) : to;
        }

        // The fields the component's toggles let through (the colour temperature goes with the colour).
        public static LightEstimateFields Enabled(bool direction, bool intensity, bool color, bool ambientProbe)
        {
            var f = LightEstimateFields.None;
            if (direction) f |= LightEstimateFields.Direction;
            if (intensity) f |= LightEstimateFields.Intensity;
            if (color) f |= LightEstimateFields.Color | LightEstimateFields.ColorTemperature;
            if (ambientProbe) f |= LightEstimateFields.AmbientProbe;
            return f;
        }

        // The light's settings under an estimate: each estimated field replaces the original's, the others stay the
        // original's. With no field estimated this is the original, which is what disabling puts back.
        public static LightSettings Apply(LightSettings original, LightEstimate estimate)
        {
            var s = original;
            if (estimate.Has(LightEstimateFields.Direction)) s.rotation = estimate.rotation;
            if (estimate.Has(LightEstimateFields.Color)) s.color = estimate.color;
            if (estimate.Has(LightEstimateFields.Intensity)) s.intensity = estimate.intensity;
            if (estimate.Has(LightEstimateFields.ColorTemperature))
            {
                s.useColorTemperature = true;
                s.colorTemperature = estimate.colorTemperature;
            }
            return s;
        }

        // ARCore's Environmental HDR mode (main light direction and intensity, ambient spherical harmonics): the
        // estimate the sample and the setup checker's fix request, since it places the glint where the real light is.
        public const LightEstimation EnvironmentalHdr = LightEstimation.MainLightDirection | LightEstimation.MainLightIntensity
            | LightEstimation.AmbientSphericalHarmonics;

        static bool IsFinite(float v) => !float.IsNaN(v) && !float.IsInfinity(v);

        static bool IsFinite(SphericalHarmonicsL2 sh)
        {
            for (int rgb = 0; rgb < 3; rgb++)
                for (int c = 0; c < 9; c++)
                    if (!IsFinite(sh[rgb, c])) return false;
            return true;
        }
    }
}
