using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Emulation;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Vulkan;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;
using Object = UnityEngine.Object;

namespace SailingPlus.ARWater.Tools.Tests.Parity
{
    // WaterSurface.SampleFlow (the package's C#, on the emulated engine, with the package's material and flow map)
    // against how the water shader moves its ripples (ARWaterFlowUVW on lavapipe with the same flow map, bilinear
    // and repeating as imported): the normal-map UV moves by -current * tiling * dt, so the current a boat reads is
    // the drift a person sees.
    [NonParallelizable]
    public class SurfaceCurrentParityTests
    {
        const string Material = "Materials/ARWater_Water.mat";
        ParityRunner _runner;
        GpuTexture _flowMap;

        [OneTimeSetUp]
        public void Compile()
        {
            _runner = new ParityRunner("FlowNormals.comp.hlsl");
            Image flow = Png.Read(Path.Combine(RepoPaths.Root, "Textures", "FlowMap.png"));
            // Row 0 at v = 0, as Unity imports it (the file's top row is v = 1).
            var texels = new byte[flow.Width * flow.Height * 4];
            for (int y = 0; y < flow.Height; y++)
                for (int x = 0; x < flow.Width; x++)
                    for (int c = 0; c < 4; c++)
                        texels[((y * flow.Width) + x) * 4 + c] = (byte)Math.Round(flow[x, flow.Height - 1 - y, c] * 255f);
            _flowMap = _runner.Texture(flow.Width, flow.Height, texels);
        }

        [OneTimeTearDown]
        public void Release()
        {
            _flowMap?.Dispose();
            _runner?.Dispose();
        }

        [SetUp]
        public void SetUp()
        {
            Engine.Reset();
            PlayModeEntry.Enter();
        }

        [TearDown]
        public void TearDown()
        {
            Engine.Reset();
            Engine.isPlaying = false;
        }

        static WaterSurface Water(Vector3 position, Quaternion rotation, Vector2 size)
        {
            AssetLoader loader = EmulatedPackage.NewLoader();
            GraphicsSettings.defaultRenderPipeline = UniversalRenderPipelineAsset.Create(ScriptableObject.CreateInstance<UniversalRendererData>());
            var go = new GameObject("Water", typeof(MeshFilter), typeof(MeshRenderer));
            go.GetComponent<MeshRenderer>().sharedMaterial = loader.LoadAsset<Material>(Material);
            go.transform.SetPositionAndRotation(position, rotation);
            var water = go.AddComponent<WaterSurface>();
            water.size = size;
            PlayerLoop.Frame(1f / 30f);
            Assert.That(water.isReady, Is.True, water.problems.ToString());
            return water;
        }

        [Test]
        public void TheCurrentAtAPointIsTheDriftTheShaderGivesTheRipplesThere()
        {
            var size = new Vector2(1.5f, 1f);
            WaterSurface water = Water(new Vector3(0.3f, 0.1f, -0.2f), Quaternion.Euler(0f, 35f, 0f), size);
            Material m = water.runtimeMaterial;
            float tiling = m.GetFloat(ShaderIDs.Tiling), strength = m.GetFloat(ShaderIDs.FlowStrength), speed = m.GetFloat(ShaderIDs.FlowSpeed);
            Assert.That(strength * speed, Is.GreaterThan(0f), "the package's material has a current");
            const float phase0 = 0.1f, phase1 = 0.3f;
            Transform t = water.transform;
            Vector3 right = t.right, forward = t.forward;

            var uvs = new List<Vector2>();
            for (int i = 0; i < 9; i++)
                for (int j = 0; j < 9; j++)
                    uvs.Add(new Vector2(0.03f + 0.117f * i, 0.05f + 0.113f * j));
            float[][] moved = _runner.Run(ShaderFunction.FlowUVMotion, uvs.Select(uv => new[] { uv.x, uv.y, tiling, strength, size.x, size.y, phase0, phase1 }).ToList(),
                set => set.Texture(3, _flowMap).Sampler(4, SamplerDesc.LinearRepeat).Texture(5, _flowMap).Sampler(6, SamplerDesc.LinearRepeat));

            // The phases are (phase1 - phase0) / speed seconds apart; the UV moves against the current, times the tiling.
            double seconds = (phase1 - phase0) / speed, scale = strength * speed;
            var mismatches = new List<string>();
            for (int k = 0; k < uvs.Count; k++)
            {
                Vector3 point = t.TransformPoint(new Vector3((uvs[k].x - 0.5f) * size.x, 0f, (uvs[k].y - 0.5f) * size.y));
                Vector3 current = water.SampleFlow(point);
                double shaderX = -moved[k][0] / tiling / seconds, shaderZ = -moved[k][1] / tiling / seconds;
                double x = Vector3.Dot(current, right), z = Vector3.Dot(current, forward);
                // 8-bit texels and the GPU's filter weights: a few thousandths of the largest current.
                if (Math.Abs(x - shaderX) > 0.01 * scale || Math.Abs(z - shaderZ) > 0.01 * scale || Math.Abs(Vector3.Dot(current, t.up)) > 1e-5)
                    mismatches.Add($"uv {uvs[k]}: C# ({x:F5}, {z:F5}) shader ({shaderX:F5}, {shaderZ:F5})");
            }
            Assert.That(mismatches, Is.Empty);
            Assert.That(uvs.Select(uv => water.SampleFlow(t.TransformPoint(new Vector3((uv.x - 0.5f) * size.x, 0f, (uv.y - 0.5f) * size.y))).magnitude).Max(),
                Is.GreaterThan(0.2f * scale), "the flow map moves the water somewhere");
        }

        [Test]
        public void OffTheWaterOrWithoutReadWriteThereIsNoCurrentAndOneWarning()
        {
            WaterSurface water = Water(Vector3.zero, Quaternion.identity, new Vector2(1f, 1f));
            Assert.That(water.SampleFlow(new Vector3(0.8f, 0f, 0f)), Is.EqualTo(Vector3.zero), "off the water");
            var flowMap = (Texture2D)water.runtimeMaterial.GetTexture(ShaderIDs.FlowMap);
            Assert.That(flowMap.isReadable, Is.True, "the package's flow map has Read/Write on");

            var unreadable = new Texture2D(4, 4);
            SetUnreadable(unreadable);
            water.runtimeMaterial.SetTexture(ShaderIDs.FlowMap, unreadable);
            int warnings = 0;
            Action<LogType, string, Object> count = (type, message, context) => { if (type == LogType.Warning && message.Contains("Read/Write")) warnings++; };
            Logging.written += count;
            try
            {
                Assert.That(water.SampleFlow(Vector3.zero), Is.EqualTo(Vector3.zero));
                Assert.That(water.SampleFlow(Vector3.zero), Is.EqualTo(Vector3.zero));
            }
            finally
            {
                Logging.written -= count;
            }
            Assert.That(warnings, Is.EqualTo(1));
        }

        // As an imported texture without Read/Write (the emulation's importer flag).
        static void SetUnreadable(Texture2D texture)
            => typeof(Texture2D).GetField("m_Readable", System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.NonPublic).SetValue(texture, false);
    }
}
