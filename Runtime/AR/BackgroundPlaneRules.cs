using System;
using System.Text;

namespace SailingPlus.ARWater.AR
{
    /// <summary>What is wrong with a background plane's setup (<see cref="BackgroundPlane.problems"/>).</summary>
    [Flags]
    public enum BackgroundPlaneProblems
    {
        /// <summary>Nothing is wrong.</summary>
        None = 0,
        /// <summary>On Default (0), hiding it from the main camera would hide every default-layer object.</summary>
        DefaultLayer = 1 << 0,
        /// <summary>On the water's layer, which the reflection never draws.</summary>
        WaterLayer = 1 << 1,
        /// <summary>
        /// The main camera draws the plane's layer: the camera image would show twice (a user setting fights the
        /// component).
        /// </summary>
        MainCameraDrawsLayer = 1 << 2,
        /// <summary>No PlanarReflection to follow: the plane is not placed.</summary>
        NoReflection = 1 << 3,
        /// <summary>No main camera found, so its culling mask cannot leave the plane out.</summary>
        NoMainCamera = 1 << 4,
        /// <summary>The plane's MeshRenderer has no material.</summary>
        NoMaterial = 1 << 5,

        /// <summary>The water's reflection is not planar: the plane is placed but nothing renders it.</summary>
        NotPlanar = 1 << 6,
        /// <summary>
        /// Other renderers are on the plane's layer: the main camera stops drawing them, the reflection draws them.
        /// </summary>
        SharedLayer = 1 << 7,

        /// <summary>Problems that stop the component from touching the main camera's mask.</summary>
        UnsafeLayer = DefaultLayer | WaterLayer,
    }

    internal static class BackgroundPlaneRules
    {
        public static BackgroundPlaneProblems Check(int layer, int waterLayer, bool hasMainCamera, int mainCameraMask,
            bool hasReflection, bool reflectionIsPlanar, bool hasMaterial, bool layerShared = false)
        {
            var problems = BackgroundPlaneProblems.None;
            if (layerShared && layer != 0) problems |= BackgroundPlaneProblems.SharedLayer;
            if (layer == 0) problems |= BackgroundPlaneProblems.DefaultLayer;
            if (layer == waterLayer) problems |= BackgroundPlaneProblems.WaterLayer;
            if (!hasMainCamera) problems |= BackgroundPlaneProblems.NoMainCamera;
            else if (LayerRules.Contains(mainCameraMask, layer)) problems |= BackgroundPlaneProblems.MainCameraDrawsLayer;
            if (!hasReflection) problems |= BackgroundPlaneProblems.NoReflection;
            else if (!reflectionIsPlanar) problems |= BackgroundPlaneProblems.NotPlanar;
            if (!hasMaterial) problems |= BackgroundPlaneProblems.NoMaterial;
            return problems;
        }

        // Frames between two main-camera lookups while none is bound (an XR Origin or camera spawned after enable).
        public const int CameraLookupInterval = 30;

        // Whether to look for the main camera again this frame: every CameraLookupInterval frames since the last
        // lookup, or at once when the frame count went backwards (it never does in a player; a domain reload may).
        public static bool ShouldLookUpCamera(int frameCount, int lastLookupFrame, int interval = CameraLookupInterval)
        {
            int elapsed = frameCount - lastLookupFrame;
            return elapsed < 0 || elapsed >= Math.Max(1, interval);
        }

        // The layer to use: one the project named BackgroundLayerName, else the plane's own.
        public static int ChooseLayer(int current, int namedLayer) => LayerRules.IsLayer(namedLayer) && namedLayer != 0 ? namedLayer : current;

        // Up to this many other renderers are named in the shared-layer warning.
        public const int SharedNamesShown = 5;

        // "Cube, Sign and 3 more" for the renderers found on the plane's layer (count may exceed names.Length).
        public static string Names(string[] names, int count)
        {
            int shown = Math.Min(count, Math.Min(names.Length, SharedNamesShown));
            if (shown == 0) return string.Empty;
            var text = new StringBuilder();
            for (int i = 0; i < shown; i++)
            {
                if (i > 0) text.Append(i == shown - 1 && count == shown ? " and " : ", ");
                text.Append('\'').Append(names[i]).Append('\'');
            }
            if (count > shown) text.Append(" and ").Append(count - shown).Append(" more");
            return text.ToString();
        }

        // Whether the component may take the layer out of the main camera's mask.
        public static bool MayEditMainCameraMask(BackgroundPlaneProblems problems) => (problems & BackgroundPlaneProblems.UnsafeLayer) == 0;

        public static string Describe(BackgroundPlaneProblems problems) => Describe(problems, string.Empty);

        // sharedWith names the other renderers on the layer (Names), for SharedLayer.
        public static string Describe(BackgroundPlaneProblems problems, string sharedWith)
        {
            if (problems == BackgroundPlaneProblems.None) return string.Empty;
            var text = new StringBuilder();
            ProblemText.Append(text, problems, BackgroundPlaneProblems.DefaultLayer, "The background plane is on the Default layer: put it on a layer of its own (the main camera must not draw it, and nothing else may be on it).");
            ProblemText.Append(text, problems, BackgroundPlaneProblems.WaterLayer, "The background plane is on the water's layer, which the reflection never draws: put it on a layer of its own.");
            ProblemText.Append(text, problems, BackgroundPlaneProblems.MainCameraDrawsLayer, "The main camera draws the background plane's layer: the camera image shows twice. Remove the layer from the main camera's culling mask.");
            ProblemText.Append(text, problems, BackgroundPlaneProblems.NoReflection, "No PlanarReflection to follow: set one. The plane is not placed.");
            ProblemText.Append(text, problems, BackgroundPlaneProblems.NoMainCamera, "No main camera found (XR Origin camera or the camera tagged MainCamera): set one, so its culling mask can leave the plane out.");
            ProblemText.Append(text, problems, BackgroundPlaneProblems.NoMaterial, "The background plane's MeshRenderer has no material: assign the Sailing+/AR Water/Background Plane material.");
            ProblemText.Append(text, problems, BackgroundPlaneProblems.NotPlanar, "The water's reflection is not Planar (quality tier or toggle): nothing renders this plane.");
            ProblemText.Append(text, problems, BackgroundPlaneProblems.SharedLayer, "Other objects are on the background plane's layer (" + sharedWith + "): the AR camera does not draw them and the reflection does. Put the plane on a layer of its own, named '" + LayerRules.BackgroundLayerName + "' (the water's Setup section makes one).");
            return text.ToString();
        }
    }
}
