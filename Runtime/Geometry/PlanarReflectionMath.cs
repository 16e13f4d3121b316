using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // The paper's mirror matrix (eq. 1) and oblique near plane (eq. 2); conventions and derivations: Tools~/DESIGN.md.
    internal static class PlanarReflectionMath
    {
        // Plane (a, b, c, d) with a unit normal; false, and Vector4.zero ("no plane"), for a zero or NaN normal or
        // point.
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

        // Positive on the normal's side; NaN in, NaN out (decisions go through IsAbovePlane).
        public static float SignedDistance(Vector4 plane, Vector3 point)
            => plane.x * point.x + plane.y * point.y + plane.z * point.z + plane.w;

        // The reflection is valid only for a camera above the water; false for NaN.
        public static bool IsAbovePlane(Vector4 plane, Vector3 point, float epsilon)
            => SignedDistance(plane, point) > Finite.Or(epsilon, 0F);

        // A downward normal would mirror the scene upside down; false for NaN or zero.
        public static bool IsHorizontal(Vector3 normal, float toleranceDegrees)
        {
            if (!Finite.TryNormalize(normal, out Vector3 n)) return false;
            float tolerance = Mathf.Clamp(Finite.Or(toleranceDegrees, 0F), 0F, 180F);
            // Compare cosines with a little slack so a tolerance of 0 accepts an exactly vertical normal.
            return n.y >= Mathf.Cos(tolerance * Mathf.Deg2Rad) - 1e-6F;
        }

        // Paper eq. 1 on the normalised plane; a zero or NaN plane gives identity.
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

        // The mirror flips handedness: the caller renders with inverted culling.
        public static Matrix4x4 ReflectedWorldToCamera(Matrix4x4 worldToCamera, Vector4 plane)
            => worldToCamera * ReflectionMatrix(plane);

        // Camera-space plane lifted by clipOffset (against z-fighting at the water's edge); Vector4.zero for bad input.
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

        // The camera (origin) must lie on the plane's negative side by more than MinimumClipDistance.
        public static bool IsObliqueClipUsable(Vector4 clipPlaneCameraSpace)
        {
            Vector4 c = clipPlaneCameraSpace;
            if (!Finite.Is(c)) return false;
            float length = Mathf.Sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
            return length > 1e-6F && c.w < -MinimumClipDistance * length;
        }

        // A near plane closer to the camera than this (world units) leaves no depth precision worth having.
        public const float MinimumClipDistance = 1e-5F;

        // Paper eq. 2 (Lengyel 2005, as Unity's Standard Assets MirrorReflection wrote it); equality with
        // Camera.CalculateObliqueMatrix is checked only in Unity. Bad input returns projection unchanged.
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
