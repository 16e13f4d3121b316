using System.Collections.Generic;
using UnityEngine.Emulation;

namespace UnityEngine
{
    // A material's property sheet: it starts with its shader's Properties defaults (textures unset), and keeps
    // values set for names the shader lacks too, as Unity's does. HasProperty answers for the shader's properties.
    public class Material : Object
    {
        Shader m_Shader;
        internal readonly Dictionary<int, float> m_Floats = new Dictionary<int, float>();
        internal readonly Dictionary<int, Vector4> m_Vectors = new Dictionary<int, Vector4>();
        internal readonly Dictionary<int, Texture> m_Textures = new Dictionary<int, Texture>();
        internal readonly Dictionary<int, Matrix4x4> m_Matrices = new Dictionary<int, Matrix4x4>();
        internal readonly Dictionary<int, (Vector2 scale, Vector2 offset)> m_TextureST = new Dictionary<int, (Vector2, Vector2)>();
        internal readonly Dictionary<int, Vector4[]> m_VectorArrays = new Dictionary<int, Vector4[]>();
        internal readonly SortedSet<string> m_Keywords = new SortedSet<string>(System.StringComparer.Ordinal);
        int m_RenderQueue = -1;

        public Material(Shader shader)
        {
            m_Shader = shader;
            if (shader == null)
            {
                Debug.LogError("Creating a material with a null shader");
                return;
            }
            foreach (KeyValuePair<int, ShaderProperty> p in shader.m_Properties)
            {
                if (p.Value.kind == ShaderPropertyKind.Texture) continue;
                if (p.Value.kind == ShaderPropertyKind.Color || p.Value.kind == ShaderPropertyKind.Vector) m_Vectors[p.Key] = p.Value.defaultValue;
                else m_Floats[p.Key] = p.Value.defaultValue.x;
            }
        }

        public Material(Material source)
        {
            m_Shader = source.m_Shader;
            CopyPropertiesFromMaterial(source);
            name = source.name;
        }

        public Shader shader
        {
            get => m_Shader;
            set => m_Shader = value;
        }

        public int renderQueue
        {
            get => m_RenderQueue >= 0 ? m_RenderQueue : (m_Shader != null ? m_Shader.m_RenderQueue : 2000);
            set => m_RenderQueue = value;
        }

        public void CopyPropertiesFromMaterial(Material mat)
        {
            Copy(mat.m_Floats, m_Floats);
            Copy(mat.m_Vectors, m_Vectors);
            Copy(mat.m_Textures, m_Textures);
            Copy(mat.m_Matrices, m_Matrices);
            Copy(mat.m_TextureST, m_TextureST);
            Copy(mat.m_VectorArrays, m_VectorArrays);
            m_Keywords.Clear();
            m_Keywords.UnionWith(mat.m_Keywords);
            m_RenderQueue = mat.m_RenderQueue;
        }

        static void Copy<T>(Dictionary<int, T> from, Dictionary<int, T> to)
        {
            to.Clear();
            foreach (KeyValuePair<int, T> p in from) to[p.Key] = p.Value;
        }

        public bool HasProperty(int nameID) => m_Shader != null && m_Shader.m_Properties.ContainsKey(nameID);
        public bool HasProperty(string name) => HasProperty(Shader.PropertyToID(name));

        public void SetTexture(int nameID, Texture value) => m_Textures[nameID] = value;
        public void SetTexture(string name, Texture value) => SetTexture(Shader.PropertyToID(name), value);
        public Texture GetTexture(int nameID) => m_Textures.TryGetValue(nameID, out Texture t) ? t : null;
        public Texture GetTexture(string name) => GetTexture(Shader.PropertyToID(name));

        public void SetVector(int nameID, Vector4 value) => m_Vectors[nameID] = value;
        public void SetVector(string name, Vector4 value) => SetVector(Shader.PropertyToID(name), value);
        public Vector4 GetVector(int nameID) => m_Vectors.TryGetValue(nameID, out Vector4 v) ? v : Vector4.zero;
        public Vector4 GetVector(string name) => GetVector(Shader.PropertyToID(name));
        public void SetColor(int nameID, Color value) => m_Vectors[nameID] = new Vector4(value.r, value.g, value.b, value.a);
        public void SetColor(string name, Color value) => SetColor(Shader.PropertyToID(name), value);

        public Color GetColor(int nameID)
        {
            Vector4 v = GetVector(nameID);
            return new Color(v.x, v.y, v.z, v.w);
        }

        // An unset matrix reads zero, as an unset vector does (the emulation's choice: the Scripting Reference is silent).
        public void SetMatrix(int nameID, Matrix4x4 value) => m_Matrices[nameID] = value;
        public Matrix4x4 GetMatrix(int nameID) => m_Matrices.TryGetValue(nameID, out Matrix4x4 m) ? m : Matrix4x4.zero;

        // Unity's documentation of SetVectorArray: the array's size is fixed by its first use on the material; a longer
        // array later is cut to that size (with an error), a shorter one fills only the first elements. The values are
        // copied.
        public void SetVectorArray(int nameID, Vector4[] values)
        {
            if (values == null || values.Length == 0) { Debug.LogError("Material.SetVectorArray: empty array"); return; }
            if (m_VectorArrays.TryGetValue(nameID, out Vector4[] existing))
            {
                if (values.Length > existing.Length)
                    Debug.LogError("Property (" + nameID + ") exceeds previous array size (" + existing.Length + " vs " + values.Length + "). Cap to previous size. Restart Unity to recreate the arrays.");
                System.Array.Copy(values, existing, System.Math.Min(values.Length, existing.Length));
                return;
            }
            m_VectorArrays[nameID] = (Vector4[])values.Clone();
        }

        public void SetVectorArray(string name, Vector4[] values) => SetVectorArray(Shader.PropertyToID(name), values);

        public Vector4[] GetVectorArray(int nameID) => m_VectorArrays.TryGetValue(nameID, out Vector4[] v) ? (Vector4[])v.Clone() : null;

        public void SetFloat(int nameID, float value) => m_Floats[nameID] = value;
        public void SetFloat(string name, float value) => SetFloat(Shader.PropertyToID(name), value);
        public float GetFloat(int nameID) => m_Floats.TryGetValue(nameID, out float f) ? f : 0f;
        public float GetFloat(string name) => GetFloat(Shader.PropertyToID(name));
        public void SetInt(int nameID, int value) => SetFloat(nameID, value);
        public int GetInt(int nameID) => (int)GetFloat(nameID);

        public void EnableKeyword(string keyword) => m_Keywords.Add(keyword);
        public void DisableKeyword(string keyword) => m_Keywords.Remove(keyword);
        public bool IsKeywordEnabled(string keyword) => m_Keywords.Contains(keyword);

        public string[] shaderKeywords
        {
            get
            {
                var keywords = new string[m_Keywords.Count];
                m_Keywords.CopyTo(keywords);
                return keywords;
            }
            set
            {
                m_Keywords.Clear();
                if (value != null) m_Keywords.UnionWith(value);
            }
        }
    }
}
