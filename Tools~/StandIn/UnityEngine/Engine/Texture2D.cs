using UnityEngine.Experimental.Rendering;

namespace UnityEngine
{
    // Pixels in linear RGBA floats, row 0 at the bottom (Unity's texture v = 0); the asset loader fills them
    // from a PNG, and the preview's renderer uploads them.
    public sealed class Texture2D : Texture
    {
        internal Color[] m_Pixels;
        internal bool m_Linear;
        internal string m_AssetPath;
        // A texture made by script is readable; an imported one only with the importer's Read/Write.
        internal bool m_Readable = true;

        public override bool isReadable => m_Readable;

        static Texture2D s_Black, s_White, s_Gray, s_Normal;

        public Texture2D(int width, int height)
        {
            m_Width = width;
            m_Height = height;
            m_Format = QualitySettings.activeColorSpace == ColorSpace.Linear ? GraphicsFormat.R8G8B8A8_SRGB : GraphicsFormat.R8G8B8A8_UNorm;
            m_Pixels = new Color[width * height];
        }

        internal static Texture2D Solid(string name, Color color, bool linear)
        {
            var t = new Texture2D(4, 4) { name = name, hideFlags = HideFlags.HideAndDontSave, m_Linear = linear };
            for (int i = 0; i < t.m_Pixels.Length; i++) t.m_Pixels[i] = color;
            return t;
        }

        // Unity's built-in 4x4 textures: one instance each for the session.
        public static Texture2D blackTexture => Alive(ref s_Black, "Black", new Color(0f, 0f, 0f, 0f), false);
        public static Texture2D whiteTexture => Alive(ref s_White, "White", Color.white, false);
        public static Texture2D grayTexture => Alive(ref s_Gray, "Gray", new Color(0.5f, 0.5f, 0.5f, 0.5f), false);
        public static Texture2D normalTexture => Alive(ref s_Normal, "Normal", new Color(0.5f, 0.5f, 1f, 0.5f), true);

        static Texture2D Alive(ref Texture2D slot, string name, Color color, bool linear)
        {
            if (slot == null) slot = Solid(name, color, linear);
            return slot;
        }

        public void SetPixel(int x, int y, Color color) => m_Pixels[y * m_Width + x] = color;

        public Color GetPixel(int x, int y) => m_Pixels[Mathf.Clamp(y, 0, m_Height - 1) * m_Width + Mathf.Clamp(x, 0, m_Width - 1)];

        // Bilinear between texel centres at (i + 0.5) / width, wrapped by wrapMode (Repeat or Clamp), as the Scripting
        // Reference describes GetPixelBilinear; a texture without Read/Write throws, as Unity does.
        public Color GetPixelBilinear(float u, float v)
        {
            if (!m_Readable)
                throw new UnityException("Texture '" + name + "' is not readable, the texture memory can not be accessed from scripts. You can make the texture readable in the Texture Import Settings.");
            float x = u * m_Width - 0.5f, y = v * m_Height - 0.5f;
            int x0 = Mathf.FloorToInt(x), y0 = Mathf.FloorToInt(y);
            float fx = x - x0, fy = y - y0;
            Color a = Texel(x0, y0), b = Texel(x0 + 1, y0), c = Texel(x0, y0 + 1), d = Texel(x0 + 1, y0 + 1);
            return Color.Lerp(Color.Lerp(a, b, fx), Color.Lerp(c, d, fx), fy);
        }

        Color Texel(int x, int y)
        {
            if (wrapMode == TextureWrapMode.Repeat)
            {
                x = ((x % m_Width) + m_Width) % m_Width;
                y = ((y % m_Height) + m_Height) % m_Height;
            }
            return GetPixel(x, y);
        }

        public void Apply() { }
    }
}
