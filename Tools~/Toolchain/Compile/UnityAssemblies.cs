using System;
using System.Collections.Generic;
using System.Linq;

namespace SailingPlus.ARWater.Tools.Compile
{
    // One Unity assembly that the stand-in provides under its real name.
    public sealed class UnityAssembly
    {
        public UnityAssembly(string name, string guid, string package, bool autoReferenced, bool editorOnly)
        {
            Name = name;
            Guid = guid;
            Package = package;
            AutoReferenced = autoReferenced;
            EditorOnly = editorOnly;
        }

        public string Name { get; }

        // GUID of the real asmdef's .meta, so that "GUID:..." references resolve as in Unity.
        public string Guid { get; }

        // The UPM package that ships it; null for the engine's own assemblies.
        public string Package { get; }

        // Whether Assembly-CSharp (scripts without an asmdef, e.g. in an imported sample) sees it.
        public bool AutoReferenced { get; }

        // includePlatforms: ["Editor"] in the real asmdef.
        public bool EditorOnly { get; }
    }

    // The Unity assemblies the package may reference. GUIDs and flags are read from the real packages'
    // asmdef and .meta files at the versions the stand-in mirrors (URP 17.0.4, Core RP, AR Foundation 6.0.8,
    // XR Core Utils 2.5.3, Input System 1.14.0, Test Framework 1.4.6).
    public static class UnityAssemblies
    {
        public const string Engine = "UnityEngine";
        public const string Editor = "UnityEditor";
        public const string EngineTestRunner = "UnityEngine.TestRunner";
        public const string EditorTestRunner = "UnityEditor.TestRunner";
        public const string TestFrameworkPackage = "com.unity.test-framework";

        public static readonly IReadOnlyList<UnityAssembly> Packaged = new[]
        {
            new UnityAssembly("Unity.RenderPipelines.Core.Runtime", "df380645f10b7bc4b97d4f5eb6303d95", "com.unity.render-pipelines.core", true, false),
            new UnityAssembly("Unity.RenderPipelines.Universal.Runtime", "15fc0a57446b3144c949da3e2b9737a9", "com.unity.render-pipelines.universal", true, false),
            new UnityAssembly("Unity.XR.CoreUtils", "dc960734dc080426fa6612f1c5fe95f3", "com.unity.xr.core-utils", true, false),
            new UnityAssembly("Unity.XR.CoreUtils.Editor", "4ddd23ea56a3a40f0aa0036d1624a53e", "com.unity.xr.core-utils", true, true),
            new UnityAssembly("Unity.XR.ARSubsystems", "92703082f92b41ba80f0d6912de66115", "com.unity.xr.arfoundation", true, false),
            new UnityAssembly("Unity.XR.ARFoundation", "a9420e37d7990b54abdef6688edbe313", "com.unity.xr.arfoundation", true, false),
            new UnityAssembly("Unity.InputSystem", "75469ad4d38634e559750d17036d5f7c", "com.unity.inputsystem", true, false),
            new UnityAssembly(EngineTestRunner, "27619889b8ba8c24980f49ee34dbb44a", TestFrameworkPackage, false, false),
            new UnityAssembly(EditorTestRunner, "0acc523941302664db1f4e527237feb3", TestFrameworkPackage, false, true),
        };

        // The stand-in's names: the packaged ones plus the implicit engine and editor assemblies.
        public static IEnumerable<string> StandInNames => new[] { Engine, Editor }.Concat(Packaged.Select(a => a.Name));

        public static UnityAssembly Find(string name) => Packaged.FirstOrDefault(a => a.Name == name);

        public static UnityAssembly FindByGuid(string guid) => Packaged.FirstOrDefault(a => string.Equals(a.Guid, guid, StringComparison.OrdinalIgnoreCase));

        // Packages a project gets through a dependency, with the version that dependency asks for
        // (from the package.json of the pinned versions). UPM may resolve a newer one; these are the minimum.
        public static readonly IReadOnlyDictionary<string, (string package, string version)[]> Implied =
            new Dictionary<string, (string, string)[]>
            {
                ["com.unity.render-pipelines.universal"] = new[] { ("com.unity.render-pipelines.core", "17.0.4"), ("com.unity.shadergraph", "17.0.4") },
                ["com.unity.xr.arfoundation"] = new[]
                {
                    ("com.unity.inputsystem", "1.6.3"), ("com.unity.xr.core-utils", "2.3.0"), ("com.unity.xr.management", "4.4.0"),
                    ("com.unity.ugui", "2.0.0"), ("com.unity.mathematics", "1.2.6"),
                },
            };

        // Unity's default project template includes the Test Framework, so test asmdefs can rely on it.
        public static readonly (string package, string version) DefaultTestFramework = (TestFrameworkPackage, "1.4.6");
    }
}
