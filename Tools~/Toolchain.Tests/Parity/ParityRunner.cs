using System;
using System.Collections.Generic;
using System.IO;
using SailingPlus.ARWater.Tools.Tests.Vulkan;
using SailingPlus.ARWater.Tools.Vulkan;

namespace SailingPlus.ARWater.Tools.Tests.Parity
{
    // Runs a ShaderLibrary function on lavapipe through Fixtures/ShaderLibrary.comp.hlsl (or another fixture
    // with the same interface, e.g. FlowNormals.comp.hlsl, which also binds textures): each record is
    // 6 float4 arguments (24 floats), each result one float4.
    public sealed class ParityRunner : IDisposable
    {
        public const int RecordFloats = 24;

        readonly GpuContext _gpu;
        readonly ComputeKernel _kernel;

        public ParityRunner(string fixture = "ShaderLibrary.comp.hlsl")
        {
            string source = Path.Combine(RepoPaths.Tools, "Toolchain.Tests", "Parity", "Fixtures", fixture);
            var spirv = Hlsl.Compile(source, "comp", "-I" + ShaderIncludeRoot.Create());
            _gpu = GpuContext.Create();
            try
            {
                _kernel = _gpu.CreateComputeKernel(spirv);
            }
            catch
            {
                _gpu.Dispose();
                throw;
            }
        }

        // An RGBA8 (linear) texture with these texels, row 0 at v = 0, for the fixture's texture bindings.
        public GpuTexture Texture(int width, int height, byte[] texels)
        {
            var texture = _gpu.CreateTexture(width, height, TextureFormat.Rgba8Unorm);
            texture.Upload(texels);
            return texture;
        }

        // bind adds the fixture's textures and samplers to bindings 0 (uniforms), 1 (in) and 2 (out).
        public float[][] Run(ShaderFunction function, IReadOnlyList<float[]> records, Action<ResourceSet> bind = null)
        {
            int count = records.Count;
            var input = new float[count * RecordFloats];
            for (int r = 0; r < count; r++)
            {
                if (records[r].Length > RecordFloats) throw new ArgumentException($"Record {r} has {records[r].Length} floats; at most {RecordFloats}.");
                Array.Copy(records[r], 0, input, r * RecordFloats, records[r].Length);
            }
            using var inBuffer = _gpu.CreateBuffer(Math.Max(1, input.Length) * 4L);
            using var outBuffer = _gpu.CreateBuffer(Math.Max(1, count) * 16L);
            inBuffer.Write(input);
            var uniforms = _kernel.Bindings.Find("Parity").Block.CreateData();
            BitConverter.TryWriteBytes(uniforms.Bytes.AsSpan(uniforms.Block.Find("_Function").Offset), (uint)function);
            BitConverter.TryWriteBytes(uniforms.Bytes.AsSpan(uniforms.Block.Find("_Count").Offset), (uint)count);
            using (var cmd = _gpu.BeginCommands())
            {
                var resources = new ResourceSet().Uniform(0, uniforms).Buffer(1, inBuffer).Buffer(2, outBuffer);
                bind?.Invoke(resources);
                cmd.Dispatch(_kernel, resources, Math.Max(1, (count + 63) / 64));
                cmd.Submit();
            }
            var output = outBuffer.Read<float>(count * 4);
            var results = new float[count][];
            for (int r = 0; r < count; r++) results[r] = output.AsSpan(r * 4, 4).ToArray();
            return results;
        }

        public void Dispose() => _gpu.Dispose();
    }

    // The _Function index of each function in the fixture's switch.
    public enum ShaderFunction : uint
    {
        DecodeFlow = 0,
        FlowUVW = 1,
        BlendFlowNormals = 2,
        NormalTangentToWorld = 3,
        ScreenPosition = 4,
        ScreenUV = 5,
        RefractionUV = 6,
        FresnelSchlick = 7,
        ReflectionUV = 8,
        BackgroundUVVertex = 9,
        BackgroundUVFragment = 10,
        CausticsRay = 11,
        SunMapUV = 12,
        CausticsLit = 13,
        Specular = 14,
        DepthTestPosition = 15,
        Thickness = 16,
        DepthEdge = 17,
        DepthRefraction = 18,
        AbsorbedCover = 19,
        FlowNormalTS = 20,   // Fixtures/FlowNormals.comp.hlsl
        DepthKnown = 21,
        FlowUVMotion = 29,         // Fixtures/FlowNormals.comp.hlsl
        UnleakedUV = 23,
        OutlineFade = 24,
        ReflectionCover = 25,
        EnvironmentDepthUV = 26,
        VirtualInFront = 27,
        ReflectionTextureUV = 28,
    }
}
