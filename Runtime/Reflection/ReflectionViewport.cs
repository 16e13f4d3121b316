using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // Renders only the water's part of the reflection, into a texture of that size, not Camera.rect (which URP blits
    // through
    // an intermediate texture: URP 17.0.4 UniversalRenderer.RequiresIntermediateColorTexture).
    internal static class ReflectionViewport
    {
        // Snapped so the texture is created again only when the bounds cross a step.
        public const int GridCells = 16;

        // One texel more on each side: the water's bilinear lookup at its bounds reads the texel beyond.
        public const int Padding = 1;

        // The full texture's texels to render (y up) for the water's bounds; kept while they fit, so a step back and
        // forth creates nothing.
        public static RectInt Choose(Rect bounds, Vector2Int fullSize, Vector2Int current)
        {
            int width = Math.Max(fullSize.x, 1), height = Math.Max(fullSize.y, 1);
            Axis(bounds.xMin, bounds.xMax, width, current.x, out int x, out int w);
            Axis(bounds.yMin, bounds.yMax, height, current.y, out int y, out int h);
            return new RectInt(x, y, w, h);
        }

        static void Axis(float min, float max, int full, int current, out int start, out int size)
        {
            if (!Finite.Is(min) || !Finite.Is(max) || !(max > min))
            {
                start = 0;
                size = full;
                return;
            }
            int lo = Math.Max(0, (int)Math.Floor(Mathf.Clamp01(min) * (double)full) - Padding);
            int hi = Math.Min(full, (int)Math.Ceiling(Mathf.Clamp01(max) * (double)full) + Padding);
            int needed = Math.Max(1, hi - lo);
            int step = (full + GridCells - 1) / GridCells;
            int snapped = Math.Min(full, (needed + step - 1) / step * step);
            size = current >= needed && current <= Math.Min(full, snapped + step) ? current : snapped;
            // Past the far edge the rectangle moves back: it still covers lo..hi, since size >= needed.
            start = Math.Min(lo, full - size);
        }

        // Crops x and y only: depth, and the oblique near plane with it, stay the projection's.
        public static Matrix4x4 Crop(Matrix4x4 projection, RectInt pixels, Vector2Int fullSize)
        {
            UVTransform(pixels, fullSize, out float sx, out float sy, out float ox, out float oy);
            // The UV remap u' = u sx + ox in NDC (n = 2 u - 1): n' = sx n + (sx - 1 + 2 ox), times w in clip space.
            var crop = Matrix4x4.identity;
            crop.m00 = sx;
            crop.m03 = sx - 1f + 2f * ox;
            crop.m11 = sy;
            crop.m13 = sy - 1f + 2f * oy;
            return crop * projection;
        }

        // _ReflectionUVTransform: uv' = uv * xy + zw.
        public static Vector4 UVTransform(RectInt pixels, Vector2Int fullSize)
        {
            UVTransform(pixels, fullSize, out float sx, out float sy, out float ox, out float oy);
            return new Vector4(sx, sy, ox, oy);
        }

        // The shader's ARWaterReflectionTextureUV.
        public static Vector2 TextureUV(Vector2 screenUV, Vector4 transform)
            => new Vector2(screenUV.x * transform.x + transform.z, screenUV.y * transform.y + transform.w);

        // The identity remap: the whole texture.
        public static readonly Vector4 Whole = new Vector4(1f, 1f, 0f, 0f);

        static void UVTransform(RectInt pixels, Vector2Int fullSize, out float sx, out float sy, out float ox, out float oy)
        {
            int w = Math.Max(pixels.width, 1), h = Math.Max(pixels.height, 1);
            sx = (float)Math.Max(fullSize.x, 1) / w;
            sy = (float)Math.Max(fullSize.y, 1) / h;
            ox = -(float)pixels.x / w;
            oy = -(float)pixels.y / h;
        }
    }
}
