using UnityEngine.Experimental.Rendering;

namespace SailingPlus.ARWater
{
    internal static class ReflectionTextureRules
    {
        // R11G11B10 float: HDR at 32 bits per pixel. Else 8-bit RGBA, sRGB-encoded in a linear project so
        // that the reflection does not band (what RenderTextureFormat.ARGB32 with Default read/write gives).
        public static GraphicsFormat ChooseFormat(bool allowHdr, bool r11g11b10Renderable, bool linearColorSpace)
        {
            if (allowHdr && r11g11b10Renderable) return GraphicsFormat.B10G11R11_UFloatPack32;
            return linearColorSpace ? GraphicsFormat.R8G8B8A8_SRGB : GraphicsFormat.R8G8B8A8_UNorm;
        }

        // The texture scale the tier allows: the user's scale, capped, and never more than full size.
        public static float EffectiveScale(float requested, float tierMaximum)
        {
            if (!Finite.Is(requested) || requested <= 0f) return 0f;
            float cap = Finite.Is(tierMaximum) ? tierMaximum : 1f;
            if (cap > 1f) cap = 1f;
            return requested < cap ? requested : cap;
        }

        // Slot of a per-camera texture: the camera's own, else a free one, else the least recently used.
        // ids hold camera instance ids (0 = free slot); lastUsed the frame each slot was last used.
        public static int ChooseSlot(int[] ids, int[] lastUsed, int cameraId)
        {
            int free = -1, oldest = 0;
            for (int i = 0; i < ids.Length; i++)
            {
                if (ids[i] == cameraId && cameraId != 0) return i;
                if (ids[i] == 0 && free < 0) free = i;
                if (lastUsed[i] < lastUsed[oldest]) oldest = i;
            }
            return free >= 0 ? free : oldest;
        }
    }
}
