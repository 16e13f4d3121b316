using System;
using System.Collections.Generic;
using System.Linq;

namespace SailingPlus.ARWater.Tools.Conformance
{
    // Which real assembly a row of csharp-api.tsv is compiled into, from its source and file path.
    // Package folders map to the asmdef that governs them (the deepest folder holding an .asmdef), as read from
    // the packages' own .asmdef files at the versions the list was made from; UnityCsReference maps to the
    // UnityEngine / UnityEditor facades the stand-in mirrors.
    public static class UnityAssemblies
    {
        // The stand-in's projects, one per real assembly (Tools~/StandIn/<name>/).
        public static readonly IReadOnlyList<string> StandIn = new[]
        {
            "UnityEngine", "UnityEditor", "Unity.RenderPipelines.Core.Runtime", "Unity.RenderPipelines.Universal.Runtime",
            "Unity.XR.CoreUtils", "Unity.XR.CoreUtils.Editor", "Unity.XR.ARSubsystems", "Unity.XR.ARFoundation", "Unity.InputSystem",
            "UnityEngine.TestRunner", "UnityEditor.TestRunner",
        };

        // source label prefix (before '@') -> folder prefix -> asmdef name.
        static readonly Dictionary<string, (string folder, string assembly)[]> s_Packages = new Dictionary<string, (string, string)[]>
        {
            ["com.unity.render-pipelines.universal"] = new[]
            {
                ("Runtime/2D/", "Unity.RenderPipelines.Universal.2D.Runtime"),
                ("Runtime/", "Unity.RenderPipelines.Universal.Runtime"),
                ("Editor/Converter/PPv2/", "PPv2URPConverters"),
                ("Editor/", "Unity.RenderPipelines.Universal.Editor"),
            },
            ["com.unity.render-pipelines.core"] = new[]
            {
                ("Runtime/GPUDriven/", "Unity.RenderPipelines.GPUDriven.Runtime"),
                ("Runtime/", "Unity.RenderPipelines.Core.Runtime"),
                ("Editor/", "Unity.RenderPipelines.Core.Editor"),
            },
            ["com.unity.xr.arfoundation"] = new[]
            {
                ("Runtime/ARFoundation/", "Unity.XR.ARFoundation"),
                ("Runtime/ARSubsystems/", "Unity.XR.ARSubsystems"),
                ("Runtime/InternalUtils/", "Unity.XR.ARFoundation.InternalUtils"),
                ("Runtime/Simulation/", "Unity.XR.Simulation"),
                ("Runtime/VisualScripting/", "Unity.XR.ARFoundation.VisualScripting"),
                ("Editor/ARAnalytics/", "Unity.XR.ARAnalytics.Editor"),
                ("Editor/ARFoundation/", "Unity.XR.ARFoundation.Editor"),
                ("Editor/ARSubsystems/", "Unity.XR.ARSubsystems.Editor"),
                ("Editor/InternalUtils/", "Unity.XR.ARFoundation.InternalUtils.Editor"),
                ("Editor/Simulation/", "Unity.XR.Simulation.Editor"),
                ("Editor/VisualScripting/", "Unity.XR.ARFoundation.VisualScripting.Editor"),
            },
            ["com.unity.xr.arcore"] = new[]
            {
                ("Runtime/", "Unity.XR.ARCore"),
                ("Editor/", "Unity.XR.ARCore.Editor"),
            },
            ["com.unity.xr.core-utils"] = new[]
            {
                ("Runtime/", "Unity.XR.CoreUtils"),
                ("Editor/", "Unity.XR.CoreUtils.Editor"),
            },
            ["com.unity.inputsystem"] = new[]
            {
                // The Input System keeps its editor code inside Unity.InputSystem (under #if UNITY_EDITOR).
                ("InputSystem/Plugins/InputForUI/", "Unity.InputSystem.ForUI"),
                ("InputSystem/", "Unity.InputSystem"),
            },
            ["com.unity.test-framework"] = new[]
            {
                ("UnityEngine.TestRunner/", "UnityEngine.TestRunner"),
                ("UnityEditor.TestRunner/", "UnityEditor.TestRunner"),
            },
        };

        // The assembly a row is compiled into, or null when the list's source is unknown here.
        public static string Of(UnityApiRow row) => Of(row.Source, row.File, row.Namespace);

        public static string Of(string source, string file, string ns)
        {
            int at = source.IndexOf('@');
            string package = at < 0 ? source : source.Substring(0, at);
            if (package == "UnityCsReference") return OfEngineSource(file, ns);
            if (!s_Packages.TryGetValue(package, out var folders)) return null;
            foreach (var (folder, assembly) in folders.OrderByDescending(f => f.folder.Length))
                if (file.StartsWith(folder, StringComparison.Ordinal)) return assembly;
            return null;
        }

        // Editor/ is UnityEditor. Runtime/ and Modules/ are UnityEngine, except editor-only module code: a folder
        // named Editor or ending in Editor (Modules/TerrainEditor/, Modules/AssetDatabase/Editor/, EditorToolbar),
        // or UnityEditor namespaces inside Modules/ (e.g. Modules/Licensing, Modules/UMPE).
        static string OfEngineSource(string file, string ns)
        {
            if (file.StartsWith("Editor/", StringComparison.Ordinal)) return "UnityEditor";
            string[] folders = file.Split('/');
            for (int i = 0; i < folders.Length - 1; i++)
                if (folders[i].EndsWith("Editor", StringComparison.Ordinal) || folders[i].StartsWith("Editor", StringComparison.Ordinal))
                    return "UnityEditor";
            if (file.StartsWith("Modules/", StringComparison.Ordinal) && (ns == "UnityEditor" || ns.StartsWith("UnityEditor.", StringComparison.Ordinal)))
                return "UnityEditor";
            return "UnityEngine";
        }
    }
}
