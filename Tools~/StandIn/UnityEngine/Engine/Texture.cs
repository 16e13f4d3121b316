using UnityEngine.Experimental.Rendering;

namespace UnityEngine
{
    public class Texture : Object
    {
        internal int m_Width, m_Height;
        internal GraphicsFormat m_Format;

        protected Texture() { }

        public virtual int width { get => m_Width; set => throw new System.NotSupportedException("Setting the width of this texture type is not supported."); }
        public virtual int height { get => m_Height; set => throw new System.NotSupportedException("Setting the height of this texture type is not supported."); }
        public virtual GraphicsFormat graphicsFormat => m_Format;

        // Stored for the renderer to read. Repeat is a new Texture2D's (Scripting Reference, Texture.wrapMode); the
        // package sets the mode of every texture it creates, so no other default is relied on.
        public TextureWrapMode wrapMode { get; set; } = TextureWrapMode.Repeat;

        // Render textures and the built-in textures: no CPU copy to read.
        public virtual bool isReadable => false;
    }
}
