using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // The paper's background plane on its orbit (section 3.2.1); degenerate input never gives NaN (Tools~/DESIGN.md).
    internal static class BackgroundOrbit
    {
        // Within about 0.06 degrees of vertical the camera's up gives the yaw.
        const float VerticalEpsilon = 1e-3F;

        // The yaw blends from the forward's to the up's down to VerticalEpsilon, so a rolled camera never makes the
        // plane jump.
        const float BlendBelow = 0.0157F;

        // Size never goes below this, so a transform never gets a zero (singular) scale.
        const float SmallestSize = 1e-3F;

        // A far plane kilometres away, seen along the plane, would otherwise ask for a plane kilometres wide.
        public const float MaximumSize = 1000F;

        // The circle must not cut through the water (Figure 11); NaN counts as 0.
        public static float Radius(float requested, Vector2 waterSize)
        {
            float w = Mathf.Abs(Finite.Or(waterSize.x, 0F)), h = Mathf.Abs(Finite.Or(waterSize.y, 0F));
            float halfDiagonal = 0.5F * Mathf.Sqrt(w * w + h * h);
            float r = Mathf.Max(Finite.Or(requested, 0F), Finite.Or(halfDiagonal, 0F));
            return Finite.Is(r) ? Mathf.Max(r, 0F) : 0F;
        }

        // The camera's forward projected on the water; near vertical, its up (straight up: its down). A unit vector.
        public static Vector3 YawForward(Quaternion cameraRotation, Vector3 waterUp)
        {
            Vector3 up = SafeUp(waterUp);
            if (Finite.Is(cameraRotation))
            {
                // Normalize maps a zero quaternion to identity (Unity's and the stand-in's Quaternion.Normalize).
                Quaternion rotation = Quaternion.Normalize(cameraRotation);
                Vector3 forward = rotation * Vector3.forward;
                Vector3 cameraUp = rotation * Vector3.up;
                if (Finite.TryNormalize(forward, out forward) && Finite.TryNormalize(cameraUp, out cameraUp))
                {
                    Vector3 flat = forward - up * Vector3.Dot(forward, up);
                    float horizontal = flat.magnitude;
                    Vector3 yaw = default;
                    bool hasForward = horizontal >= VerticalEpsilon && Finite.TryNormalize(flat, out yaw);
                    if (hasForward && horizontal >= BlendBelow) return yaw;
                    Vector3 flatUp = cameraUp - up * Vector3.Dot(cameraUp, up);
                    if (Vector3.Dot(forward, up) > 0F) flatUp = -flatUp;
                    if (Finite.TryNormalize(flatUp, out Vector3 upYaw))
                    {
                        if (!hasForward) return upYaw;
                        float t = Mathf.SmoothStep(0F, 1F, Mathf.InverseLerp(VerticalEpsilon, BlendBelow, horizontal));
                        float angle = Vector3.SignedAngle(upYaw, yaw, up);
                        Vector3 blended = Quaternion.AngleAxis(angle * t, up) * upYaw;
                        if (Finite.TryNormalize(blended - up * Vector3.Dot(blended, up), out blended)) return blended;
                    }
                    if (hasForward) return yaw;
                }
            }
            return AnyPerpendicular(up);
        }

        // A Unity Quad shows its local -z: here towards the water and the camera.
        public static Pose PlanePose(Vector3 waterCentre, Vector3 waterUp, float radius, float height, Quaternion cameraRotation)
        {
            Vector3 up = SafeUp(waterUp);
            Vector3 forward = YawForward(cameraRotation, up);
            Vector3 centre = Finite.Or(waterCentre, Vector3.zero);
            float r = Mathf.Max(Finite.Or(radius, 0F), 0F);
            float y = Finite.Or(height, 0F);
            Vector3 position = centre + forward * r + up * y;
            if (!Finite.Is(position)) position = centre;
            return new Pose(position, Quaternion.LookRotation(forward, up));
        }

        // The bounding box of the camera's view volume cut by the plane, so a pitched mirrored camera sees no black
        // corners.
        public static Vector2 PlaneSize(Pose planePose, Matrix4x4 viewerWorldToCamera, Matrix4x4 projection, float minimumSize)
        {
            Pose pose = SafePose(planePose);
            float minimum = Mathf.Clamp(Finite.Or(minimumSize, 0F), SmallestSize, MaximumSize);
            Span<Vector3> corners = stackalloc Vector3[8];
            if (!TryFrustumCorners(viewerWorldToCamera, projection, corners)) return new Vector2(minimum, minimum);

            Vector3 normal = pose.rotation * Vector3.forward, right = pose.rotation * Vector3.right, up = pose.rotation * Vector3.up;
            Span<float> distance = stackalloc float[8];
            for (int i = 0; i < 8; i++) distance[i] = Vector3.Dot(corners[i] - pose.position, normal);

            // Corner i has NDC x, y, z = bits 0, 1, 2 of i; an edge joins corners one bit apart, each visited once.
            float halfWidth = 0F, halfHeight = 0F;
            bool reaches = false;
            for (int i = 0; i < 8; i++)
            {
                for (int bit = 1; bit < 8; bit <<= 1)
                {
                    if ((i & bit) != 0) continue;
                    int j = i | bit;
                    float a = distance[i], b = distance[j];
                    if ((a > 0F && b > 0F) || (a < 0F && b < 0F)) continue;
                    Vector3 hit = a == b ? corners[i] : corners[i] + (corners[j] - corners[i]) * (a / (a - b));
                    Vector3 local = hit - pose.position;
                    halfWidth = Mathf.Max(halfWidth, Mathf.Abs(Vector3.Dot(local, right)));
                    halfHeight = Mathf.Max(halfHeight, Mathf.Abs(Vector3.Dot(local, up)));
                    reaches = true;
                }
            }
            if (!reaches) return new Vector2(minimum, minimum);
            return new Vector2(Cover(2F * halfWidth, minimum), Cover(2F * halfHeight, minimum));
        }

        // As seen by the planar tier's reflection camera; the analytic tier gets the same, so both map the image alike.
        public static Vector2 ReflectedPlaneSize(Pose planePose, Matrix4x4 cameraWorldToCamera, Matrix4x4 projection, Vector4 waterPlane, float minimumSize)
        {
            bool hasWater = waterPlane.x != 0F || waterPlane.y != 0F || waterPlane.z != 0F;
            Matrix4x4 viewer = hasWater ? PlanarReflectionMath.ReflectedWorldToCamera(cameraWorldToCamera, waterPlane) : cameraWorldToCamera;
            return PlaneSize(planePose, viewer, projection, minimumSize);
        }

        // The quad's UV layout as two world covectors: the camera image upright and unmirrored from the camera; never
        // NaN.
        public static void PlaneUVMapping(Pose planePose, Vector2 planeSize, out Vector4 u, out Vector4 v)
        {
            Pose pose = SafePose(planePose);
            u = UVAxis(pose.position, pose.rotation * Vector3.right, planeSize.x);
            v = UVAxis(pose.position, pose.rotation * Vector3.up, planeSize.y);
        }

        // n = -yawForward points towards the camera, as the water's _BackgroundPlane expects.
        public static Vector4 AnalyticPlane(Pose planePose)
        {
            Pose pose = SafePose(planePose);
            if (!Finite.TryNormalize(pose.rotation * Vector3.back, out Vector3 n)) n = Vector3.back;
            return new Vector4(n.x, n.y, n.z, -Vector3.Dot(n, pose.position));
        }

        static Vector3 SafeUp(Vector3 waterUp) => Finite.TryNormalize(waterUp, out Vector3 up) ? up : Vector3.up;

        static Pose SafePose(Pose pose)
            => Finite.Is(pose.position) && Finite.Is(pose.rotation) && Quaternion.Dot(pose.rotation, pose.rotation) > 1e-12F
                ? new Pose(pose.position, Quaternion.Normalize(pose.rotation)) : Pose.identity;

        // World forward (or right, for water facing along z) flattened onto the water: a fixed fallback yaw.
        static Vector3 AnyPerpendicular(Vector3 up)
        {
            Vector3 flat = Vector3.forward - up * Vector3.Dot(Vector3.forward, up);
            if (flat.magnitude < 0.1F) flat = Vector3.right - up * Vector3.Dot(Vector3.right, up);
            return flat.normalized;
        }

        // An overflowing offset falls back to the origin, so the covector stays finite.
        static Vector4 UVAxis(Vector3 centre, Vector3 axis, float size)
        {
            float s = float.IsNaN(size) ? SmallestSize : size;
            if (Mathf.Abs(s) < SmallestSize) s = s < 0F ? -SmallestSize : SmallestSize;
            Vector3 scaled = axis / s;
            float offset = 0.5F - Vector3.Dot(centre, scaled);
            return new Vector4(scaled.x, scaled.y, scaled.z, Finite.Is(offset) ? offset : 0.5F);
        }

        static float Cover(float size, float minimum)
        {
            if (!Finite.Is(size)) return MaximumSize;
            return Mathf.Clamp(size, minimum, MaximumSize);
        }

        // Corner i at NDC ((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? far : near); false for singular matrices.
        static bool TryFrustumCorners(Matrix4x4 worldToCamera, Matrix4x4 projection, Span<Vector3> corners)
        {
            if (!Finite.Is(worldToCamera) || !Finite.Is(projection)) return false;
            // Inverted apart: the view is rigid (well conditioned), the projection holds near and far.
            Matrix4x4 cameraToWorld = worldToCamera.inverse, clipToCamera = projection.inverse;
            if (!Finite.Is(cameraToWorld) || !Finite.Is(clipToCamera) || cameraToWorld.Equals(Matrix4x4.zero) || clipToCamera.Equals(Matrix4x4.zero))
                return false;
            for (int i = 0; i < 8; i++)
            {
                var ndc = new Vector4((i & 1) != 0 ? 1F : -1F, (i & 2) != 0 ? 1F : -1F, (i & 4) != 0 ? 1F : -1F, 1F);
                Vector4 p = clipToCamera * ndc;
                if (!(Mathf.Abs(p.w) > 1e-20F)) return false;
                Vector3 corner = cameraToWorld.MultiplyPoint(new Vector3(p.x / p.w, p.y / p.w, p.z / p.w));
                if (!Finite.Is(corner)) return false;
                corners[i] = corner;
            }
            return true;
        }
    }
}
