using UnityEngine.Experimental.Rendering;

namespace SailingPlus.ARWater
{
    // The simulation's render-texture format: RGBA half floats (GLES 3.0 renders to them with
    // EXT_color_buffer_half_float, which Adreno, Mali and PowerVR GPUs have), else RGBA floats, else none.
    internal static class RippleTextureRules
    {
        public const GraphicsFormat Preferred = GraphicsFormat.R16G16B16A16_SFloat;
        public const GraphicsFormat Fallback = GraphicsFormat.R32G32B32A32_SFloat;

        public static GraphicsFormat Choose(bool halfRenders, bool floatRenders)
            => halfRenders ? Preferred : floatRenders ? Fallback : GraphicsFormat.None;

        public const string Unsupported = "This device renders to neither RGBA half-float nor RGBA float textures (GLES 3.0 needs EXT_color_buffer_half_float): ripples are off.";
    }
}
