using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Text.RegularExpressions;
using SailingPlus.ARWater.Tools.Preview.Scene;
using SailingPlus.ARWater.Tools.Shaders;
using SailingPlus.ARWater.Tools.Vulkan;

namespace SailingPlus.ARWater.Tools.Preview
{
    // One pass of a ShaderLab shader as the preview draws it: its Properties defaults (parsed from the .shader),
    // its render state (Blend, ZWrite, ZTest, Cull) and render queue, compiled per keyword set by the
    // toolchain's shader compiler (the same glslang/SPIR-V path as `arwater-tools shaders`).
    public sealed class ShaderPass
    {
        ShaderPass(ShaderLabShader shader, ShaderLabPass pass)
        {
            Shader = shader;
            Pass = pass;
            foreach (var p in shader.Properties) Properties[p.Name] = p;
            Queue = ParseQueue(pass.Tag("Queue") ?? (pass.SubShader.Tags.TryGetValue("Queue", out var q) ? q : "Geometry"));
        }

        public ShaderLabShader Shader { get; }
        public ShaderLabPass Pass { get; }
        public Dictionary<string, ShaderLabProperty> Properties { get; } = new Dictionary<string, ShaderLabProperty>(StringComparer.Ordinal);
        public int Queue { get; }
        public string Label => $"{Shader.DisplayPath} pass {Pass.Name}";

        // A package shader by file stem ("Water") or a .shader path (absolute or repo-relative); pass by Name or
        // LightMode, null for a shader with one pass.
        public static ShaderPass Load(string shader, string pass = null)
        {
            var s = ShaderCompiler.Load(shader);
            return new ShaderPass(s, ShaderCompiler.FindPass(s, pass));
        }

        public string State(string command) => Pass.State(command);

        // ShaderLab's render queue names (Unity's RenderQueue values), with an optional "+N"/"-N" offset.
        public static int ParseQueue(string queue)
        {
            var m = Regex.Match(queue.Trim(), @"^(\w+)\s*([+-]\s*\d+)?$");
            if (!m.Success) throw new FormatException($"unknown render queue '{queue}'");
            int baseQueue = m.Groups[1].Value switch
            {
                "Background" => 1000,
                "Geometry" => 2000,
                "AlphaTest" => 2450,
                "Transparent" => 3000,
                "Overlay" => 4000,
                string n when int.TryParse(n, out int v) => v,
                string n => throw new FormatException($"unknown render queue '{n}'"),
            };
            return baseQueue + (m.Groups[2].Success ? int.Parse(m.Groups[2].Value.Replace(" ", ""), CultureInfo.InvariantCulture) : 0);
        }
    }

    // A material: a pass plus property values and textures. Values start at the shader's Properties defaults;
    // Color properties are stored as authored (sRGB) and uploaded linearised, as Unity does in a Linear-space
    // project; Float/Vector properties are uploaded as they are. Keywords follow the property drawers
    // ([Toggle(K)], [ToggleOff(K)], [KeywordEnum(...)]) as the material inspector sets them, plus keywords
    // enabled from C# (multi_compile ones such as _REFRACTION_FEED).
    public sealed class Material
    {
        readonly Dictionary<string, float[]> _values = new Dictionary<string, float[]>(StringComparer.Ordinal);
        readonly Dictionary<string, GpuTexture> _textures = new Dictionary<string, GpuTexture>(StringComparer.Ordinal);
        readonly HashSet<string> _keywords = new HashSet<string>(StringComparer.Ordinal);
        bool _keywordsAsSet;

        public Material(ShaderPass pass, string name = null)
        {
            Pass = pass ?? throw new ArgumentNullException(nameof(pass));
            Name = name ?? pass.Shader.Name;
            foreach (var p in pass.Properties.Values)
            {
                if (!p.IsTexture) _values[p.Name] = ParseDefault(p);
            }
        }

        public ShaderPass Pass { get; }
        public string Name { get; }

        // Render queue: the shader's unless set (Material.renderQueue).
        public int? RenderQueue { get; set; }
        public int Queue => RenderQueue ?? Pass.Queue;

        public Material Set(string name, params float[] values)
        {
            if (!Pass.Properties.TryGetValue(name, out var p))
                throw new KeyNotFoundException($"{Pass.Label} has no property {name} (properties: {string.Join(", ", Pass.Properties.Keys)})");
            if (p.IsTexture) throw new ArgumentException($"{name} is a texture property of {Pass.Label}: use SetTexture");
            int expected = p.Type == "Color" || p.Type == "Vector" ? 4 : 1;
            if (values.Length > expected || values.Length == 0) throw new ArgumentException($"{name} ({p.Type}) takes {expected} value(s), got {values.Length}");
            var v = (float[])_values[name].Clone();
            Array.Copy(values, v, values.Length);
            if (v.Any(x => float.IsNaN(x) || float.IsInfinity(x))) throw new ArgumentException($"{name} of {Pass.Label} must be finite, got ({string.Join(", ", values)})");
            _values[name] = v;
            return this;
        }

        public float[] Get(string name) => _values.TryGetValue(name, out var v) ? (float[])v.Clone() : throw new KeyNotFoundException($"{Pass.Label} has no value property {name}");

        public float GetFloat(string name) => Get(name)[0];

        public bool HasProperty(string name) => Pass.Properties.ContainsKey(name);

        public Material SetTexture(string name, GpuTexture texture)
        {
            if (!Pass.Properties.TryGetValue(name, out var p) || !p.IsTexture)
                throw new KeyNotFoundException($"{Pass.Label} has no texture property {name}");
            _textures[name] = texture;
            return this;
        }

        public GpuTexture GetTexture(string name) => _textures.TryGetValue(name, out var t) ? t : null;

        public Material EnableKeyword(string keyword)
        {
            _keywords.Add(keyword);
            return this;
        }

        public Material DisableKeyword(string keyword)
        {
            _keywords.Remove(keyword);
            return this;
        }

        // The texture default the shader names ("white", "black", "grey", "bump", ...) for a texture never set.
        public string TextureDefault(string name) =>
            Pass.Properties.TryGetValue(name, out var p) && p.IsTexture ? Regex.Match(p.Default ?? "", "\"([^\"]*)\"").Groups[1].Value : null;

        // A material of the emulated engine as a component left it (WaterSurface.runtimeMaterial, ...): its values, and
        // exactly its keywords (a component sets keywords, not the drawers' toggle values). Textures are the renderer's.
        public static Material FromEngine(UnityEngine.Material source, ShaderPass pass)
        {
            var m = new Material(pass, source.name) { _keywordsAsSet = true };
            foreach (var p in pass.Properties.Values)
            {
                if (p.IsTexture) continue;
                int id = UnityEngine.Shader.PropertyToID(p.Name);
                bool vector = p.Type == "Color" || p.Type == "Vector";
                if (vector && source.m_Vectors.TryGetValue(id, out UnityEngine.Vector4 v)) m._values[p.Name] = new[] { v.x, v.y, v.z, v.w };
                else if (!vector && source.m_Floats.TryGetValue(id, out float f)) m._values[p.Name] = new[] { f };
            }
            foreach (string keyword in source.shaderKeywords) m._keywords.Add(keyword);
            // A queue the component set (CausticsPlane draws before the virtual opaques with depth).
            if (source.renderQueue != pass.Queue) m.RenderQueue = source.renderQueue;
            return m;
        }

        // Keywords this material enables: the drawers' ones from the property values, plus EnableKeyword ones (only
        // those for a material taken from the engine).
        public IReadOnlyList<string> Keywords()
        {
            var list = new List<string>();
            if (_keywordsAsSet) return _keywords.Where(new HashSet<string>(Pass.Pass.KeywordDirectives.SelectMany(d => d.Keywords()), StringComparer.Ordinal).Contains).OrderBy(k => k, StringComparer.Ordinal).ToList();
            foreach (var p in Pass.Properties.Values)
            {
                foreach (string attribute in p.Attributes)
                {
                    var m = Regex.Match(attribute, @"^(Toggle|ToggleOff|KeywordEnum)\s*\((.*)\)$");
                    if (!m.Success) continue;
                    float value = _values[p.Name][0];
                    string[] args = m.Groups[2].Value.Split(',').Select(a => a.Trim()).ToArray();
                    switch (m.Groups[1].Value)
                    {
                        case "Toggle" when args[0].Length > 0 && value != 0f: list.Add(args[0]); break;
                        case "ToggleOff" when args[0].Length > 0 && value == 0f: list.Add(args[0]); break;
                        case "KeywordEnum":
                            int index = Math.Clamp((int)Math.Round(value), 0, args.Length - 1);
                            list.Add((p.Name + "_" + args[index]).ToUpperInvariant());
                            break;
                    }
                }
            }
            list.AddRange(_keywords.Where(k => !list.Contains(k)).OrderBy(k => k, StringComparer.Ordinal));
            // Keep only what the pass declares (Unity ignores the rest, e.g. a drawer keyword of another pass).
            var declared = new HashSet<string>(Pass.Pass.KeywordDirectives.SelectMany(d => d.Keywords()), StringComparer.Ordinal);
            return list.Where(declared.Contains).ToList();
        }

        // The value the GPU gets for a property: linearised rgb for Color properties.
        public bool TryGetUniform(string name, out float[] values)
        {
            values = null;
            if (!_values.TryGetValue(name, out var v)) return false;
            values = (float[])v.Clone();
            if (Pass.Properties[name].Type == "Color")
            {
                for (int i = 0; i < 3; i++) values[i] = ColorSpace.SrgbToLinear(values[i]);
            }
            return true;
        }

        static float[] ParseDefault(ShaderLabProperty p)
        {
            string d = (p.Default ?? "0").Trim();
            if (p.Type == "Color" || p.Type == "Vector")
            {
                var parts = d.Trim('(', ')').Split(',').Select(s => float.Parse(s.Trim(), CultureInfo.InvariantCulture)).ToList();
                while (parts.Count < 4) parts.Add(p.Type == "Color" ? 1f : 0f);
                return parts.Take(4).ToArray();
            }
            return new[] { float.Parse(d, NumberStyles.Float, CultureInfo.InvariantCulture) };
        }
    }
}
