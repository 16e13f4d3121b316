using UnityEngine;

namespace SailingPlus.ARWater
{
    /// <summary>What PlanarReflection does for a camera that is about to render.</summary>
    public enum ReflectionDecision
    {
        /// <summary>
        /// Not a camera to reflect for (preview, reflection, our own camera, or it does not draw the water): leave it
        /// alone.
        /// </summary>
        Ignore = 0,
        /// <summary>Render the reflection for this camera.</summary>
        Render = 1,
        /// <summary>The camera is on or below the water: nothing to reflect; bind a black reflection.</summary>
        SkipBelowWater = 2,
        /// <summary>The water is outside the camera's view: bind a black reflection, render nothing.</summary>
        SkipOutOfView = 3,
        /// <summary>
        /// The camera's matrices (or the ones derived from them) are not finite: bind a black reflection.
        /// </summary>
        SkipInvalidMatrices = 4,
    }

    internal static class ReflectionRules
    {
        // The camera must be at least this far above the water (world units) for a mirror view to exist.
        public const float MinimumHeight = 1e-3f;

        // Game cameras and the Editor's Scene view get a reflection; Preview and Reflection cameras
        // (material previews, probes, other waters' mirrors) and our own camera never do.
        public static bool IsCandidate(CameraType type, bool isReflectionCamera, bool drawsWaterLayer)
        {
            if (isReflectionCamera || !drawsWaterLayer) return false;
            return type == CameraType.Game || type == CameraType.SceneView;
        }

        public static ReflectionDecision Decide(CameraType type, bool isReflectionCamera, bool drawsWaterLayer,
            bool matricesValid, float cameraHeightAboveWater, bool waterInView)
        {
            if (!IsCandidate(type, isReflectionCamera, drawsWaterLayer)) return ReflectionDecision.Ignore;
            if (!matricesValid || !Finite.Is(cameraHeightAboveWater)) return ReflectionDecision.SkipInvalidMatrices;
            if (cameraHeightAboveWater <= MinimumHeight) return ReflectionDecision.SkipBelowWater;
            if (!waterInView) return ReflectionDecision.SkipOutOfView;
            return ReflectionDecision.Render;
        }

        // Re-armed only when the failed camera renders again, or one bad camera would log every frame.
        public static int MatrixReportValue(ReflectionDecision decision, bool isFailedCamera)
        {
            if (decision == ReflectionDecision.SkipInvalidMatrices) return 1;
            return decision == ReflectionDecision.Render && isFailedCamera ? 0 : -1;
        }

        // World position of a camera from its view matrix: the AR pose of this very frame, not the transform.
        public static Vector3 CameraPosition(Matrix4x4 worldToCamera) => worldToCamera.inverse.GetPosition();

        // World rotation of a camera from its view matrix (Unity view space looks down -z).
        public static Quaternion CameraRotation(Matrix4x4 worldToCamera)
        {
            Matrix4x4 cameraToWorld = worldToCamera.inverse;
            return Quaternion.LookRotation(-(Vector3)cameraToWorld.GetColumn(2), (Vector3)cameraToWorld.GetColumn(1));
        }

        // Conservative frustum test of a convex polygon (the water's corners) in clip space, Unity/OpenGL
        // convention (-w <= x, y, z <= w): invisible only when every corner is outside the same clip plane.
        public static bool IsInView(Matrix4x4 viewProjection, Vector3 c0, Vector3 c1, Vector3 c2, Vector3 c3)
        {
            Vector4 a = viewProjection * new Vector4(c0.x, c0.y, c0.z, 1f);
            Vector4 b = viewProjection * new Vector4(c1.x, c1.y, c1.z, 1f);
            Vector4 c = viewProjection * new Vector4(c2.x, c2.y, c2.z, 1f);
            Vector4 d = viewProjection * new Vector4(c3.x, c3.y, c3.z, 1f);
            for (int plane = 0; plane < 6; plane++)
            {
                if (Outside(a, plane) && Outside(b, plane) && Outside(c, plane) && Outside(d, plane))
                    return false;
            }
            return true;
        }

        static bool Outside(Vector4 p, int plane)
        {
            switch (plane)
            {
                case 0: return p.x < -p.w;
                case 1: return p.x > p.w;
                case 2: return p.y < -p.w;
                case 3: return p.y > p.w;
                case 4: return p.z < -p.w;
                default: return p.z > p.w;
            }
        }
    }
}
