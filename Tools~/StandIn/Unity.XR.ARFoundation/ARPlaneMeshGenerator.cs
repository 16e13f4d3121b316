using System;
using System.Collections.Generic;

namespace UnityEngine.XR.ARFoundation
{
    // AR Foundation 6.0.8's ARPlaneMeshGenerator.TryGenerateMesh (ear clipping of the boundary polygon, plane space
    // x/z at y = 0, normals up, UVs the vertices' x and z), over an array: Unity's takes a NativeArray, which the
    // stand-in does not declare, so this one is internal.
    internal static class ARPlaneMeshGenerator
    {
        static readonly List<Vector3> s_Vertices = new List<Vector3>();
        static readonly List<int> s_TriangleIndices = new List<int>();
        static readonly LinkedList<int> s_UnusedVertices = new LinkedList<int>();
        static readonly HashSet<int> s_ReflexVertices = new HashSet<int>();

        internal static bool TryGenerateMesh(Mesh mesh, Vector2[] boundaryVertices)
        {
            if (mesh == null)
                throw new ArgumentNullException(nameof(mesh));
            if (boundaryVertices == null || boundaryVertices.Length < 3)
                return false;

            s_Vertices.Clear();
            s_TriangleIndices.Clear();
            s_UnusedVertices.Clear();
            s_ReflexVertices.Clear();

            int numVertices = boundaryVertices.Length;
            for (int i = 0; i < numVertices; i += 1)
            {
                s_UnusedVertices.AddLast(i);
                s_Vertices.Add(new Vector3(boundaryVertices[i].x, 0f, boundaryVertices[i].y));
                int nextIndex = (i + 1) % numVertices;
                int previousIndex = (i < 1 ? numVertices : i) - 1;
                if (IsVertexReflex(To3(boundaryVertices[i]), To3(boundaryVertices[nextIndex]), To3(boundaryVertices[previousIndex])))
                    s_ReflexVertices.Add(i);
            }
            Triangulate();

            var normals = new Vector3[s_Vertices.Count];
            var uvs = new Vector2[s_Vertices.Count];
            for (int i = 0; i < normals.Length; i++)
            {
                normals[i] = Vector3.up;
                uvs[i] = new Vector2(s_Vertices[i].x, s_Vertices[i].z);
            }
            mesh.triangles = new int[0];
            mesh.vertices = s_Vertices.ToArray();
            mesh.triangles = s_TriangleIndices.ToArray();
            mesh.normals = normals;
            mesh.uv = uvs;
            return true;
        }

        static Vector3 To3(Vector2 v) => new Vector3(v.x, 0f, v.y);

        static bool IsVertexReflex(Vector3 vertex, Vector3 nextVertex, Vector3 previousVertex)
            => Determinant(nextVertex - vertex, previousVertex - vertex) >= 0;

        static void Triangulate()
        {
            LinkedListNode<int> current = s_UnusedVertices.Last;
            while (s_UnusedVertices.Count > 2)
            {
                current = Next(current);
                LinkedListNode<int> next = Next(current);
                LinkedListNode<int> previous = Previous(current);

                if (s_ReflexVertices.Contains(current.Value))
                    continue;
                if (IsAnyReflexVertexInsideTriangle(current.Value, next.Value, previous.Value))
                    continue;

                s_TriangleIndices.Add(current.Value);
                s_TriangleIndices.Add(next.Value);
                s_TriangleIndices.Add(previous.Value);
                s_UnusedVertices.Remove(current);

                UpdateReflexVertex(next);
                UpdateReflexVertex(previous);
            }
        }

        static bool IsAnyReflexVertexInsideTriangle(int currentIndex, int nextIndex, int previousIndex)
        {
            foreach (int index in s_ReflexVertices)
            {
                if (index == nextIndex || index == previousIndex)
                    continue;
                bool a = Determinant(s_Vertices[nextIndex] - s_Vertices[currentIndex], s_Vertices[index] - s_Vertices[currentIndex]) < 0;
                bool b = Determinant(s_Vertices[previousIndex] - s_Vertices[nextIndex], s_Vertices[index] - s_Vertices[nextIndex]) < 0;
                bool c = Determinant(s_Vertices[currentIndex] - s_Vertices[previousIndex], s_Vertices[index] - s_Vertices[previousIndex]) < 0;
                if (a == b && a == c)
                    return true;
            }
            return false;
        }

        static void UpdateReflexVertex(LinkedListNode<int> node)
        {
            if (!s_ReflexVertices.Contains(node.Value))
                return;
            if (IsVertexReflex(s_Vertices[node.Value], s_Vertices[Next(node).Value], s_Vertices[Previous(node).Value]))
                return;
            s_ReflexVertices.Remove(node.Value);
        }

        static LinkedListNode<int> Next(LinkedListNode<int> node) => node.Next ?? s_UnusedVertices.First;

        static LinkedListNode<int> Previous(LinkedListNode<int> node) => node.Previous ?? s_UnusedVertices.Last;

        static float Determinant(Vector3 a, Vector3 b) => a.x * b.z - a.z * b.x;
    }
}
