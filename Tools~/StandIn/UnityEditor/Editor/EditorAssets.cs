using System;
using System.Collections.Generic;
using UnityEngine;
using UnityEngine.Emulation;
using Object = UnityEngine.Object;

namespace UnityEditor
{
    // Where AssetDatabase finds the package's files: the toolchain's asset loader installs these
    // (SailingPlus.ARWater.Tools.Emulation.AssetLoader.InstallInEditor). Paths are AssetDatabase paths
    // ("Packages/com.sailingplus.arwater/..."). Without them only the in-memory asset table answers.
    static class EditorAssets
    {
        // The object of `type` at a path (null when there is none).
        internal static Func<string, Type, Object> load;
        internal static Func<string, Object[]> loadAll;
        // A loaded object's path, or null.
        internal static Func<Object, string> pathOf;
        // Its GUID and local file ID, as the .meta and the file give them.
        internal delegate bool IdentifierOf(Object o, out string guid, out long localId);
        internal static IdentifierOf identifierOf;
        // Whether a file or folder exists at a path.
        internal static Func<string, bool> exists;
        internal static Func<string, bool> isFolder;
        // The text of the .meta file beside the file at a path, or null (AssetImporter.GetAtPath reads its settings).
        internal static Func<string, string> metaOf;
    }

    // ProjectSettings/TagManager.asset as SerializedObject sees it: its `layers` are the emulated Tag Manager's
    // 32 layer names (UnityEngine.Emulation.TagManager), written back when the SerializedObject applies.
    sealed class TagManagerAsset : Object
    {
        internal const string Path = "ProjectSettings/TagManager.asset";
        static TagManagerAsset s_Instance;

        [SerializeField] internal List<string> tags = new List<string>();
        [SerializeField] internal string[] layers = new string[32];

        internal static TagManagerAsset Instance
        {
            get
            {
                if (s_Instance == null) s_Instance = new TagManagerAsset { name = "TagManager" };
                s_Instance.tags = new List<string>(TagManager.tags);
                s_Instance.layers = (string[])TagManager.layers.Clone();
                return s_Instance;
            }
        }

        internal void Apply()
        {
            for (int i = 0; i < 32; i++) TagManager.layers[i] = layers != null && i < layers.Length ? layers[i] ?? "" : "";
            TagManager.tags.Clear();
            TagManager.tags.AddRange(tags ?? new List<string>());
        }
    }
}
