using System;
using System.Collections.Generic;
using System.Linq;
using SailingPlus.ARWater.Tools.Shaders;
using SailingPlus.ARWater.Tools.Vulkan;
using UnityEngine;
using UnityEngine.Emulation;
using NVector4 = System.Numerics.Vector4;
using UMaterial = UnityEngine.Material;

namespace SailingPlus.ARWater.Tools.Emulation
{
    // Runs the emulated engine's executed command buffers on lavapipe: SetRenderTarget, ClearRenderTarget and Blit with
    // a package material (its .shader compiled by the toolchain), into a GPU image per RenderTexture (RGBA16F, or RGBA8
    // for 8-bit formats). Blit as Unity documents it: the source is bound as _MainTex, the material's pass (all passes in
    // turn for -1) draws a quad over the whole target with the ortho matrices of GL.LoadOrtho (positions 0..1). The
    // material's values are read when the buffer executes, as Graphics.ExecuteCommandBuffer does. A blit with another
    // package's material (AR Foundation's camera background) is not modelled: its target is left as it was (Unmodelled).
    public sealed class LavapipeBlits : Gpu.IExecutor, IDisposable
    {
        readonly GpuContext _gpu;
        readonly bool _ownsGpu;
        readonly Gpu.IExecutor _previous;
        readonly GpuMesh _quad;
        readonly GpuTexture _black;
        readonly Dictionary<string, (GraphicsPipeline pipeline, CompiledVariant variant)> _pipelines = new Dictionary<string, (GraphicsPipeline, CompiledVariant)>(StringComparer.Ordinal);
        readonly List<GpuTexture> _images = new List<GpuTexture>();
        static IReadOnlyList<ShaderLabShader> s_Shaders;

        // Blits run so far (each pass of a -1 blit counts), and blits left alone (no package shader).
        public int BlitCount { get; private set; }
        public int Unmodelled { get; private set; }
        // Wall-clock time spent executing command buffers (each submitted and waited for), and the blits per pass name.
        public double ExecuteMilliseconds { get; private set; }
        public readonly Dictionary<string, int> PassCounts = new Dictionary<string, int>(StringComparer.Ordinal);

        LavapipeBlits(GpuContext gpu)
        {
            _ownsGpu = gpu == null;
            _gpu = gpu ?? GpuContext.Create();
            _quad = _gpu.CreateMesh(new float[] { 0f, 0f, 0f, 1f, 0f, 0f, 1f, 1f, 0f, 0f, 1f, 0f }, new uint[] { 0, 1, 2, 0, 2, 3 },
                uvs: new float[] { 0f, 0f, 1f, 0f, 1f, 1f, 0f, 1f });
            _black = _gpu.CreateTexture(1, 1, Vulkan.TextureFormat.Rgba16Float);
            _black.Upload(new float[] { 0f, 0f, 0f, 0f });
            _previous = Gpu.executor;
        }

        // Installs a new executor (on its own lavapipe device unless given one) until disposed.
        public static LavapipeBlits Install(GpuContext gpu = null)
        {
            var blits = new LavapipeBlits(gpu);
            Gpu.executor = blits;
            return blits;
        }

        // An executor on a renderer's device, installed only inside Use() (the preview's frames with ripples).
        public static LavapipeBlits Create(GpuContext gpu) => new LavapipeBlits(gpu ?? throw new ArgumentNullException(nameof(gpu)));

        public IDisposable Use()
        {
            Gpu.IExecutor saved = Gpu.executor;
            Gpu.executor = this;
            return new Scope(() => Gpu.executor = saved);
        }

        sealed class Scope : IDisposable
        {
            Action _end;
            public Scope(Action end) => _end = end;
            public void Dispose()
            {
                _end?.Invoke();
                _end = null;
            }
        }

        // What the GPU holds for a render texture (zeros for one never drawn), rows from v = 0, RGBA floats.
        public float[] Read(RenderTexture texture) => Image(texture).ReadFloats();

        // The GPU image behind a render texture, for a renderer that samples it.
        public GpuTexture Image(RenderTexture texture)
        {
            if (texture.m_GpuImage is GpuTexture image && !image.IsDisposed && image.Width == texture.width && image.Height == texture.height) return image;
            var format = texture.graphicsFormat.ToString().Contains("UNorm") || texture.graphicsFormat.ToString().Contains("SRGB")
                ? Vulkan.TextureFormat.Rgba8Unorm : Vulkan.TextureFormat.Rgba16Float;
            var created = _gpu.CreateTexture(texture.width, texture.height, format);
            created.Upload(new float[texture.width * texture.height * 4]);
            _images.Add(created);
            texture.m_GpuImage = created;
            return created;
        }

        void Gpu.IExecutor.Execute(IReadOnlyList<GpuCommand> commands)
        {
            var clock = System.Diagnostics.Stopwatch.StartNew();
            try
            {
                Run(commands);
            }
            finally
            {
                ExecuteMilliseconds += clock.Elapsed.TotalMilliseconds;
            }
        }

        void Run(IReadOnlyList<GpuCommand> commands)
        {
            // Uploads happen outside a command list: every image first.
            foreach (GpuCommand c in commands)
            {
                if (c.target is RenderTexture t) Image(t);
                if (c.source is RenderTexture s) Image(s);
            }
            RenderTexture active = null;
            using var cmd = _gpu.BeginCommands();
            foreach (GpuCommand c in commands)
            {
                switch (c.kind)
                {
                    case GpuCommandKind.SetRenderTarget:
                        active = c.target as RenderTexture;
                        break;
                    case GpuCommandKind.Clear:
                        if (active == null) throw new NotSupportedException("ClearRenderTarget without a render texture set is not modelled.");
                        if (c.clearColor)
                        {
                            cmd.BeginRenderPass(Image(active), null, new NVector4(c.color.r, c.color.g, c.color.b, c.color.a));
                            cmd.EndRenderPass();
                        }
                        break;
                    case GpuCommandKind.Blit:
                        Blit(cmd, c);
                        active = c.target as RenderTexture;
                        break;
                }
            }
            cmd.Submit();
        }

        void Blit(CommandList cmd, GpuCommand c)
        {
            ShaderLabShader shader = c.material != null ? FindShader(c.material.shader) : null;
            if (shader == null || !(c.target is RenderTexture target))
            {
                Unmodelled++;
                return;
            }
            var passes = shader.AllPasses().ToList();
            IEnumerable<int> indices = c.pass >= 0 ? new[] { c.pass } : Enumerable.Range(0, passes.Count);
            GpuTexture source = c.source is RenderTexture rt ? Image(rt) : _black;
            GpuTexture destination = Image(target);
            foreach (int index in indices)
            {
                if (index >= passes.Count) throw new ArgumentOutOfRangeException(nameof(c.pass), $"{shader.Name} has {passes.Count} passes, Blit asked for pass {index}");
                var (pipeline, _) = Pipeline(shader, passes[index], c.material, destination.Format);
                cmd.BeginRenderPass(destination);
                cmd.Draw(pipeline, _quad, Resources(pipeline, c.material, source));
                cmd.EndRenderPass();
                BlitCount++;
                PassCounts[passes[index].Name] = PassCounts.TryGetValue(passes[index].Name, out int n) ? n + 1 : 1;
            }
        }

        static ShaderLabShader FindShader(Shader shader)
        {
            s_Shaders ??= ShaderCompiler.LoadPackageShaders();
            string name = shader != null ? shader.name : null;
            return s_Shaders.FirstOrDefault(s => s.Name == name);
        }

        (GraphicsPipeline, CompiledVariant) Pipeline(ShaderLabShader shader, ShaderLabPass pass, UMaterial material, Vulkan.TextureFormat format)
        {
            var declared = new HashSet<string>(pass.KeywordDirectives.SelectMany(d => d.Keywords()), StringComparer.Ordinal);
            var keywords = material.shaderKeywords.Where(declared.Contains).OrderBy(k => k, StringComparer.Ordinal).ToList();
            string key = $"{shader.Path}|{pass.Name}|{string.Join("+", keywords)}|{format}";
            if (_pipelines.TryGetValue(key, out var entry)) return entry;
            var variant = ShaderCompiler.Compile(ShaderVariant.Select(pass, keywords));
            var desc = new GraphicsPipelineDesc
            {
                VertexSpirv = variant.Vertex.OptimizedSpirv,
                FragmentSpirv = variant.Fragment.OptimizedSpirv,
                VertexInputs = variant.Vertex.Reflection.Inputs.OrderBy(i => i.Location)
                    .Select(i => i.Name.ToLowerInvariant().Contains("position") ? VertexInput.Position : VertexInput.Uv).ToArray(),
                ColorFormat = format,
                DepthFormat = null,
                Blend = BlendMode.Opaque,
                Cull = CullMode.Off,
                DepthTest = false,
                DepthWrite = false,
            };
            entry = (_gpu.CreateGraphicsPipeline(desc), variant);
            return _pipelines[key] = entry;
        }

        // GL.LoadOrtho's projection on Vulkan: x and y from 0..1 to -1..1; row 0 of the target (clip y = -1) at v = 0,
        // so cell (x, y) of the source and of the target are the same texel row, as Unity keeps them for render textures.
        static readonly float[] Ortho = { 2f, 0f, 0f, 0f, 0f, 2f, 0f, 0f, 0f, 0f, 1f, 0f, -1f, -1f, 0f, 1f };
        static readonly float[] Identity = { 1f, 0f, 0f, 0f, 0f, 1f, 0f, 0f, 0f, 0f, 1f, 0f, 0f, 0f, 0f, 1f };

        ResourceSet Resources(GraphicsPipeline pipeline, UMaterial material, GpuTexture source)
        {
            var set = new ResourceSet();
            foreach (var slot in pipeline.Bindings.Slots)
            {
                switch (slot.Kind)
                {
                    case BindingKind.UniformBuffer:
                        var data = slot.Block.CreateData();
                        foreach (var member in slot.Block.Members)
                            data.Set(member.Name, Value(material, member.Name, member.Size / 4));
                        set.Uniform(slot.Binding, data);
                        break;
                    case BindingKind.Texture:
                        set.Texture(slot.Binding, Texture(material, slot.Name, source));
                        break;
                    case BindingKind.Sampler:
                        set.Sampler(slot.Binding, SamplerDesc.LinearClamp);
                        break;
                    default:
                        throw new NotSupportedException($"{slot.Kind} {slot.Name} is not something a blit material binds");
                }
            }
            return set;
        }

        static float[] Value(UMaterial material, string name, int floats)
        {
            if (name == "unity_MatrixVP") return Ortho;
            if (name == "unity_ObjectToWorld" || name == "unity_MatrixV") return Identity;
            if (name == "unity_WorldToObject") return Identity;
            int id = Shader.PropertyToID(name);
            var values = new float[floats];
            if (material.m_VectorArrays.TryGetValue(id, out Vector4[] array))
            {
                for (int i = 0; i < array.Length && i * 4 + 3 < floats; i++)
                {
                    values[i * 4] = array[i].x; values[i * 4 + 1] = array[i].y; values[i * 4 + 2] = array[i].z; values[i * 4 + 3] = array[i].w;
                }
            }
            else if (material.m_Vectors.TryGetValue(id, out Vector4 v))
            {
                float[] f = { v.x, v.y, v.z, v.w };
                Array.Copy(f, values, Math.Min(4, floats));
            }
            else if (material.m_Floats.TryGetValue(id, out float x)) values[0] = x;
            // Anything else (a URP per-camera value the pass never reads, or an array never set) stays 0, as Unity's are.
            return values;
        }

        GpuTexture Texture(UMaterial material, string name, GpuTexture source)
        {
            if (name == "_MainTex") return source;
            return material.GetTexture(name) is RenderTexture rt ? Image(rt) : _black;
        }

        public void Dispose()
        {
            if (ReferenceEquals(Gpu.executor, this)) Gpu.executor = _previous;
            foreach (var p in _pipelines.Values) p.pipeline.Dispose();
            foreach (var i in _images) if (!i.IsDisposed) i.Dispose();
            _quad.Dispose();
            _black.Dispose();
            if (_ownsGpu) _gpu.Dispose();
        }
    }
}
