using System;
using UnityEngine;

namespace SailingPlus.ARWater.Samples.ARWaterDemo
{
    // Pure math behind the AR sample's touch gestures (pinch to resize, tap to place on a horizontal plane).
    // It lives in the package so that it is tested headless; the sample's components only read touches and call it.
    internal static class GestureMath
    {
        // Current finger distance over the distance when the pinch began. Returns 1 (no change) when the start
        // distance is under minimumDistance pixels (two touches that close give a jumpy ratio) or any input is
        // not finite.
        public static float PinchScaleFactor(Vector2 startA, Vector2 startB, Vector2 currentA, Vector2 currentB, float minimumDistance)
        {
            float start = Vector2.Distance(startA, startB);
            float current = Vector2.Distance(currentA, currentB);
            if (!IsFinite(start) || !IsFinite(current) || !(start > 0f) || !(start >= minimumDistance)) return 1f;
            return current / start;
        }

        // scale clamped to [minScale, maxScale]; reversed limits are swapped. A NaN scale becomes 1 before
        // clamping, and a NaN limit is ignored, so the result is never NaN.
        public static float ClampScale(float scale, float minScale, float maxScale)
        {
            if (float.IsNaN(scale)) scale = 1f;
            if (float.IsNaN(minScale)) minScale = float.NegativeInfinity;
            if (float.IsNaN(maxScale)) maxScale = float.PositiveInfinity;
            float lo = Math.Min(minScale, maxScale), hi = Math.Max(minScale, maxScale);
            return scale < lo ? lo : scale > hi ? hi : scale;
        }

        // The scale after a pinch that started at startScale and has reached the given factor, clamped.
        public static float ResizedScale(float startScale, float factor, float minScale, float maxScale)
            => ClampScale(startScale * factor, minScale, maxScale);

        // Whether a surface with this up vector counts as horizontal: within maxTiltDegrees of worldUp
        // (ARCore reports horizontal planes with an up close to the session's up). False for zero vectors.
        public static bool IsHorizontalSurface(Vector3 surfaceUp, Vector3 worldUp, float maxTiltDegrees)
        {
            float lengths = surfaceUp.magnitude * worldUp.magnitude;
            if (!(lengths > 0f) || !IsFinite(lengths)) return false;
            float cos = Vector3.Dot(surfaceUp, worldUp) / lengths;
            return cos >= (float)Math.Cos(Math.Min(Math.Max(maxTiltDegrees, 0f), 180f) * (Math.PI / 180.0));
        }

        static bool IsFinite(float value) => !float.IsNaN(value) && !float.IsInfinity(value);
    }
}
