using SailingPlus.ARWater.Tools.Images;
using ColorSpace = SailingPlus.ARWater.Tools.Preview.Scene.ColorSpace;
using UnityEngine;
using UnityEngine.XR.ARFoundation;
using Object = UnityEngine.Object;

namespace SailingPlus.ARWater.Tools.Preview
{
    // The AR planes the live scene shows (preview --play): each active ARPlaneMeshVisualizer with its MeshRenderer
    // enabled, its mesh (the boundary AR Foundation triangulated) drawn over the frame in its material's _BaseColor,
    // alpha-blended in linear light as a transparent material over the camera image. Not URP Lit's shading; nothing
    // occludes it (no depth is written for the camera image without occlusion, and the planes show only before the
    // water, and its boats, are placed).
    public static class PlaneOverlay
    {
        static readonly int s_BaseColor = Shader.PropertyToID("_BaseColor");

        // Draws the planes into frame (rows top to bottom, sRGB values) as the live camera sees them; returns how many
        // pixels they covered.
        public static int Draw(Image frame, Camera camera)
        {
            int covered = 0;
            foreach (ARPlaneMeshVisualizer visualizer in Object.FindObjectsByType<ARPlaneMeshVisualizer>(FindObjectsSortMode.None))
            {
                if (!visualizer.TryGetComponent(out MeshRenderer renderer) || !renderer.enabled || renderer.sharedMaterial == null) continue;
                if (!visualizer.TryGetComponent(out MeshFilter filter) || filter.sharedMesh == null) continue;
                Vector3[] vertices = filter.sharedMesh.vertices;
                int[] triangles = filter.sharedMesh.triangles;
                if (triangles.Length == 0) continue;
                Color colour = renderer.sharedMaterial.GetColor(s_BaseColor).linear;
                Transform t = visualizer.transform;
                for (int y = 0; y < frame.Height; y++)
                    for (int x = 0; x < frame.Width; x++)
                    {
                        // Screen coordinates: origin bottom left, pixel centres.
                        Ray ray = camera.ScreenPointToRay(new Vector3(x + 0.5f, frame.Height - (y + 0.5f), 0f));
                        Vector3 o = t.InverseTransformPoint(ray.origin), d = t.InverseTransformDirection(ray.direction);
                        if (Mathf.Abs(d.y) < 1e-6f) continue;
                        float s = -o.y / d.y;
                        if (s <= 0f) continue;
                        var p = new Vector2(o.x + d.x * s, o.z + d.z * s);
                        if (!Inside(p, vertices, triangles)) continue;
                        Blend(frame, x, y, colour);
                        covered++;
                    }
            }
            return covered;
        }

        static bool Inside(Vector2 p, Vector3[] vertices, int[] triangles)
        {
            for (int i = 0; i + 2 < triangles.Length; i += 3)
            {
                Vector3 a = vertices[triangles[i]], b = vertices[triangles[i + 1]], c = vertices[triangles[i + 2]];
                float d1 = Edge(p, a, b), d2 = Edge(p, b, c), d3 = Edge(p, c, a);
                bool negative = d1 < 0f || d2 < 0f || d3 < 0f, positive = d1 > 0f || d2 > 0f || d3 > 0f;
                if (!(negative && positive)) return true;
            }
            return false;
        }

        static float Edge(Vector2 p, Vector3 a, Vector3 b) => (b.x - a.x) * (p.y - a.z) - (b.z - a.z) * (p.x - a.x);

        static void Blend(Image frame, int x, int y, Color colour)
        {
            int i = frame.IndexOf(x, y);
            float[] px = frame.Pixels;
            px[i] = ColorSpace.LinearToSrgb(ColorSpace.SrgbToLinear(px[i]) * (1f - colour.a) + colour.r * colour.a);
            px[i + 1] = ColorSpace.LinearToSrgb(ColorSpace.SrgbToLinear(px[i + 1]) * (1f - colour.a) + colour.g * colour.a);
            px[i + 2] = ColorSpace.LinearToSrgb(ColorSpace.SrgbToLinear(px[i + 2]) * (1f - colour.a) + colour.b * colour.a);
        }
    }
}
