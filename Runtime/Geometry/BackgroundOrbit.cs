using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // The background plane of the paper's AR reflections (section 3.2.1, Figures 11 and 12): a quad showing
    // the camera image that moves on a circle around the water, turned only by the camera's yaw, so that it
    // always faces the camera but never sinks into the water or bobs up and down with the camera's height.
    //
    // Degenerate input never gives NaN: a zero/NaN waterUp is taken as world up (Vector3.up), a NaN centre as
    // the origin, a NaN/negative radius as 0, a NaN height as 0 (a negative one lowers the plane's centre under
    // the water's), a NaN or zero rotation as facing world forward projected on the water, a NaN pose as
    // Pose.identity.
    internal static class BackgroundOrbit
    {
        // Below this horizontal length of the camera's forward (cos of the pitch) the camera counts as looking
        // straight down or up, and its up vector gives the yaw: within about 0.06 degrees of vertical.
        const float VerticalEpsilon = 1e-3F;

        // From here (0.9 degrees from vertical) down to VerticalEpsilon the yaw turns smoothly from the forward's
        // direction to the up vector's, so a rolled camera passing the vertical never makes the plane jump.
        const float BlendBelow = 0.0157F;

        // Size never goes below this, so a transform never gets a zero (singular) scale.
        const float SmallestSize = 1e-3F;

        // PlaneSize never goes above this, world units: a camera whose far plane lies kilometres away and that
        // looks almost along the plane would otherwise ask for a plane kilometres wide.
        public const float MaximumSize = 1000F;

        // max(requested, diagonal / 2): the circle must not cut through the water (Figure 11).
        // Sizes are taken by absolute value; NaN counts as 0. The result is finite and >= 0.
        public static float Radius(float requested, Vector2 waterSize)
        {
            float w = Mathf.Abs(Finite.Or(waterSize.x, 0F)), h = Mathf.Abs(Finite.Or(waterSize.y, 0F));
            float halfDiagonal = 0.5F * Mathf.Sqrt(w * w + h * h);
            float r = Mathf.Max(Finite.Or(requested, 0F), Finite.Or(halfDiagonal, 0F));
            return Finite.Is(r) ? Mathf.Max(r, 0F) : 0F;
        }

        // Yaw-only direction from the camera's rotation (falls back to the camera's up when looking straight down).
        // The camera's forward projected on the water plane, normalised: pitch and roll don't change it. Within
        // VerticalEpsilon of straight down the camera's up gives it (the top of the screen points "ahead"),
        // straight up its down. Always a unit vector perpendicular to waterUp.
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

        // Pose of the plane: centre = waterCentre + yawForward * radius + waterUp * height,
        // rotation = LookRotation(yawForward, waterUp) (a Unity Quad then faces the camera).
        // The Quad's visible side is its local -z, here -yawForward: towards the water and the camera.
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

        // Width/height that cover what a camera sees of the plane: the bounding box, about the plane's centre, of
        // the section of the camera's view volume with the plane's vertical plane. The pose is not touched (centre
        // on the orbit, fixed height, yaw only), so the size must carry the camera's pitch: a mirrored camera
        // looking up sees the plane high and wide at its top corners, where a size from the perpendicular
        // distance alone left black patches in _ReflectionTex.
        // The view volume is the frustum of `projection` (Camera.projectionMatrix, OpenGL convention, off-centre
        // allowed) through `viewerWorldToCamera`, from its near to its far plane; its section is the convex
        // polygon where the frustum's 12 edges cross the plane. For the planar tier pass the reflection camera's
        // view (PlanarReflectionMath.ReflectedWorldToCamera of the main camera's) and the main camera's projection
        // (the oblique one only moves the near plane). Rays parallel to the plane or running away from it never
        // reach it, and those close to parallel reach it far away: the far plane bounds what the camera can see,
        // and MaximumSize bounds a far plane at any distance.
        // Bad input never gives NaN: non-finite matrices, ones Unity cannot invert, or a view that does not reach
        // the plane give the minimum; minimumSize NaN/< 0 counts as 0. Both sizes are finite and within
        // [max(minimumSize, 0.001), MaximumSize].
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

        // PlaneSize as BackgroundPlane sizes its quad for a camera: seen by the planar tier's reflection camera, i.e.
        // the camera's view mirrored about the water (PlanarReflectionMath.ReflectedWorldToCamera), with the camera's
        // own projection (Camera.projectionMatrix; the oblique one only moves the near plane). A zero waterPlane
        // (no water plane) takes the camera's own view. PlanarReflection gives the analytic tier the same size, so
        // both tiers map the camera image onto the same rectangle.
        public static Vector2 ReflectedPlaneSize(Pose planePose, Matrix4x4 cameraWorldToCamera, Matrix4x4 projection, Vector4 waterPlane, float minimumSize)
        {
            bool hasWater = waterPlane.x != 0F || waterPlane.y != 0F || waterPlane.z != 0F;
            Matrix4x4 viewer = hasWater ? PlanarReflectionMath.ReflectedWorldToCamera(cameraWorldToCamera, waterPlane) : cameraWorldToCamera;
            return PlaneSize(planePose, viewer, projection, minimumSize);
        }

        // The UV layout of the background quad (QuadMesh.Vertical, a Unity Quad: uv (0,0) at local (-0.5, -0.5),
        // u along local +x, v along local +y) posed at planePose and scaled by planeSize, as two world-space
        // covectors: uv = (dot(p, u.xyz) + u.w, dot(p, v.xyz) + v.w) for a point p on the plane. Seen from the
        // camera (the Quad's -z side) u runs left to right and v bottom to top, so the camera image stands upright
        // on it, unmirrored. The analytic tier looks the camera image up with it where its ray meets the plane.
        // Never NaN: a NaN pose is Pose.identity, a NaN size or one below 0.001 in magnitude counts as 0.001 (a
        // negative size mirrors that axis, as a negative scale mirrors the quad; an infinite one maps every point
        // to 0.5 on that axis).
        public static void PlaneUVMapping(Pose planePose, Vector2 planeSize, out Vector4 u, out Vector4 v)
        {
            Pose pose = SafePose(planePose);
            u = UVAxis(pose.position, pose.rotation * Vector3.right, planeSize.x);
            v = UVAxis(pose.position, pose.rotation * Vector3.up, planeSize.y);
        }

        // The analytic tier's plane: (n, d) with n = -yawForward, through the plane's centre.
        // n points towards the camera (the side the Quad shows), as the water's _BackgroundPlane expects.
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

        // 0.5 at the centre, 0 and 1 half a size to either side along the axis; a centre so far out that the
        // offset overflows falls back to the origin, so the covector stays finite.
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

        // The frustum's corners in world space, corner i at NDC ((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? far : near).
        // False for non-finite or singular matrices and for a projection that maps a corner to infinity.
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
