using UnityEngine.Experimental.Rendering;

namespace UnityEngine
{
    public enum FilterMode { Point = 0, Bilinear = 1, Trilinear = 2 }

    public enum TextureWrapMode { Repeat = 0, Clamp = 1, Mirror = 2, MirrorOnce = 3 }

    public class Texture : Object
    {
        internal int m_Width, m_Height;
        internal GraphicsFormat m_Format;

        protected Texture() { }

        public virtual int width { get => m_Width; set => throw new System.NotSupportedException("Setting the width of this texture type is not supported."); }
        public virtual int height { get => m_Height; set => throw new System.NotSupportedException("Setting the height of this texture type is not supported."); }
        public virtual GraphicsFormat graphicsFormat => m_Format;

        // Unity's defaults for a new texture: bilinear, repeat (Scripting Reference, Texture.filterMode, wrapMode); the
        // package sets the modes of every texture it creates, so no other default is relied on.
        public FilterMode filterMode { get; set; } = FilterMode.Bilinear;
        public TextureWrapMode wrapMode { get; set; } = TextureWrapMode.Repeat;

        // Render textures and the built-in textures: no CPU copy to read.
        public virtual bool isReadable => false;
    }
}
