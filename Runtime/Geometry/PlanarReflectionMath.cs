using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // The planar-reflection math of the paper (section 3.2.1): the mirror matrix of the water plane (eq. 1)
    // and the oblique near plane that clips everything under the water (eq. 2, after Lengyel).
    //
    // Conventions (Unity's): column vectors (M * v); a plane is Vector4(a, b, c, d) for ax + by + cz + d = 0
    // with a unit normal (a, b, c); camera space is Unity's worldToCameraMatrix space (OpenGL style, the view
    // looks down -z); projection matrices map to clip z in [-w, w] (NDC z = -1 at the near plane).
    internal static class PlanarReflectionMath
    {
        // Plane ax+by+cz+d=0 as Vector4(a,b,c,d) with a unit normal; false for a zero/NaN normal or point
        // (then plane = Vector4.zero, which every other function here treats as "no plane").
        public static bool TryMakePlane(Vector3 point, Vector3 normal, out Vector4 plane)
        {
            if (Finite.Is(point) && Finite.TryNormalize(normal, out Vector3 n))
            {
                float d = -Vector3.Dot(n, point);
                if (Finite.Is(d))
                {
                    plane = new Vector4(n.x, n.y, n.z, d);
                    return true;
                }
            }
            plane = Vector4.zero;
            return false;
        }

        // Positive on the side the normal points to. A plane from TryMakePlane gives world units.
        // NaN in, NaN out: decisions go through IsAbovePlane, which answers false for NaN.
        public static float SignedDistance(Vector4 plane, Vector3 point)
            => plane.x * point.x + plane.y * point.y + plane.z * point.z + plane.w;

        // True when point lies more than epsilon (world units) on the normal's side of the plane; false for
        // NaN. The reflection is only valid for a camera above the water: on or below it, skip the pass.
        public static bool IsAbovePlane(Vector4 plane, Vector3 point, float epsilon)
            => SignedDistance(plane, point) > Finite.Or(epsilon, 0F);

        // True when normal points up (world +y, Unity's up and the AR session's) within toleranceDegrees.
        // A downward normal is not horizontal water: it would mirror the scene upside down. False for NaN/zero.
        public static bool IsHorizontal(Vector3 normal, float toleranceDegrees)
        {
            if (!Finite.TryNormalize(normal, out Vector3 n)) return false;
            float tolerance = Mathf.Clamp(Finite.Or(toleranceDegrees, 0F), 0F, 180F);
            // Compare cosines with a little slack so a tolerance of 0 accepts an exactly vertical normal.
            return n.y >= Mathf.Cos(tolerance * Mathf.Deg2Rad) - 1e-6F;
        }

        // Paper eq. 1: the affine reflection about ax+by+cz+d=0,
        //   | 1-2a^2  -2ab    -2ac    -2ad |
        //   | -2ab    1-2b^2  -2bc    -2bd |
        //   | -2ac    -2bc    1-2c^2  -2cd |
        //   |  0       0       0       1   |
        // The plane is normalised first (the formula needs a unit normal); a zero/NaN plane gives identity.
        public static Matrix4x4 ReflectionMatrix(Vector4 plane)
        {
            if (!Finite.Is(plane)) return Matrix4x4.identity;
            double length = Math.Sqrt((double)plane.x * plane.x + (double)plane.y * plane.y + (double)plane.z * plane.z);
            if (!(length > 1e-6)) return Matrix4x4.identity;
            double a = plane.x / length, b = plane.y / length, c = plane.z / length, d = plane.w / length;

            Matrix4x4 m = Matrix4x4.identity;
            m.m00 = (float)(1.0 - 2.0 * a * a); m.m01 = (float)(-2.0 * a * b); m.m02 = (float)(-2.0 * a * c); m.m03 = (float)(-2.0 * a * d);
            m.m10 = (float)(-2.0 * a * b); m.m11 = (float)(1.0 - 2.0 * b * b); m.m12 = (float)(-2.0 * b * c); m.m13 = (float)(-2.0 * b * d);
            m.m20 = (float)(-2.0 * a * c); m.m21 = (float)(-2.0 * b * c); m.m22 = (float)(1.0 - 2.0 * c * c); m.m23 = (float)(-2.0 * c * d);
            return m;
        }

        // The mirror image of point in the plane (what ReflectionMatrix does to it).
        public static Vector3 ReflectPoint(Vector4 plane, Vector3 point) => ReflectionMatrix(plane).MultiplyPoint3x4(point);

        // The reflection camera's view: the main camera's worldToCameraMatrix applied to the mirrored world.
        // The mirror flips handedness (its determinant has the opposite sign of worldToCamera's), so triangles
        // wind the other way: the caller renders it with inverted culling.
        public static Matrix4x4 ReflectedWorldToCamera(Matrix4x4 worldToCamera, Vector4 plane)
            => worldToCamera * ReflectionMatrix(plane);

        // World plane to camera space (Unity view space, -z forward), moved by clipOffset along its normal.
        // worldToCamera is the reflection camera's (ReflectedWorldToCamera) and normal the water's up: the
        // result's normal points to the side that is kept (the world above the water, as the reflection camera
        // sees it), and for a main camera above the water the camera (origin) lies on its negative side,
        // w = -(camera height + clipOffset) < 0, which is what the oblique projection needs (IsObliqueClipUsable).
        // clipOffset > 0 lifts the clip plane a little so the water's own edge doesn't z-fight (Unity's
        // MirrorReflection and BoatAttack scripts do the same). worldToCamera must be rigid (rotation,
        // translation, optionally the mirror), as Unity's camera matrices are: the normal goes through
        // MultiplyVector. Zero/NaN normal, NaN point or matrix: Vector4.zero ("no plane").
        public static Vector4 CameraSpacePlane(Matrix4x4 worldToCamera, Vector3 point, Vector3 normal, float clipOffset)
        {
            if (!Finite.Is(point) || !Finite.Is(worldToCamera) || !Finite.TryNormalize(normal, out Vector3 n))
                return Vector4.zero;
            Vector3 offsetPoint = point + n * Finite.Or(clipOffset, 0F);
            Vector3 cameraPoint = worldToCamera.MultiplyPoint3x4(offsetPoint);
            if (!Finite.TryNormalize(worldToCamera.MultiplyVector(n), out Vector3 cameraNormal))
                return Vector4.zero;
            float w = -Vector3.Dot(cameraPoint, cameraNormal);
            return Finite.Is(w) ? new Vector4(cameraNormal.x, cameraNormal.y, cameraNormal.z, w) : Vector4.zero;
        }

        // True when ObliqueProjection can use this camera-space plane as the near plane: finite, a non-zero
        // normal, and the camera (the origin) on its negative side by more than MinimumClipDistance
        // (w < -MinimumClipDistance for a unit normal). Otherwise keep the ordinary projection and skip or
        // fall back: the main camera is on or below the water. A positive clipOffset keeps this true for a
        // camera on the water, so callers decide "on or below" with IsAbovePlane on the world plane.
        public static bool IsObliqueClipUsable(Vector4 clipPlaneCameraSpace)
        {
            Vector4 c = clipPlaneCameraSpace;
            if (!Finite.Is(c)) return false;
            float length = Mathf.Sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
            return length > 1e-6F && c.w < -MinimumClipDistance * length;
        }

        // A near plane closer to the camera than this (world units) leaves no depth precision worth having.
        public const float MinimumClipDistance = 1e-5F;

        // Paper eq. 2 (Lengyel, "Oblique View Frustum Depth Projection and Clipping", 2005): replaces the
        // near plane of projection by the camera-space plane c, leaving rows 0, 1 and 3 (so x, y and w, the
        // frustum's sides) unchanged:
        //   q  = M^-1 * (sgn(c.x), sgn(c.y), 1, 1)      the frustum corner opposite the plane (camera space)
        //   c' = c * (2 / dot(c, q))
        //   M.row2 = c' - M.row3
        // Points on c then land on NDC z = -1, points on its positive side inside the frustum get
        // z in (-1, 1], points on its negative side z < -1 (clipped).
        // Unity does not document how the native Camera.CalculateObliqueMatrix(clipPlane) computes its result
        // (only that the camera-space plane becomes the near plane). This is Lengyel's formula as Unity's
        // Standard Assets MirrorReflection script wrote it in C# (projection.inverse * (sgn, sgn, 1, 1), then
        // row 2 = c' - row 3) before scripts switched to the native call, with the same camera-space plane.
        // For the frustum-shaped matrices Unity and AR Foundation produce (row 3 = (0, 0, -1, 0)), q reduces
        // to Lengyel's closed form
        //   q = ((sgn(c.x) + m02) / m00, (sgn(c.y) + m12) / m11, -1, (1 + m22) / m23),
        // which the tests check this against. sgn(0) = 1 here; for those matrices the choice cannot change
        // the result, since q.x (q.y) only meets c.x (c.y) in dot(c, q). That the native function returns the
        // same matrix (to float rounding: this solves for q in double) can only be confirmed in Unity.
        // Requires IsObliqueClipUsable(c): with the camera on the plane's positive side the formula still
        // returns a matrix (as Unity's does) but it keeps the wrong side. A zero/NaN plane, a singular or
        // NaN projection, or a plane that misses the frustum entirely (dot(c, q) = 0) returns projection unchanged.
        public static Matrix4x4 ObliqueProjection(Matrix4x4 projection, Vector4 clipPlaneCameraSpace)
        {
            Vector4 c = clipPlaneCameraSpace;
            if (!Finite.Is(c) || !Finite.Is(projection) || c.x * c.x + c.y * c.y + c.z * c.z <= 1e-12F)
                return projection;
            if (!TrySolve(projection, c.x >= 0F ? 1.0 : -1.0, c.y >= 0F ? 1.0 : -1.0, 1.0, 1.0,
                    out double qx, out double qy, out double qz, out double qw))
                return projection;

            double dot = c.x * qx + c.y * qy + c.z * qz + c.w * qw;
            if (dot == 0.0 || !Finite.Is(dot)) return projection;
            double scale = 2.0 / dot;

            Matrix4x4 result = projection;
            result.m20 = (float)(c.x * scale - projection.m30);
            result.m21 = (float)(c.y * scale - projection.m31);
            result.m22 = (float)(c.z * scale - projection.m32);
            result.m23 = (float)(c.w * scale - projection.m33);
            return Finite.Is(result.GetRow(2)) ? result : projection;
        }

        // Solves M * q = b in double (adjugate over determinant), without allocating; false when M is singular.
        static bool TrySolve(Matrix4x4 m, double b0, double b1, double b2, double b3,
            out double q0, out double q1, out double q2, out double q3)
        {
            double a00 = m.m00, a01 = m.m01, a02 = m.m02, a03 = m.m03;
            double a10 = m.m10, a11 = m.m11, a12 = m.m12, a13 = m.m13;
            double a20 = m.m20, a21 = m.m21, a22 = m.m22, a23 = m.m23;
            double a30 = m.m30, a31 = m.m31, a32 = m.m32, a33 = m.m33;

            // 2x2 minors of rows 0-1 (s) and rows 2-3 (c).
            double s0 = a00 * a11 - a10 * a01, s1 = a00 * a12 - a10 * a02, s2 = a00 * a13 - a10 * a03;
            double s3 = a01 * a12 - a11 * a02, s4 = a01 * a13 - a11 * a03, s5 = a02 * a13 - a12 * a03;
            double c5 = a22 * a33 - a32 * a23, c4 = a21 * a33 - a31 * a23, c3 = a21 * a32 - a31 * a22;
            double c2 = a20 * a33 - a30 * a23, c1 = a20 * a32 - a30 * a22, c0 = a20 * a31 - a30 * a21;

            double det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
            if (det == 0.0 || !Finite.Is(det))
            {
                q0 = q1 = q2 = q3 = 0.0;
                return false;
            }
            double inv = 1.0 / det;

            // Rows of the adjugate times b.
            q0 = ((a11 * c5 - a12 * c4 + a13 * c3) * b0 + (-a01 * c5 + a02 * c4 - a03 * c3) * b1
                + (a31 * s5 - a32 * s4 + a33 * s3) * b2 + (-a21 * s5 + a22 * s4 - a23 * s3) * b3) * inv;
            q1 = ((-a10 * c5 + a12 * c2 - a13 * c1) * b0 + (a00 * c5 - a02 * c2 + a03 * c1) * b1
                + (-a30 * s5 + a32 * s2 - a33 * s1) * b2 + (a20 * s5 - a22 * s2 + a23 * s1) * b3) * inv;
            q2 = ((a10 * c4 - a11 * c2 + a13 * c0) * b0 + (-a00 * c4 + a01 * c2 - a03 * c0) * b1
                + (a30 * s4 - a31 * s2 + a33 * s0) * b2 + (-a20 * s4 + a21 * s2 - a23 * s0) * b3) * inv;
            q3 = ((-a10 * c3 + a11 * c1 - a12 * c0) * b0 + (a00 * c3 - a01 * c1 + a02 * c0) * b1
                + (-a30 * s3 + a31 * s1 - a32 * s0) * b2 + (a20 * s3 - a21 * s1 + a22 * s0) * b3) * inv;
            return Finite.Is(q0) && Finite.Is(q1) && Finite.Is(q2) && Finite.Is(q3);
        }
    }
}
