using UnityEngine;

namespace SailingPlus.ARWater
{
    // The mirrored camera for one source camera.
    internal struct ReflectionView
    {
        public Matrix4x4 worldToCamera;
        public Matrix4x4 projection;
        public Vector3 position;
        public Quaternion rotation;
    }

    internal static class ReflectionSetup
    {
        // The camera's own (AR) matrices mirrored about the water, the water as near plane (paper eq. 1, 2); false if
        // not finite.
        public static bool TryCompute(Matrix4x4 worldToCamera, Matrix4x4 projection, Vector3 waterPoint, Vector3 waterNormal,
            float clipOffset, out ReflectionView view)
        {
            view = default;
            if (!Finite.Is(worldToCamera) || !Finite.Is(projection) || !Finite.Is(clipOffset))
                return false;
            if (!PlanarReflectionMath.TryMakePlane(waterPoint, waterNormal, out Vector4 plane))
                return false;

            Matrix4x4 mirror = PlanarReflectionMath.ReflectionMatrix(plane);
            Matrix4x4 reflectedView = PlanarReflectionMath.ReflectedWorldToCamera(worldToCamera, plane);
            var normal = new Vector3(plane.x, plane.y, plane.z);
            Vector4 clipPlane = PlanarReflectionMath.CameraSpacePlane(reflectedView, waterPoint, normal, clipOffset);
            // Not usable when the camera is on or below the (offset) water: there is no mirror view then.
            if (!PlanarReflectionMath.IsObliqueClipUsable(clipPlane))
                return false;
            Matrix4x4 oblique = PlanarReflectionMath.ObliqueProjection(projection, clipPlane);

            // The transform only feeds URP's camera position (LOD, sorting); rendering uses the matrices.
            Matrix4x4 cameraToWorld = worldToCamera.inverse;
            Vector3 position = mirror.MultiplyPoint(cameraToWorld.GetPosition());
            Vector3 forward = mirror.MultiplyVector(-(Vector3)cameraToWorld.GetColumn(2));
            Vector3 up = mirror.MultiplyVector((Vector3)cameraToWorld.GetColumn(1));

            if (!Finite.Is(reflectedView) || !Finite.Is(oblique) || !Finite.Is(position)
                || !Finite.Is(forward) || !Finite.Is(up) || forward.sqrMagnitude < 1e-12f)
                return false;

            view.worldToCamera = reflectedView;
            view.projection = oblique;
            view.position = position;
            view.rotation = Quaternion.LookRotation(forward, up);
            return true;
        }
    }
}
