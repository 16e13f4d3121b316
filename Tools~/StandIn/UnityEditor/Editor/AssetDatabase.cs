using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Security.Cryptography;
using System.Text;
using UnityEngine;
using UnityEngine.Emulation;
using Object = UnityEngine.Object;

namespace UnityEditor
{
    // The package's files through the toolchain's loader (EditorAssets), and what the Editor code creates in an
    // in-memory asset table under Assets/: nothing is ever written to disk, and Packages/ is read-only as an
    // immutable package's folder is in Unity.
    public sealed class AssetDatabase
    {
        static readonly Dictionary<string, List<Object>> s_Assets = new Dictionary<string, List<Object>>(StringComparer.Ordinal);
        static readonly Dictionary<Object, string> s_Paths = new Dictionary<Object, string>();
        static readonly HashSet<string> s_Folders = new HashSet<string>(StringComparer.Ordinal) { "Assets" };

        static AssetDatabase() => Engine.resetHandlers += () =>
        {
            s_Assets.Clear();
            s_Paths.Clear();
            s_Folders.Clear();
            s_Folders.Add("Assets");
        };

        static string Normalize(string path) => (path ?? "").Replace('\\', '/');

        static bool InPackages(string path) => path.StartsWith("Packages/", StringComparison.Ordinal);

        static IEnumerable<Object> Table(string path)
            => s_Assets.TryGetValue(path, out List<Object> objects) ? objects.Where(o => o != null) : Enumerable.Empty<Object>();

        static Object Load(string path, Type type)
        {
            path = Normalize(path);
            if (path == TagManagerAsset.Path) return type.IsAssignableFrom(typeof(TagManagerAsset)) ? TagManagerAsset.Instance : null;
            Object found = Table(path).FirstOrDefault(type.IsInstanceOfType);
            if (found != null) return found;
            if (InPackages(path) && EditorAssets.load != null) return EditorAssets.load(path, type);
            return null;
        }

        public static T LoadAssetAtPath<T>(string assetPath) where T : Object => Load(assetPath, typeof(T)) as T;

        public static Object[] LoadAllAssetsAtPath(string assetPath)
        {
            string path = Normalize(assetPath);
            if (path == TagManagerAsset.Path) return new Object[] { TagManagerAsset.Instance };
            var objects = new List<Object>();
            if (InPackages(path) && EditorAssets.loadAll != null) objects.AddRange(EditorAssets.loadAll(path));
            objects.AddRange(Table(path).Where(o => !objects.Contains(o)));
            return objects.ToArray();
        }

        static bool Exists(string path)
            => s_Assets.ContainsKey(path) && Table(path).Any() || s_Folders.Contains(path) || InPackages(path) && EditorAssets.exists != null && EditorAssets.exists(path);

        // For AssetImporter.GetAtPath: whether an asset or folder is at the path, and the text of its .meta (the
        // package's files only: the in-memory table has none).
        internal static bool HasAssetAt(string path) => Exists(Normalize(path));

        internal static string MetaOf(string path)
        {
            path = Normalize(path);
            return InPackages(path) && EditorAssets.metaOf != null ? EditorAssets.metaOf(path) : null;
        }

        // Unity names the main object after the file. A path under Packages/ is refused (read-only), as is one
        // whose folder does not exist.
        public static void CreateAsset(Object asset, string path)
        {
            path = Normalize(path);
            if (asset == null) throw new ArgumentNullException(nameof(asset));
            if (GetAssetPath(asset).Length > 0)
            {
                Debug.LogError("Couldn't create asset file because the " + asset.GetType().Name + " '" + asset.name + "' is already an asset at '" + GetAssetPath(asset) + "'.");
                return;
            }
            if (!path.StartsWith("Assets/", StringComparison.Ordinal) || !IsValidFolder(Folder(path)))
            {
                Debug.LogError("Couldn't create asset file at " + path + (InPackages(path) ? ": the package folder is read-only." : ": the folder does not exist."));
                return;
            }
            foreach (Object old in Table(path).ToList()) s_Paths.Remove(old);
            asset.name = Path.GetFileNameWithoutExtension(path);
            s_Assets[path] = new List<Object> { asset };
            s_Paths[asset] = path;
        }

        // A copy of a material or ScriptableObject asset at a new path (false when there is nothing to copy, the
        // destination exists or its folder does not).
        public static bool CopyAsset(string path, string newPath)
        {
            path = Normalize(path);
            newPath = Normalize(newPath);
            Object source = Load(path, typeof(Object));
            if (source == null || Exists(newPath) || !newPath.StartsWith("Assets/", StringComparison.Ordinal) || !IsValidFolder(Folder(newPath))) return false;
            Object copy;
            switch (source)
            {
                case Material m:
                    copy = new Material(m);
                    break;
                case ScriptableObject so:
                    copy = Cloning.CloneAsset(so);
                    break;
                default:
                    return false;
            }
            copy.name = Path.GetFileNameWithoutExtension(newPath);
            s_Assets[newPath] = new List<Object> { copy };
            s_Paths[copy] = newPath;
            return true;
        }

        public static void AddObjectToAsset(Object objectToAdd, Object assetObject)
        {
            if (objectToAdd == null || assetObject == null) throw new ArgumentNullException(objectToAdd == null ? nameof(objectToAdd) : nameof(assetObject));
            string path = GetAssetPath(assetObject);
            if (path.Length == 0)
            {
                Debug.LogError("AddObjectToAsset can't add an object to an asset that is not persistent: '" + assetObject.name + "'.");
                return;
            }
            if (GetAssetPath(objectToAdd).Length > 0)
            {
                Debug.LogError("AddObjectToAsset: '" + objectToAdd.name + "' is already part of an asset.");
                return;
            }
            if (!s_Assets.TryGetValue(path, out List<Object> objects)) s_Assets[path] = objects = new List<Object> { assetObject };
            objects.Add(objectToAdd);
            s_Paths[objectToAdd] = path;
        }

        public static string GetAssetPath(Object assetObject)
        {
            if (assetObject == null) return "";
            if (assetObject is TagManagerAsset) return TagManagerAsset.Path;
            if (s_Paths.TryGetValue(assetObject, out string path)) return path;
            return EditorAssets.pathOf?.Invoke(assetObject) ?? "";
        }

        // The package files' GUIDs and file IDs from the loader; the table's from the path (MD5, as a stand-in for
        // the GUID Unity writes into the new .meta) and the object's place in the file.
        public static bool TryGetGUIDAndLocalFileIdentifier(Object obj, out string guid, out long localId)
        {
            guid = "";
            localId = 0;
            if (obj == null) return false;
            if (s_Paths.TryGetValue(obj, out string path))
            {
                guid = Guid(path);
                int index = s_Assets[path].IndexOf(obj);
                localId = index == 0 ? MainFileId(obj) : SubFileId(path, index);
                return true;
            }
            return EditorAssets.identifierOf != null && EditorAssets.identifierOf(obj, out guid, out localId);
        }

        // The file IDs Unity gives a main object of these types.
        static long MainFileId(Object o)
        {
            switch (o)
            {
                case Material _: return 2100000;
                case Mesh _: return 4300000;
                case GameObject _: return 100100000;
                case Shader _: return 4800000;
                case Texture2D _: return 2800000;
                default: return 11400000;
            }
        }

        static long SubFileId(string path, int index)
        {
            using var md5 = MD5.Create();
            byte[] hash = md5.ComputeHash(Encoding.UTF8.GetBytes(path + "#" + index));
            return BitConverter.ToInt64(hash, 0) & long.MaxValue | 1;
        }

        static string Guid(string path)
        {
            using var md5 = MD5.Create();
            return string.Concat(md5.ComputeHash(Encoding.UTF8.GetBytes(path)).Select(b => b.ToString("x2")));
        }

        static string Folder(string path)
        {
            int slash = path.LastIndexOf('/');
            return slash < 0 ? "" : path.Substring(0, slash);
        }

        // "Assets", the folders CreateFolder made, and the package's folders; no trailing slash (as in Unity).
        public static bool IsValidFolder(string path)
        {
            path = Normalize(path);
            if (path.EndsWith("/", StringComparison.Ordinal)) return false;
            if (s_Folders.Contains(path)) return true;
            return InPackages(path) && EditorAssets.isFolder != null && EditorAssets.isFolder(path);
        }

        // Returns the new folder's GUID, or "" when the parent is no folder; a taken name gets " 1", " 2", ...
        public static string CreateFolder(string parentFolder, string newFolderName)
        {
            parentFolder = Normalize(parentFolder);
            if (!IsValidFolder(parentFolder) || InPackages(parentFolder) || string.IsNullOrEmpty(newFolderName) || newFolderName.Contains('/'))
            {
                Debug.LogError("Parent directory must exist before creating a folder: '" + parentFolder + "'.");
                return "";
            }
            string path = GenerateUniqueAssetPath(parentFolder + "/" + newFolderName);
            s_Folders.Add(path);
            return Guid(path);
        }

        // The path itself when nothing is there, else the first free "name N.ext" (N = 1, 2, ...); "" when the
        // folder does not exist.
        public static string GenerateUniqueAssetPath(string path)
        {
            path = Normalize(path);
            if (!IsValidFolder(Folder(path))) return "";
            if (!Exists(path)) return path;
            string folder = Folder(path), extension = Path.GetExtension(path), stem = Path.GetFileNameWithoutExtension(path);
            for (int n = 1; ; n++)
            {
                string candidate = folder + "/" + stem + " " + n + extension;
                if (!Exists(candidate)) return candidate;
            }
        }

        public static void SaveAssetIfDirty(Object obj) => EditorUtility.ClearDirty(obj);

        // The in-memory table (for the harnesses): every path it holds.
        internal static IEnumerable<string> CreatedPaths => s_Assets.Keys;
    }
}
