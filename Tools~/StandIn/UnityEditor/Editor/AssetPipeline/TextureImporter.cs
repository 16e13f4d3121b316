using System.Text.RegularExpressions;

namespace UnityEditor
{
    // A texture's import settings as its .meta holds them (TextureImporter serializedVersion 13, Unity 2022.2 to 6000:
    // "  textureType: N" and "    sRGBTexture: 0/1" under mipmaps:). A setting the .meta leaves out is Unity's default
    // for a new texture: Default, sRGB on. The setters change this importer only; Unity writes them to the .meta on
    // SaveAndReimport, which the stand-in does not have.
    public sealed class TextureImporter : AssetImporter
    {
        TextureImporterType m_TextureType = TextureImporterType.Default;
        bool m_SRGBTexture = true;

        public TextureImporterType textureType
        {
            get => m_TextureType;
            set => m_TextureType = value;
        }

        public bool sRGBTexture
        {
            get => m_SRGBTexture;
            set => m_SRGBTexture = value;
        }

        internal static TextureImporter FromMeta(string meta)
        {
            var importer = new TextureImporter();
            Match type = Regex.Match(meta, @"^  textureType:\s*(-?\d+)\s*$", RegexOptions.Multiline);
            if (type.Success) importer.m_TextureType = (TextureImporterType)int.Parse(type.Groups[1].Value, System.Globalization.CultureInfo.InvariantCulture);
            Match srgb = Regex.Match(meta, @"^    sRGBTexture:\s*(\d)\s*$", RegexOptions.Multiline);
            if (srgb.Success) importer.m_SRGBTexture = srgb.Groups[1].Value == "1";
            return importer;
        }
    }
}
