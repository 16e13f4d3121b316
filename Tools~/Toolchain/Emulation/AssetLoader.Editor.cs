using System;
using System.IO;
using System.Linq;
using UnityEditor;
using Object = UnityEngine.Object;

namespace SailingPlus.ARWater.Tools.Emulation
{
    public sealed partial class AssetLoader
    {
        // Makes this loader what the UnityEditor stand-in's AssetDatabase reads "Packages/com.sailingplus.arwater/..."
        // from (LoadAssetAtPath, GetAssetPath, IsValidFolder, EditorUtility.IsPersistent). Paths of other packages
        // are not there.
        public void InstallInEditor()
        {
            EditorAssets.load = (path, type) => InPackage(path) && File.Exists(FullPath(path)) ? LoadAsset(path, type) : null;
            EditorAssets.loadAll = path => InPackage(path) && File.Exists(FullPath(path)) ? LoadAllAssets(path) : Array.Empty<Object>();
            EditorAssets.pathOf = GetAssetPath;
            EditorAssets.identifierOf = TryGetIdentifier;
            EditorAssets.exists = path => InPackage(path) && (File.Exists(FullPath(path)) || Directory.Exists(FullPath(path)));
            EditorAssets.isFolder = path => (InPackage(path) || path == "Packages/" + PackageName) && Directory.Exists(FullPath(path + "/"));
            EditorAssets.metaOf = path => InPackage(path) && File.Exists(FullPath(path) + ".meta") ? File.ReadAllText(FullPath(path) + ".meta") : null;
        }

        public static void UninstallFromEditor()
        {
            EditorAssets.load = null;
            EditorAssets.loadAll = null;
            EditorAssets.pathOf = null;
            EditorAssets.identifierOf = null;
            EditorAssets.exists = null;
            EditorAssets.isFolder = null;
            EditorAssets.metaOf = null;
        }

        static bool InPackage(string path) => path.StartsWith(PackagePrefix, StringComparison.Ordinal);

        // A loaded object's GUID (its file's .meta) and file ID (its document's &ID; the file's own for a shader or texture).
        public bool TryGetIdentifier(Object o, out string guid, out long localId)
        {
            guid = "";
            localId = 0;
            string path = GetAssetPath(o);
            if (path == null) return false;
            string full = FullPath(path);
            guid = _guids.GuidOf(full) ?? "";
            if (_files.TryGetValue(full, out LoadedFile file) && file != null)
            {
                localId = file.Objects.FirstOrDefault(p => ReferenceEquals(p.Value, o)).Key;
                if (localId == 0 && ReferenceEquals(file.Main, o))
                    localId = o is UnityEngine.GameObject ? 100100000 : o is UnityEngine.Shader ? 4800000 : o is UnityEngine.Texture2D ? 2800000 : 0;
            }
            return guid.Length > 0;
        }
    }
}
