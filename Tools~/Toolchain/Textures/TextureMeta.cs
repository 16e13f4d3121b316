using System;
using System.IO;
using System.Text;
using System.Text.RegularExpressions;
using SailingPlus.ARWater.Tools.Meta;

namespace SailingPlus.ARWater.Tools.Textures
{
    // TextureImporter settings this package needs (the rest stay at Unity's defaults).
    public sealed class TextureImportSettings
    {
        // TextureImporterType: 0 = Default, 1 = NormalMap.
        public int TextureType { get; set; }

        // Colour data (sRGB) or linear data. Unity writes 0 for normal maps.
        public bool SRgb { get; set; } = true;

        public bool Mipmaps { get; set; } = true;

        // TextureWrapMode: 0 = Repeat, 1 = Clamp.
        public int WrapMode { get; set; }

        // FilterMode: 0 = Point, 1 = Bilinear, 2 = Trilinear.
        public int FilterMode { get; set; } = 1;

        public int MaxTextureSize { get; set; } = 2048;

        // Read/Write: a CPU copy scripts can read (the flow map, for WaterSurface.SampleFlow).
        public bool Readable { get; set; }

        // Android's TextureImporterFormat (Astc.Automatic: not overridden).
        public int AndroidFormat { get; set; } = Astc.Automatic;

        public static TextureImportSettings LinearData(bool clamp, bool readable = false)
            => new TextureImportSettings { TextureType = 0, SRgb = false, WrapMode = clamp ? 1 : 0, Readable = readable };

        public static TextureImportSettings NormalMap() => new TextureImportSettings { TextureType = 1, SRgb = false, WrapMode = 0 };
    }

    // Writes a texture's .meta as Unity 6000.0 writes it for a new texture (TextureImporter serializedVersion
    // 13, platform settings serializedVersion 4), with the settings above filled in. Regenerating keeps the
    // GUID already in the .meta, so materials that reference the texture keep working.
    public static class TextureMeta
    {
        public const int WrapRepeat = 0, WrapClamp = 1;
        public const int TypeDefault = 0, TypeNormalMap = 1;

        // The platforms that get an entry: the default and Android (this package's target), Android overridden where
        // AndroidFormat says.
        static readonly string[] s_Platforms = { "DefaultTexturePlatform", "Android" };

        public static string Contents(string guid, TextureImportSettings s)
        {
            if (guid == null || !Regex.IsMatch(guid, "^[0-9a-f]{32}$")) throw new ArgumentException($"a Unity GUID is 32 lowercase hex digits, got '{guid}'", nameof(guid));
            if (s.TextureType != TypeDefault && s.TextureType != TypeNormalMap) throw new ArgumentOutOfRangeException(nameof(s), $"unsupported textureType {s.TextureType}");
            if (s.TextureType == TypeNormalMap && s.SRgb) throw new ArgumentException("a normal map is linear: Unity never samples it as sRGB", nameof(s));
            if (s.WrapMode != WrapRepeat && s.WrapMode != WrapClamp) throw new ArgumentOutOfRangeException(nameof(s), $"unsupported wrap mode {s.WrapMode}");
            if (s.FilterMode < 0 || s.FilterMode > 2) throw new ArgumentOutOfRangeException(nameof(s), $"unsupported filter mode {s.FilterMode}");
            if (s.AndroidFormat != Astc.Automatic) Astc.BlockOf(s.AndroidFormat);
            if (s.MaxTextureSize < 32 || (s.MaxTextureSize & (s.MaxTextureSize - 1)) != 0)
                throw new ArgumentOutOfRangeException(nameof(s), $"max texture size must be a power of two of 32 or more, got {s.MaxTextureSize}");

            var b = new StringBuilder();
            void L(string line) => b.Append(line).Append('\n');
            L("fileFormatVersion: 2");
            L("guid: " + guid);
            L("TextureImporter:");
            L("  internalIDToNameTable: []");
            L("  externalObjects: {}");
            L("  serializedVersion: 13");
            L("  mipmaps:");
            L("    mipMapMode: 0");
            L("    enableMipMap: " + Bit(s.Mipmaps));
            L("    sRGBTexture: " + Bit(s.SRgb));
            L("    linearTexture: 0");
            L("    fadeOut: 0");
            L("    borderMipMap: 0");
            L("    mipMapsPreserveCoverage: 0");
            L("    alphaTestReferenceValue: 0.5");
            L("    mipMapFadeDistanceStart: 1");
            L("    mipMapFadeDistanceEnd: 3");
            L("  bumpmap:");
            L("    convertToNormalMap: 0");
            L("    externalNormalMap: 0");
            L("    heightScale: 0.25");
            L("    normalMapFilter: 0");
            L("    flipGreenChannel: 0");
            L("  isReadable: " + (s.Readable ? 1 : 0));
            L("  streamingMipmaps: 0");
            L("  streamingMipmapsPriority: 0");
            L("  vTOnly: 0");
            L("  ignoreMipmapLimit: 0");
            L("  grayScaleToAlpha: 0");
            L("  generateCubemap: 6");
            L("  cubemapConvolution: 0");
            L("  seamlessCubemap: 0");
            L("  textureFormat: 1");
            L("  maxTextureSize: " + s.MaxTextureSize);
            L("  textureSettings:");
            L("    serializedVersion: 2");
            L("    filterMode: " + s.FilterMode);
            L("    aniso: 1");
            L("    mipBias: 0");
            L("    wrapU: " + s.WrapMode);
            L("    wrapV: " + s.WrapMode);
            L("    wrapW: " + s.WrapMode);
            L("  nPOTScale: 1");
            L("  lightmap: 0");
            L("  compressionQuality: 50");
            L("  spriteMode: 0");
            L("  spriteExtrude: 1");
            L("  spriteMeshType: 1");
            L("  alignment: 0");
            L("  spritePivot: {x: 0.5, y: 0.5}");
            L("  spritePixelsToUnits: 100");
            L("  spriteBorder: {x: 0, y: 0, z: 0, w: 0}");
            L("  spriteGenerateFallbackPhysicsShape: 1");
            L("  alphaUsage: 1");
            L("  alphaIsTransparency: 0");
            L("  spriteTessellationDetail: -1");
            L("  textureType: " + s.TextureType);
            L("  textureShape: 1");
            L("  singleChannelComponent: 0");
            L("  flipbookRows: 1");
            L("  flipbookColumns: 1");
            L("  maxTextureSizeSet: 0");
            L("  compressionQualitySet: 0");
            L("  textureFormatSet: 0");
            L("  ignorePngGamma: 0");
            L("  applyGammaDecoding: 0");
            L("  swizzle: 50462976");
            L("  cookieLightType: 0");
            L("  platformSettings:");
            foreach (string platform in s_Platforms)
            {
                L("  - serializedVersion: 4");
                L("    buildTarget: " + platform);
                L("    maxTextureSize: " + s.MaxTextureSize);
                L("    resizeAlgorithm: 0");
                int format = platform == "Android" ? s.AndroidFormat : Astc.Automatic;
                L("    textureFormat: " + format);
                L("    textureCompression: 1");
                L("    compressionQuality: 50");
                L("    crunchedCompression: 0");
                L("    allowsAlphaSplitting: 0");
                L("    overridden: " + Bit(format != Astc.Automatic));
                L("    ignorePlatformSupport: 0");
                L("    androidETC2FallbackOverride: 0");
                L("    forceMaximumCompressionQuality_BC6H_BC7: 0");
            }
            L("  spriteSheet:");
            L("    serializedVersion: 2");
            L("    sprites: []");
            L("    outline: []");
            L("    customData: ");
            L("    physicsShape: []");
            L("    bones: []");
            L("    spriteID: ");
            L("    internalID: 0");
            L("    vertices: []");
            L("    indices: ");
            L("    edges: []");
            L("    weights: []");
            L("    secondaryTextures: []");
            L("    spriteCustomMetadata:");
            L("      entries: []");
            L("    nameFileIdTable: {}");
            L("  mipmapLimitGroupName: ");
            L("  pSDRemoveMatte: 0");
            L("  userData: ");
            L("  assetBundleName: ");
            L("  assetBundleVariant: ");
            return b.ToString();
        }

        // The Android platform setting's textureFormat in a .meta's text (Astc.Automatic when not overridden or absent).
        public static int AndroidFormat(string metaText)
        {
            var m = Regex.Match(metaText, @"^    buildTarget: Android\s*$(?<body>(?:\n    .*)*)", RegexOptions.Multiline);
            if (!m.Success) return Astc.Automatic;
            string body = m.Groups["body"].Value;
            var overridden = Regex.Match(body, @"^    overridden: (\d)\s*$", RegexOptions.Multiline);
            var format = Regex.Match(body, @"^    textureFormat: (-?\d+)\s*$", RegexOptions.Multiline);
            if (!overridden.Success || overridden.Groups[1].Value != "1" || !format.Success) return Astc.Automatic;
            return int.Parse(format.Groups[1].Value, System.Globalization.CultureInfo.InvariantCulture);
        }

        // The GUID in an existing .meta, or null when there is none.
        public static string ExistingGuid(string metaPath)
        {
            if (!File.Exists(metaPath)) return null;
            var m = Regex.Match(File.ReadAllText(metaPath), @"^guid: ([0-9a-f]{32})\s*$", RegexOptions.Multiline);
            if (!m.Success) throw new InvalidDataException($"{metaPath} has no valid guid line; fix or delete it");
            return m.Groups[1].Value;
        }

        // The .meta text for texturePath: its existing GUID, or a new one.
        public static string ContentsFor(string texturePath, TextureImportSettings settings)
            => Contents(ExistingGuid(texturePath + ".meta") ?? MetaFiles.NewGuid(), settings);

        // Writes texturePath.meta (keeping its GUID); returns true when the file changed.
        public static bool Write(string texturePath, TextureImportSettings settings)
        {
            string meta = texturePath + ".meta";
            string text = ContentsFor(texturePath, settings);
            if (File.Exists(meta) && File.ReadAllText(meta) == text) return false;
            File.WriteAllText(meta, text, new UTF8Encoding(false));
            return true;
        }

        static string Bit(bool b) => b ? "1" : "0";
    }
}
