using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using UnityEngine.Emulation;
using Object = UnityEngine.Object;

namespace UnityEditor
{
    // The importer of the asset at a path (Scripting Reference, AssetImporter.GetAtPath): null where there is no asset;
    // for a texture file a TextureImporter whose settings are its .meta file's "TextureImporter:" block (where Unity
    // keeps them: Manual, "Asset Metadata"); for any other asset this base class (Unity's is a subclass the stand-in
    // lacks: NativeFormatImporter for .mat/.asset and the in-memory table's assets, ShaderImporter, ...). One importer
    // per path until the engine resets, as Unity keeps one loaded.
    public class AssetImporter : Object
    {
        // TextureImporter's extensions (Manual, "Supported texture file formats"; Tools~/Toolchain/Lint/MetaRules.cs).
        static readonly string[] s_TextureExtensions = { ".png", ".jpg", ".jpeg", ".tga", ".exr", ".psd", ".tif", ".tiff", ".hdr", ".bmp", ".gif", ".iff", ".pict" };
        static readonly Dictionary<string, AssetImporter> s_Importers = new Dictionary<string, AssetImporter>(StringComparer.Ordinal);

        static AssetImporter() => Engine.resetHandlers += () => s_Importers.Clear();

        internal string m_AssetPath = "";

        public string assetPath => m_AssetPath;

        public static AssetImporter GetAtPath(string path)
        {
            path = (path ?? "").Replace('\\', '/');
            if (path.Length == 0) return null;
            if (s_Importers.TryGetValue(path, out AssetImporter cached) && cached != null) return cached;
            if (!AssetDatabase.HasAssetAt(path)) return null;
            string extension = Path.GetExtension(path).ToLowerInvariant();
            string meta = AssetDatabase.MetaOf(path);
            AssetImporter importer = s_TextureExtensions.Contains(extension) && meta != null
                ? TextureImporter.FromMeta(meta)
                : new AssetImporter();
            importer.m_AssetPath = path;
            importer.name = "";
            s_Importers[path] = importer;
            return importer;
        }
    }
}
