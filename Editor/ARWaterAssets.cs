using UnityEditor;
using UnityEngine;

namespace SailingPlus.ARWater.Editor
{
    // The package's shaders, by their paths (Tools~/DESIGN.md, "Shaders"), and the materials and preview meshes
    // the menu creates once per project. Editor only: the components reach materials by serialized reference.
    internal static class ARWaterAssets
    {
        public const string PackageRoot = "Packages/com.sailingplus.arwater";
        public const string WaterShaderPath = PackageRoot + "/Shaders/Water.shader";
        public const string CausticsShaderPath = PackageRoot + "/Shaders/Caustics.shader";
        public const string BackgroundPlaneShaderPath = PackageRoot + "/Shaders/BackgroundPlane.shader";

        // Where the menu keeps the project's materials (the package folder is read-only).
        public const string MaterialFolder = "Assets/Sailing+ AR Water";

        // The package's configured materials (textures assigned, every effect on), which Prefabs/ARWater.prefab
        // uses; the menu starts the project's materials as copies of them.
        public const string PresetFolder = PackageRoot + "/Materials";
        public const string WaterPresetPath = PresetFolder + "/ARWater_Water.mat";
        public const string CausticsPresetPath = PresetFolder + "/ARWater_Caustics.mat";
        public const string BackgroundPlanePresetPath = PresetFolder + "/ARWater_BackgroundPlane.mat";

        // Every shader_feature variant the components switch at run time (written by Tools~/tool variants).
        public const string ShaderVariantsPath = PackageRoot + "/Shaders/ARWaterVariants.shadervariants";

        public static ShaderVariantCollection ShaderVariants() => AssetDatabase.LoadAssetAtPath<ShaderVariantCollection>(ShaderVariantsPath);

        public static Material WaterMaterial() => LoadOrCreate("AR Water", WaterPresetPath, WaterShaderPath);

        public static Material CausticsMaterial() => LoadOrCreate("AR Water Caustics", CausticsPresetPath, CausticsShaderPath);

        public static Material BackgroundPlaneMaterial() => LoadOrCreate("AR Water Background Plane", BackgroundPlanePresetPath, BackgroundPlaneShaderPath);

        // Unit quads for the Edit Mode view: in Play Mode each component builds its own mesh to its size and
        // puts this one back when disabled.
        public static Mesh HorizontalQuad() => LoadOrCreate("AR Water Quad", QuadMesh.Horizontal(new Vector2(1f, 1f)));

        public static Mesh VerticalQuad() => LoadOrCreate("AR Water Background Quad", QuadMesh.Vertical());

        // The existing material, else a copy of the package's preset, else a new one from the shader (without
        // the flow and normal maps, so distortion stays off until they are assigned); null (the inspector then
        // says so) without the shader.
        static Material LoadOrCreate(string name, string presetPath, string shaderPath)
        {
            string path = MaterialFolder + "/" + name + ".mat";
            var material = AssetDatabase.LoadAssetAtPath<Material>(path);
            if (material != null) return material;
            if (AssetDatabase.LoadAssetAtPath<Material>(presetPath) != null)
            {
                EnsureFolder();
                if (AssetDatabase.CopyAsset(presetPath, path)) return AssetDatabase.LoadAssetAtPath<Material>(path);
            }
            var shader = AssetDatabase.LoadAssetAtPath<Shader>(shaderPath);
            if (shader == null) return null;
            EnsureFolder();
            material = new Material(shader) { name = name };
            AssetDatabase.CreateAsset(material, path);
            return material;
        }

        static Mesh LoadOrCreate(string name, QuadMeshData data)
        {
            string path = MaterialFolder + "/" + name + ".asset";
            var mesh = AssetDatabase.LoadAssetAtPath<Mesh>(path);
            if (mesh != null) return mesh;
            EnsureFolder();
            mesh = new Mesh { name = name };
            QuadMesh.Apply(mesh, data);
            AssetDatabase.CreateAsset(mesh, path);
            return mesh;
        }

        static void EnsureFolder()
        {
            if (!AssetDatabase.IsValidFolder(MaterialFolder)) AssetDatabase.CreateFolder("Assets", "Sailing+ AR Water");
        }
    }
}
