using UnityEngine;

namespace SailingPlus.ARWater
{
    // The single quads the package draws: the water and caustics planes (horizontal) and the background plane
    // (vertical, a Unity Quad). Pure arrays, so the geometry is tested headless; Apply writes them to a Mesh.
    internal struct QuadMeshData
    {
        public Vector3[] vertices;
        public Vector3[] normals;
        public Vector4[] tangents;
        public Vector2[] uv;
        public int[] triangles;
    }

    internal static class QuadMesh
    {
        // tangent.w = -1: the bitangent points along +v, as on Unity's built-in Quad.
        // Horizontal quad in the local XZ plane, centred, facing +Y; uv (0,0) at (-x/2, -z/2), u along +X, v along +Z.
        public static QuadMeshData Horizontal(Vector2 size)
        {
            float hx = size.x * 0.5f, hz = size.y * 0.5f;
            return new QuadMeshData
            {
                vertices = new[] { new Vector3(-hx, 0f, -hz), new Vector3(-hx, 0f, hz), new Vector3(hx, 0f, hz), new Vector3(hx, 0f, -hz) },
                normals = new[] { Vector3.up, Vector3.up, Vector3.up, Vector3.up },
                tangents = new[] { new Vector4(1f, 0f, 0f, -1f), new Vector4(1f, 0f, 0f, -1f), new Vector4(1f, 0f, 0f, -1f), new Vector4(1f, 0f, 0f, -1f) },
                uv = new[] { new Vector2(0f, 0f), new Vector2(0f, 1f), new Vector2(1f, 1f), new Vector2(1f, 0f) },
                // Clockwise seen from +Y: Unity's front faces.
                triangles = new[] { 0, 1, 2, 0, 2, 3 },
            };
        }

        // Unit quad in the local XY plane, centred, seen from -Z (like Unity's built-in Quad); scaled by the transform.
        public static QuadMeshData Vertical()
        {
            var back = new Vector3(0f, 0f, -1f);
            return new QuadMeshData
            {
                vertices = new[] { new Vector3(-0.5f, -0.5f, 0f), new Vector3(-0.5f, 0.5f, 0f), new Vector3(0.5f, 0.5f, 0f), new Vector3(0.5f, -0.5f, 0f) },
                normals = new[] { back, back, back, back },
                tangents = new[] { new Vector4(1f, 0f, 0f, -1f), new Vector4(1f, 0f, 0f, -1f), new Vector4(1f, 0f, 0f, -1f), new Vector4(1f, 0f, 0f, -1f) },
                uv = new[] { new Vector2(0f, 0f), new Vector2(0f, 1f), new Vector2(1f, 1f), new Vector2(1f, 0f) },
                // Clockwise seen from -Z.
                triangles = new[] { 0, 1, 2, 0, 2, 3 },
            };
        }

        public static Mesh Create(string name, QuadMeshData data)
        {
            var mesh = new Mesh { name = name, hideFlags = HideFlags.HideAndDontSave };
            Apply(mesh, data);
            return mesh;
        }

        public static void Apply(Mesh mesh, QuadMeshData data)
        {
            mesh.vertices = data.vertices;
            mesh.normals = data.normals;
            mesh.tangents = data.tangents;
            mesh.uv = data.uv;
            mesh.triangles = data.triangles;
            mesh.RecalculateBounds();
        }
    }
}
