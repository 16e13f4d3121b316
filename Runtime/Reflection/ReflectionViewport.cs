using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // Renders only the water's part of the reflection, into a texture of that size, not Camera.rect (which URP blits
    // through an intermediate texture: URP 17.0.4 UniversalRenderer.RequiresIntermediateColorTexture).
    internal static class ReflectionViewport
    {
        // What to render: the viewport rectangle of the full texture ([0,1], y up: exactly the water's bounds) into a
        // texture of size texels.
        public readonly struct Part
        {
            public readonly Rect viewport;
            public readonly Vector2Int size;

            public Part(Rect viewport, Vector2Int size)
            {
                this.viewport = viewport;
                this.size = size;
            }
        }

        // Sizes snap down to StepsPerOctave steps between each power of two (a step relative to the size, so a small
        // part loses as little as a large one), so a texture is created again only when the bounds cross a step.
        public const int StepsPerOctave = 32;

        // The most the texel density may fall below the configured one, per axis: under a step from the snapping,
        // plus a step kept from before (hysteresis); besides, up to two texels where a step is one texel (rounding
        // down to whole texels, and one kept).
        public const float MaximumDensityLoss = 2f / StepsPerOctave;

        static readonly Rect s_WholeViewport = new Rect(0f, 0f, 1f, 1f);

        // For the water's bounds (viewport units, ScreenBounds.TryCompute) in a full texture of fullSize: the bounds
        // themselves (clamped to the view), in a texture of at most their texels at the full texture's density, at
        // most MaximumDensityLoss below it. current: the size rendered last for this camera (zero: none), kept while
        // it still fits and is at most a step below the snapped size, so a step back and forth creates nothing. Bounds
        // that are not finite or empty: the whole texture.
        public static Part Choose(Rect bounds, Vector2Int fullSize, Vector2Int current)
        {
            int width = Math.Max(fullSize.x, 1), height = Math.Max(fullSize.y, 1);
            float xMin = Mathf.Clamp01(bounds.xMin), xMax = Mathf.Clamp01(bounds.xMax);
            float yMin = Mathf.Clamp01(bounds.yMin), yMax = Mathf.Clamp01(bounds.yMax);
            if (!Finite.Is(bounds.xMin) || !Finite.Is(bounds.xMax) || !Finite.Is(bounds.yMin) || !Finite.Is(bounds.yMax)
                || !(xMax > xMin) || !(yMax > yMin))
                return new Part(s_WholeViewport, new Vector2Int(width, height));
            return new Part(Rect.MinMaxRect(xMin, yMin, xMax, yMax),
                new Vector2Int(Size((xMax - xMin) * (double)width, width, current.x), Size((yMax - yMin) * (double)height, height, current.y)));
        }

        // The texels for an axis that needs `needed` (fractional) at the full density, of a full texture of `full`.
        static int Size(double needed, int full, int current)
        {
            int fits = Math.Max(1, (int)Math.Floor(needed));
            // The whole axis is the full texture's size, which needs no step.
            if (fits >= full) return full;
            int step = Step(fits);
            int snapped = fits / step * step;
            return current >= 1 && current <= fits && current >= snapped - step ? current : snapped;
        }

        // 1 up to 2 StepsPerOctave texels, then the power of two that leaves StepsPerOctave..2 StepsPerOctave - 1 steps.
        static int Step(int size)
        {
            int step = 1;
            while (size >= 2 * StepsPerOctave * step) step *= 2;
            return step;
        }

        // Crops x and y only: depth, and the oblique near plane with it, stay the projection's.
        public static Matrix4x4 Crop(Matrix4x4 projection, Rect viewport)
        {
            UVTransform(viewport, out float sx, out float sy, out float ox, out float oy);
            // The UV remap u' = u sx + ox in NDC (n = 2 u - 1): n' = sx n + (sx - 1 + 2 ox), times w in clip space.
            var crop = Matrix4x4.identity;
            crop.m00 = sx;
            crop.m03 = sx - 1f + 2f * ox;
            crop.m11 = sy;
            crop.m13 = sy - 1f + 2f * oy;
            return crop * projection;
        }

        // _ReflectionUVTransform: uv' = uv * xy + zw, the viewport onto [0,1].
        public static Vector4 UVTransform(Rect viewport)
        {
            UVTransform(viewport, out float sx, out float sy, out float ox, out float oy);
            return new Vector4(sx, sy, ox, oy);
        }

        // The shader's ARWaterReflectionTextureUV.
        public static Vector2 TextureUV(Vector2 screenUV, Vector4 transform)
            => new Vector2(screenUV.x * transform.x + transform.z, screenUV.y * transform.y + transform.w);

        // The identity remap: the whole texture.
        public static readonly Vector4 Whole = new Vector4(1f, 1f, 0f, 0f);

        static void UVTransform(Rect viewport, out float sx, out float sy, out float ox, out float oy)
        {
            // Choose never gives an empty viewport; one here is the whole texture rather than an infinite scale.
            bool valid = Finite.Is(viewport.x) && Finite.Is(viewport.y) && viewport.width > 0f && viewport.height > 0f
                && Finite.Is(viewport.width) && Finite.Is(viewport.height);
            if (!valid) viewport = s_WholeViewport;
            sx = 1f / viewport.width;
            sy = 1f / viewport.height;
            ox = -viewport.x / viewport.width;
            oy = -viewport.y / viewport.height;
        }
    }
}
