using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // The part of the reflection a water samples, rendered alone: its screen bounds (ScreenBounds) cut out of the
    // full reflection texture, in a texture of just that size, with a projection cropped to it, so each texel lies
    // where it would in the full texture and the water finds it with one remap of its screen UV. A smaller target
    // rather than Camera.rect: URP renders an offscreen camera with a partial viewport into an intermediate texture
    // and blits it (UniversalRenderer.RequiresIntermediateColorTexture, URP 17.0.4), a second pass for the same pixels.
    internal static class ReflectionViewport
    {
        // The texture's size snaps up to 1/GridCells of the full texture per axis, so it changes (and the texture is
        // created again) only when the bounds cross a step, not with every small move of the phone.
        public const int GridCells = 16;

        // One texel more on each side: the water's bilinear lookup at its bounds reads the texel beyond.
        public const int Padding = 1;

        // The rectangle of the full fullSize texture to render, in its texels (y up, as Camera.pixelRect), for the
        // water's bounds (viewport units, from ScreenBounds.TryCompute). current: the size of the texture rendered
        // last for this camera (zero for none); it is kept while the bounds fit in it and it is at most one step
        // larger than they need, so a texture is not created again for a step back and forth.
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

        // The projection that maps `pixels` of the fullSize texture onto the whole clip space (x and y only: depth,
        // and with it the oblique near plane, are those of `projection`): rendered into a texture of pixels' size, each
        // texel shows what the full projection shows there.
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

        // The remap from the water's screen UV (of the full texture) to the UV of the texture holding `pixels`:
        // uv' = uv * scale + offset, as _ReflectionUVTransform (xy: scale, zw: offset) gives it to the shader.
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
