using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // Size of the planar-reflection render texture: a fraction of the camera's pixel size per axis.
    internal static class ReflectionTextureSize
    {
        // Half the width and half the height: the paper's "quarter of the resolution".
        public const float DefaultScale = 0.5F;

        // Each axis: round(size * scale) (halves up), clamped to [1, camera size], so never 0 and never above
        // the camera. scale above 1 counts as 1; NaN, infinite, zero or negative scale as DefaultScale;
        // a camera size <= 0 (not yet known) as 1, giving (1, 1) at worst.
        public static Vector2Int Compute(int cameraPixelWidth, int cameraPixelHeight, float scale)
        {
            float s = Finite.Is(scale) && scale > 0F ? Mathf.Min(scale, 1F) : DefaultScale;
            return new Vector2Int(Axis(cameraPixelWidth, s), Axis(cameraPixelHeight, s));
        }

        static int Axis(int cameraPixels, float scale)
        {
            int size = Math.Max(cameraPixels, 1);
            // In double: size * scale + 0.5 is exact enough that a half lands on the upper integer.
            int scaled = (int)Math.Floor(size * (double)scale + 0.5);
            return Mathf.Clamp(scaled, 1, size);
        }
    }
}
