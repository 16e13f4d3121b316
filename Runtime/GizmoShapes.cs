using UnityEngine;

namespace SailingPlus.ARWater
{
    // Points of the shapes the components draw as gizmos (pure, so the shapes are tested headless).
    internal static class GizmoShapes
    {
        public const int CircleSegments = 64;

        // Point i of n on the circle of `radius` around `center` in the plane of normal `up`.
        public static Vector3 CirclePoint(Vector3 center, Vector3 up, float radius, int i, int n)
        {
            Vector3 normal = up.sqrMagnitude > 1e-12f ? up.normalized : Vector3.up;
            Vector3 axis = Mathf.Abs(normal.y) < 0.99f ? Vector3.Cross(normal, Vector3.up).normalized : Vector3.Cross(normal, Vector3.right).normalized;
            Vector3 other = Vector3.Cross(normal, axis);
            float angle = 2f * Mathf.PI * i / n;
            return center + (axis * Mathf.Cos(angle) + other * Mathf.Sin(angle)) * radius;
        }

        public static void DrawCircle(Vector3 center, Vector3 up, float radius)
        {
            Vector3 previous = CirclePoint(center, up, radius, 0, CircleSegments);
            for (int i = 1; i <= CircleSegments; i++)
            {
                Vector3 next = CirclePoint(center, up, radius, i, CircleSegments);
                Gizmos.DrawLine(previous, next);
                previous = next;
            }
        }

        public static void DrawQuad(Vector3 c0, Vector3 c1, Vector3 c2, Vector3 c3)
        {
            Gizmos.DrawLine(c0, c1);
            Gizmos.DrawLine(c1, c2);
            Gizmos.DrawLine(c2, c3);
            Gizmos.DrawLine(c3, c0);
        }
    }
}
