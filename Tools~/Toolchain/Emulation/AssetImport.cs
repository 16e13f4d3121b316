using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Shaders;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.Experimental.Rendering;

namespace SailingPlus.ARWater.Tools.Emulation
{
    // The importers the loader needs: a .shader's Properties, keywords and queue (the toolchain's ShaderLab parser),
    // a PNG as its .meta's TextureImporter sets it up, and Unity's built-in meshes and shaders.
    static class AssetImport
    {
        // ShaderLab's named queues (Manual, "SubShader tags": Queue).
        static readonly Dictionary<string, int> s_Queues = new Dictionary<string, int>(StringComparer.OrdinalIgnoreCase)
        {
            ["Background"] = 1000, ["Geometry"] = 2000, ["AlphaTest"] = 2450, ["Transparent"] = 3000, ["Overlay"] = 4000,
        };

        internal static Shader ImportShader(string fullPath)
        {
            ShaderLabShader parsed = ShaderLabParser.ParseFile(fullPath);
            var properties = parsed.Properties.Select(p => Property(p, fullPath)).ToList();
            var keywords = parsed.AllPasses().SelectMany(p => p.KeywordDirectives).SelectMany(d => d.Keywords())
                .Where(k => !string.IsNullOrEmpty(k) && k.Trim('_').Length > 0).Distinct().ToList();
            int queue = 2000;
            foreach (ShaderLabSubShader sub in parsed.SubShaders.Take(1))
                if (sub.Tags.TryGetValue("Queue", out string tag)) queue = Queue(tag, fullPath);
            return Shader.Create(parsed.Name, properties, keywords, queue);
        }

        static int Queue(string tag, string path)
        {
            Match m = Regex.Match(tag.Trim(), @"^(\w+)\s*(?:([+-])\s*(\d+))?$");
            if (!m.Success || !s_Queues.TryGetValue(m.Groups[1].Value, out int queue))
                throw new AssetLoadException(path, "unknown Queue tag '" + tag + "'");
            if (m.Groups[2].Success) queue += (m.Groups[2].Value == "-" ? -1 : 1) * int.Parse(m.Groups[3].Value, CultureInfo.InvariantCulture);
            return queue;
        }

        static ShaderProperty Property(ShaderLabProperty p, string path)
        {
            var result = new ShaderProperty { name = p.Name };
            string type = p.Type.Trim();
            string value = (p.Default ?? "").Trim();
            if (p.IsTexture)
            {
                result.kind = ShaderPropertyKind.Texture;
                Match t = Regex.Match(value, "^\"([^\"]*)\"");
                result.defaultTexture = t.Success ? t.Groups[1].Value : "";
                return result;
            }
            Match range = Regex.Match(type, @"^Range\s*\(\s*([^,]+),\s*([^)]+)\)$");
            if (range.Success)
            {
                result.kind = ShaderPropertyKind.Range;
                result.range = new Vector2(Number(range.Groups[1].Value, p, path), Number(range.Groups[2].Value, p, path));
            }
            else if (type == "Color") result.kind = ShaderPropertyKind.Color;
            else if (type == "Vector") result.kind = ShaderPropertyKind.Vector;
            else if (type == "Float") result.kind = ShaderPropertyKind.Float;
            else if (type == "Int" || type == "Integer") result.kind = ShaderPropertyKind.Int;
            else throw new AssetLoadException(path + ":" + p.Line, "unknown property type '" + type + "' of " + p.Name);

            if (result.kind == ShaderPropertyKind.Color || result.kind == ShaderPropertyKind.Vector)
            {
                string[] parts = value.Trim('(', ')').Split(',');
                var v = new float[4];
                for (int i = 0; i < 4 && i < parts.Length; i++) v[i] = Number(parts[i], p, path);
                result.defaultValue = new Vector4(v[0], v[1], v[2], v[3]);
            }
            else result.defaultValue = new Vector4(Number(value, p, path), 0f, 0f, 0f);
            return result;
        }

        static float Number(string text, ShaderLabProperty p, string path)
            => float.TryParse(text.Trim(), NumberStyles.Float, CultureInfo.InvariantCulture, out float f)
                ? f : throw new AssetLoadException(path + ":" + p.Line, "cannot read '" + text + "' in " + p.Name);

        // A PNG as Unity imports it: the file's top row is v = 1 (row 0 of m_Pixels is the bottom), decoded to
        // linear when the importer's sRGBTexture is 1 (colour), kept as stored when 0 (data: flow and normal maps).
        internal static Texture2D ImportTexture(string fullPath, string assetPath)
        {
            string meta = File.Exists(fullPath + ".meta") ? File.ReadAllText(fullPath + ".meta") : "";
            Match srgbSetting = Regex.Match(meta, @"^\s+sRGBTexture:\s*(\d)", RegexOptions.Multiline);
            bool srgb = !srgbSetting.Success || srgbSetting.Groups[1].Value == "1";
            Image image = Png.Read(fullPath);
            Match readable = Regex.Match(meta, @"^\s+isReadable:\s*(\d)", RegexOptions.Multiline);
            Match wrap = Regex.Match(meta, @"^\s+wrapU:\s*(-?\d)", RegexOptions.Multiline);
            var texture = new Texture2D(image.Width, image.Height)
            {
                name = Path.GetFileNameWithoutExtension(fullPath),
                m_Linear = !srgb,
                m_AssetPath = assetPath,
                // The importer's Read/Write (off unless set) and wrap mode (0 Repeat, 1 Clamp; -1 left as Repeat).
                m_Readable = readable.Success && readable.Groups[1].Value == "1",
                wrapMode = wrap.Success && wrap.Groups[1].Value == "1" ? TextureWrapMode.Clamp : TextureWrapMode.Repeat,
            };
            texture.m_Format = srgb ? GraphicsFormat.R8G8B8A8_SRGB : GraphicsFormat.R8G8B8A8_UNorm;
            for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
            {
                var (r, g, b, a) = image.GetPixel(x, image.Height - 1 - y);
                if (srgb)
                {
                    r = SrgbToLinear(r);
                    g = SrgbToLinear(g);
                    b = SrgbToLinear(b);
                }
                texture.m_Pixels[y * image.Width + x] = new Color(r, g, b, a);
            }
            return texture;
        }

        static float SrgbToLinear(float c) => c <= 0.04045f ? c / 12.92f : MathF.Pow((c + 0.055f) / 1.055f, 2.4f);

        // URP 17's Lit shader (Shaders/Lit.shader), by the GUID script-guids.tsv gives it: its Properties block
        // (names, kinds, defaults, ranges), the material keywords its passes declare, queue Geometry.
        internal const string UrpLitName = "Universal Render Pipeline/Lit";

        internal static Shader UrpLit()
        {
            var p = new List<ShaderProperty>();
            void F(string name, float value) => p.Add(new ShaderProperty { name = name, kind = ShaderPropertyKind.Float, defaultValue = new Vector4(value, 0f, 0f, 0f) });
            void C(string name, float r, float g, float b, float a) => p.Add(new ShaderProperty { name = name, kind = ShaderPropertyKind.Color, defaultValue = new Vector4(r, g, b, a) });
            void T(string name, string def) => p.Add(new ShaderProperty { name = name, kind = ShaderPropertyKind.Texture, defaultTexture = def });
            void R(string name, float value, float min, float max) => p.Add(new ShaderProperty { name = name, kind = ShaderPropertyKind.Range, defaultValue = new Vector4(value, 0f, 0f, 0f), range = new Vector2(min, max) });
            F("_WorkflowMode", 1f);
            T("_BaseMap", "white");
            C("_BaseColor", 1f, 1f, 1f, 1f);
            R("_Cutoff", 0.5f, 0f, 1f);
            R("_Smoothness", 0.5f, 0f, 1f);
            F("_SmoothnessTextureChannel", 0f);
            R("_Metallic", 0f, 0f, 1f);
            T("_MetallicGlossMap", "white");
            C("_SpecColor", 0.2f, 0.2f, 0.2f, 1f);
            T("_SpecGlossMap", "white");
            F("_SpecularHighlights", 1f);
            F("_EnvironmentReflections", 1f);
            F("_BumpScale", 1f);
            T("_BumpMap", "bump");
            R("_Parallax", 0.005f, 0.005f, 0.08f);
            T("_ParallaxMap", "black");
            R("_OcclusionStrength", 1f, 0f, 1f);
            T("_OcclusionMap", "white");
            C("_EmissionColor", 0f, 0f, 0f, 1f);
            T("_EmissionMap", "white");
            T("_DetailMask", "white");
            R("_DetailAlbedoMapScale", 1f, 0f, 2f);
            T("_DetailAlbedoMap", "linearGrey");
            R("_DetailNormalMapScale", 1f, 0f, 2f);
            T("_DetailNormalMap", "bump");
            F("_ClearCoatMask", 0f);
            F("_ClearCoatSmoothness", 0f);
            F("_Surface", 0f);
            F("_Blend", 0f);
            F("_Cull", 2f);
            F("_AlphaClip", 0f);
            F("_SrcBlend", 1f);
            F("_DstBlend", 0f);
            F("_SrcBlendAlpha", 1f);
            F("_DstBlendAlpha", 0f);
            F("_ZWrite", 1f);
            F("_BlendModePreserveSpecular", 1f);
            F("_AlphaToMask", 0f);
            F("_ReceiveShadows", 1f);
            F("_QueueOffset", 0f);
            T("_MainTex", "white");
            C("_Color", 1f, 1f, 1f, 1f);
            F("_GlossMapScale", 0f);
            F("_Glossiness", 0f);
            F("_GlossyReflections", 0f);
            string[] keywords =
            {
                "_NORMALMAP", "_PARALLAXMAP", "_RECEIVE_SHADOWS_OFF", "_DETAIL_MULX2", "_DETAIL_SCALED", "_SURFACE_TYPE_TRANSPARENT",
                "_ALPHATEST_ON", "_ALPHAPREMULTIPLY_ON", "_ALPHAMODULATE_ON", "_EMISSION", "_METALLICSPECGLOSSMAP",
                "_SMOOTHNESS_TEXTURE_ALBEDO_CHANNEL_A", "_OCCLUSIONMAP", "_SPECULARHIGHLIGHTS_OFF", "_ENVIRONMENTREFLECTIONS_OFF", "_SPECULAR_SETUP",
            };
            return Shader.Create(UrpLitName, p.GroupBy(x => x.name).Select(g => g.First()), keywords, 2000);
        }

        // A shader Unity ships built in ("Standard" for Default-Material and so on): no properties the emulation knows.
        internal static Shader BuiltinShader(string name) => Shader.Create(name, Array.Empty<ShaderProperty>(), Array.Empty<string>(), 2000);

        // Unity's built-in meshes ("Library/unity default resources"): their file IDs and simple geometry of the
        // same size (Quad 1 x 1 in XY facing -Z, Plane 10 x 10 in XZ, Cube 1, Cylinder and Capsule 1 wide, 2 high).
        internal static readonly IReadOnlyDictionary<long, string> BuiltinMeshes = new Dictionary<long, string>
        {
            [10202] = "Cube", [10206] = "Cylinder", [10207] = "Sphere", [10208] = "Capsule", [10209] = "Plane", [10210] = "Quad",
        };

        internal static Mesh BuiltinMesh(string name)
        {
            var mesh = new Mesh { name = name };
            switch (name)
            {
                case "Quad":
                    Quad(mesh, new Vector3(-0.5f, -0.5f, 0f), Vector3.right, Vector3.up, new Vector3(0f, 0f, -1f));
                    break;
                case "Plane":
                    Quad(mesh, new Vector3(5f, 0f, -5f), new Vector3(-10f, 0f, 0f), new Vector3(0f, 0f, 10f), Vector3.up);
                    break;
                default:
                    Box(mesh, name == "Cube" ? new Vector3(1f, 1f, 1f) : name == "Sphere" ? new Vector3(1f, 1f, 1f) : new Vector3(1f, 2f, 1f));
                    break;
            }
            mesh.RecalculateBounds();
            return mesh;
        }

        static void Quad(Mesh mesh, Vector3 origin, Vector3 u, Vector3 v, Vector3 normal)
        {
            mesh.vertices = new[] { origin, origin + u, origin + v, origin + u + v };
            mesh.normals = new[] { normal, normal, normal, normal };
            mesh.uv = new[] { new Vector2(0f, 0f), new Vector2(1f, 0f), new Vector2(0f, 1f), new Vector2(1f, 1f) };
            mesh.triangles = new[] { 0, 3, 1, 3, 0, 2 };
        }

        // A box of the mesh's bounds (the emulation does not tessellate round meshes).
        static void Box(Mesh mesh, Vector3 size)
        {
            Vector3 h = size * 0.5f;
            var vertices = new List<Vector3>();
            var normals = new List<Vector3>();
            var triangles = new List<int>();
            void Face(Vector3 n, Vector3 a, Vector3 b)
            {
                int start = vertices.Count;
                Vector3 c = Vector3.Scale(n, h);
                Vector3 ua = Vector3.Scale(a, h), vb = Vector3.Scale(b, h);
                vertices.Add(c - ua - vb);
                vertices.Add(c + ua - vb);
                vertices.Add(c - ua + vb);
                vertices.Add(c + ua + vb);
                for (int i = 0; i < 4; i++) normals.Add(n);
                triangles.AddRange(new[] { start, start + 2, start + 1, start + 1, start + 2, start + 3 });
            }
            Face(Vector3.up, Vector3.right, Vector3.forward);
            Face(Vector3.down, Vector3.forward, Vector3.right);
            Face(Vector3.right, Vector3.forward, Vector3.up);
            Face(Vector3.left, Vector3.up, Vector3.forward);
            Face(Vector3.forward, Vector3.up, Vector3.right);
            Face(Vector3.back, Vector3.right, Vector3.up);
            mesh.vertices = vertices.ToArray();
            mesh.normals = normals.ToArray();
            mesh.triangles = triangles.ToArray();
        }
    }
}
