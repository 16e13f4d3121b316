namespace UnityEditor
{
    // The members the package reads (csharp-api.tsv: Automatic, the uncompressed ones, ETC2 and the LDR ASTC blocks).
    public enum TextureImporterFormat
    {
        Automatic = -1,
        RGB24 = 3,
        RGBA32 = 4,
        ARGB32 = 5,
        ETC2_RGB4 = 45,
        ETC2_RGBA8 = 47,
        ASTC_4x4 = 48,
        ASTC_5x5 = 49,
        ASTC_6x6 = 50,
        ASTC_8x8 = 51,
        ASTC_10x10 = 52,
        ASTC_12x12 = 53,
        RGB48 = 73,
        RGBA64 = 74,
    }
}
