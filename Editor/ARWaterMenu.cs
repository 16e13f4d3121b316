using SailingPlus.ARWater.AR;
using UnityEditor;
using UnityEngine;

namespace SailingPlus.ARWater.Editor
{
    internal static class ARWaterMenu
    {
        public const string MenuPath = "GameObject/Sailing+/AR Water";

        // Unity's built-in layer 4.
        public const string WaterLayerName = "Water";

        // A configured water: surface and reflection on the root, caustics and background plane as children.
        [MenuItem(MenuPath, false, 10)]
        static void CreateFromMenu(MenuCommand command)
        {
            GameObject root = Create(command.context as GameObject);
            Selection.activeObject = root;
        }

        public static GameObject Create(GameObject parent)
        {
            var root = new GameObject("AR Water", typeof(MeshFilter), typeof(MeshRenderer), typeof(WaterSurface), typeof(PlanarReflection));
            GameObjectUtility.SetParentAndAlign(root, parent);
            // The reflection never draws the water's own layer, so the water goes on Unity's built-in "Water"
            // layer, not on Default with the boats it should reflect. The children take it from the root.
            int waterLayer = LayerMask.NameToLayer(WaterLayerName);
            if (waterLayer >= 0) root.layer = waterLayer;
            root.GetComponent<MeshRenderer>().sharedMaterial = ARWaterAssets.WaterMaterial();
            root.GetComponent<MeshFilter>().sharedMesh = ARWaterAssets.HorizontalQuad();
            root.GetComponent<WaterSurface>().shaderVariants = ARWaterAssets.ShaderVariants();

            var caustics = new GameObject("Caustics", typeof(MeshFilter), typeof(MeshRenderer), typeof(CausticsPlane));
            GameObjectUtility.SetParentAndAlign(caustics, root);
            caustics.GetComponent<MeshRenderer>().sharedMaterial = ARWaterAssets.CausticsMaterial();
            caustics.GetComponent<MeshFilter>().sharedMesh = ARWaterAssets.HorizontalQuad();
            caustics.transform.localPosition = new Vector3(0f, -CausticsPlacement.SurfaceOffset, 0f);

            var background = new GameObject("Background Plane", typeof(MeshFilter), typeof(MeshRenderer), typeof(BackgroundPlane));
            GameObjectUtility.SetParentAndAlign(background, root);
            background.GetComponent<MeshRenderer>().sharedMaterial = ARWaterAssets.BackgroundPlaneMaterial();
            background.GetComponent<MeshFilter>().sharedMesh = ARWaterAssets.VerticalQuad();
            // Where the orbit starts (in Play Mode it follows the camera).
            var reflection = root.GetComponent<PlanarReflection>();
            background.transform.localPosition = new Vector3(0f, reflection.backgroundHeight, reflection.backgroundRadius);
            // The layer the setup checker's fix creates, when it exists; otherwise the inspector offers the fix.
            int layer = LayerMask.NameToLayer(LayerSlots.BackgroundLayerName);
            if (layer > 0) background.layer = layer;

            Undo.RegisterCreatedObjectUndo(root, "Create AR Water");
            return root;
        }
    }
}
