using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // Size of the planar-reflection render texture: a fraction of the camera's pixel size per axis.
    internal static class ReflectionTextureSize
    {
        // Half the width and half the height: the paper's "quarter of the resolution".
        public const float DefaultScale = 0.5F;

        // round(size * scale) per axis in [1, camera size]; a bad scale counts as DefaultScale, an unknown camera size
        // as 1.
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
