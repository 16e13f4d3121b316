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

        // The .meta's platformSettings entries: buildTarget -> (overridden, maxTextureSize, textureFormat).
        readonly System.Collections.Generic.Dictionary<string, (bool overridden, int maxTextureSize, TextureImporterFormat format)> m_Platforms =
            new System.Collections.Generic.Dictionary<string, (bool, int, TextureImporterFormat)>(System.StringComparer.Ordinal);

        // Scripting Reference: "True if the platform override was found, false if no override was found", the values
        // of the platform's entry in the out parameters; without an override, the default platform's size and
        // Automatic (what Unity then picks for the platform is native code).
        public bool GetPlatformTextureSettings(string platform, out int maxTextureSize, out TextureImporterFormat textureFormat)
        {
            if (platform != null && m_Platforms.TryGetValue(platform, out var entry) && entry.overridden)
            {
                maxTextureSize = entry.maxTextureSize;
                textureFormat = entry.format;
                return true;
            }
            maxTextureSize = m_Platforms.TryGetValue("DefaultTexturePlatform", out var fallback) ? fallback.maxTextureSize : 2048;
            textureFormat = TextureImporterFormat.Automatic;
            return false;
        }

        internal static TextureImporter FromMeta(string meta)
        {
            var importer = new TextureImporter();
            foreach (Match entry in Regex.Matches(meta, @"^  - serializedVersion: \d+\n    buildTarget: (?<target>\S+)\s*$(?<body>(?:\n    .*)*)", RegexOptions.Multiline))
            {
                string body = entry.Groups["body"].Value;
                int Field(string key, int missing)
                {
                    Match m = Regex.Match(body, @"^    " + key + @":\s*(-?\d+)\s*$", RegexOptions.Multiline);
                    return m.Success ? int.Parse(m.Groups[1].Value, System.Globalization.CultureInfo.InvariantCulture) : missing;
                }
                importer.m_Platforms[entry.Groups["target"].Value] = (Field("overridden", 0) == 1, Field("maxTextureSize", 2048), (TextureImporterFormat)Field("textureFormat", -1));
            }
            Match type = Regex.Match(meta, @"^  textureType:\s*(-?\d+)\s*$", RegexOptions.Multiline);
            if (type.Success) importer.m_TextureType = (TextureImporterType)int.Parse(type.Groups[1].Value, System.Globalization.CultureInfo.InvariantCulture);
            Match srgb = Regex.Match(meta, @"^    sRGBTexture:\s*(\d)\s*$", RegexOptions.Multiline);
            if (srgb.Success) importer.m_SRGBTexture = srgb.Groups[1].Value == "1";
            return importer;
        }
    }
}
