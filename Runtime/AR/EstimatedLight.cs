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

    // AR Foundation's light estimate -> the scene's light and ambient probe, pure; what each AR Foundation 6.0 value
    // means
    // and why (gamma-space Light.color, URP 17.0.4 lightsUseLinearIntensity): Tools~/DESIGN.md ("EstimatedLight").
    internal static class EstimatedLight
    {
        // Linear reflectance of photographic middle grey.
        public const float MiddleGrey = 0.18f;
        public const float MaximumIntensity = 8f;
        // Light.colorTemperature's range in the inspector.
        public const float MinimumColorTemperature = 1000f;
        public const float MaximumColorTemperature = 20000f;

        // Fields absent this frame keep their last value, so a skipped estimate never makes the light jump back.
        public static LightEstimateFields Merge(ref LightEstimate target, ARLightEstimationData data, float intensityMultiplier)
        {
            var provided = LightEstimateFields.None;

            float? main = data.averageMainLightBrightness;
            float? ambient = data.averageBrightness;
            if (main.HasValue && Finite.Is(main.Value))
            {
                target.intensity = IntensityFromMainLight(main.Value, intensityMultiplier);
                provided |= LightEstimateFields.Intensity;
            }
            else if (ambient.HasValue && Finite.Is(ambient.Value))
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
            if (kelvin.HasValue && Finite.Is(kelvin.Value))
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

        static float ClampIntensity(float intensity) => Finite.Is(intensity) ? Mathf.Clamp(intensity, 0f, MaximumIntensity) : 0f;

        // Forward = the direction, up as near world up as it can be; false for a zero or non-finite direction.
        public static bool TryRotation(Vector3 direction, out Quaternion rotation)
        {
            rotation = Quaternion.identity;
            if (!Finite.Is(direction)) return false;
            float length = direction.magnitude;
            if (!(length > 1e-6f) || !Finite.Is(length)) return false;
            Vector3 forward = direction / length;
            Vector3 up = Mathf.Abs(forward.y) > 0.999f ? Vector3.forward : Vector3.up;
            rotation = Quaternion.LookRotation(forward, up);
            return true;
        }

        // Colour components clamped to >= 0, alpha 1; false when one is not finite.
        // The hue of a linear per-channel intensity, gamma-encoded: Light.color is gamma-space in Linear and Gamma
        // projects.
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
            if (!Finite.Is(color.r) || !Finite.Is(color.g) || !Finite.Is(color.b)) return false;
            result = new Color(Mathf.Max(color.r, 0f), Mathf.Max(color.g, 0f), Mathf.Max(color.b, 0f), 1f);
            return true;
        }

        // 1 - exp(-dt / smoothingTime): frame-rate independent; dt <= 0: 0, smoothingTime <= 0: 1 (snap).
        public static float SmoothingFactor(float dt, float smoothingTime)
        {
            if (!(dt > 0f)) return 0f;
            if (!(smoothingTime > 0f) || float.IsPositiveInfinity(dt)) return 1f;
            return 1f - Mathf.Exp(-dt / smoothingTime);
        }

        // A field estimated for the first time is taken at once: there is nothing to smooth from.
        public static LightEstimate Step(LightEstimate current, LightEstimate target, float t)
        {
            t = Mathf.Clamp01(Finite.Is(t) ? t : 0f);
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

        // With no field estimated this is the original, which is what disabling puts back.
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

        // ARCore's Environmental HDR (what the sample and the setup fix request): it puts the glint where the real
        // light is.
        public const LightEstimation EnvironmentalHdr = LightEstimation.MainLightDirection | LightEstimation.MainLightIntensity
            | LightEstimation.AmbientSphericalHarmonics;

        static bool IsFinite(SphericalHarmonicsL2 sh)
        {
            for (int rgb = 0; rgb < 3; rgb++)
                for (int c = 0; c < 9; c++)
                    if (!Finite.Is(sh[rgb, c])) return false;
            return true;
        }
    }
}
