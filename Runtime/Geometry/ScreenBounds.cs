using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // The part of a camera's view a convex quad covers (the water, for a reflection rendered only where it is seen).
    internal static class ScreenBounds
    {
        // The quad's viewport rectangle (as Camera.rect), clipped to the view volume first so it stays finite, grown by
        // margin.
        public static bool TryCompute(Matrix4x4 viewProjection, Vector3 c0, Vector3 c1, Vector3 c2, Vector3 c3, float margin, out Rect viewport)
        {
            viewport = Rect.zero;
            if (!Finite.Is(viewProjection)) return false;
            // A quad clipped by 6 planes keeps at most 10 vertices.
            Span<Vector4> a = stackalloc Vector4[12];
            Span<Vector4> b = stackalloc Vector4[12];
            a[0] = viewProjection * new Vector4(c0.x, c0.y, c0.z, 1f);
            a[1] = viewProjection * new Vector4(c1.x, c1.y, c1.z, 1f);
            a[2] = viewProjection * new Vector4(c2.x, c2.y, c2.z, 1f);
            a[3] = viewProjection * new Vector4(c3.x, c3.y, c3.z, 1f);
            int n = 4;
            for (int i = 0; i < n; i++)
                if (!Finite.Is(a[i])) return false;
            for (int plane = 0; plane < 6 && n > 0; plane++)
            {
                n = ClipPolygon(a, n, b, plane);
                Span<Vector4> t = a;
                a = b;
                b = t;
            }
            if (n == 0) return false;

            float xMin = float.MaxValue, yMin = float.MaxValue, xMax = float.MinValue, yMax = float.MinValue;
            for (int i = 0; i < n; i++)
            {
                // Inside the near plane w > 0, so the divide keeps the side of the screen.
                float w = Math.Max(a[i].w, 1e-12f);
                float x = 0.5f * (a[i].x / w + 1f), y = 0.5f * (a[i].y / w + 1f);
                xMin = Math.Min(xMin, x); xMax = Math.Max(xMax, x);
                yMin = Math.Min(yMin, y); yMax = Math.Max(yMax, y);
            }
            float m = float.IsNaN(margin) ? 0f : Math.Max(0f, margin);
            xMin = Mathf.Clamp01(xMin - m); yMin = Mathf.Clamp01(yMin - m);
            xMax = Mathf.Clamp01(xMax + m); yMax = Mathf.Clamp01(yMax + m);
            if (!(xMax > xMin) || !(yMax > yMin)) return false;
            viewport = Rect.MinMaxRect(xMin, yMin, xMax, yMax);
            return true;
        }

        // The viewport rectangle in the pixels of a width x height target, rounded outwards to whole pixels.
        public static Rect ToPixels(Rect viewport, int width, int height)
        {
            float xMin = Mathf.Floor(Mathf.Clamp01(viewport.xMin) * width), yMin = Mathf.Floor(Mathf.Clamp01(viewport.yMin) * height);
            float xMax = Mathf.Ceil(Mathf.Clamp01(viewport.xMax) * width), yMax = Mathf.Ceil(Mathf.Clamp01(viewport.yMax) * height);
            return Rect.MinMaxRect(xMin, yMin, Math.Max(xMin, xMax), Math.Max(yMin, yMax));
        }

        // Signed distance to a clip plane of OpenGL clip space: x >= -w, x <= w, y >= -w, y <= w, z >= -w, z <= w.
        static float Distance(Vector4 p, int plane)
        {
            switch (plane)
            {
                case 0: return p.w + p.x;
                case 1: return p.w - p.x;
                case 2: return p.w + p.y;
                case 3: return p.w - p.y;
                case 4: return p.w + p.z;
                default: return p.w - p.z;
            }
        }

        // Sutherland-Hodgman: the polygon src[0..n) clipped to one plane, into dst; returns the new vertex count.
        static int ClipPolygon(Span<Vector4> src, int n, Span<Vector4> dst, int plane)
        {
            int count = 0;
            for (int i = 0; i < n; i++)
            {
                Vector4 p = src[i], q = src[(i + 1) % n];
                float dp = Distance(p, plane), dq = Distance(q, plane);
                if (dp >= 0f && count < dst.Length) dst[count++] = p;
                if ((dp >= 0f) != (dq >= 0f) && count < dst.Length)
                {
                    float t = dp / (dp - dq);
                    dst[count++] = p + (q - p) * t;
                }
            }
            return count;
        }
    }
}
