using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Emulation;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.Experimental.Rendering;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;

namespace SailingPlus.ARWater.Tools.Tests.Ripples
{
    // WaterRipples on the emulated engine with its command buffers executed on lavapipe (LavapipeBlits): the package's
    // Shaders/WaterRipples.shader steps the surface, and the result is compared with the package's C# reference of the
    // same discrete equations (RippleSimulation), run with the component's own schedule of steps.
    [NonParallelizable]
    public class RippleShaderTests
    {
        const float WaterSize = 0.125f;   // 32 x 32 cells at the default 1/256 m
        const int N = 32;

        LavapipeBlits _blits;
        readonly List<string> _logs = new List<string>();

        [SetUp]
        public void SetUp()
        {
            Engine.Reset();
            PlayModeEntry.Enter();
            _logs.Clear();
            Logging.written += Record;
            var rendererData = ScriptableObject.CreateInstance<UniversalRendererData>();
            GraphicsSettings.defaultRenderPipeline = UniversalRenderPipelineAsset.Create(rendererData);
            _blits = LavapipeBlits.Install();
        }

        [TearDown]
        public void TearDown()
        {
            Logging.written -= Record;
            _blits?.Dispose();
            _blits = null;
            Engine.Reset();
            Engine.isPlaying = false;
        }

        void Record(LogType type, string message, UnityEngine.Object context) => _logs.Add(type + ": " + message);

        static WaterRipples CreateWater(AssetLoader loader = null)
        {
            loader ??= EmulatedPackage.NewLoader();
            var go = new GameObject("Ripple Water", typeof(MeshFilter), typeof(MeshRenderer));
            go.SetActive(false);
            go.GetComponent<MeshRenderer>().sharedMaterial = loader.LoadAsset<UnityEngine.Material>("Materials/ARWater_Water.mat");
            var water = go.AddComponent<WaterSurface>();
            water.size = new Vector2(WaterSize, WaterSize);
            var ripples = go.AddComponent<WaterRipples>();
            ripples.shader = loader.LoadAsset<Shader>("Shaders/WaterRipples.shader");
            ripples.waveSpeed = 0.25f;
            ripples.damping = 0.6f;
            ripples.edgeLoss = 0.3f;
            go.SetActive(true);
            return ripples;
        }

        // Disabled, WaterRipples gives back its command buffer (and re-enabled makes one again): 50 cycles leave as many
        // live command buffers as before. Planted: without _command.Release() in OnDisable each cycle leaks one.
        [Test]
        public void EnableDisableCyclesLeaveNoCommandBuffer()
        {
            WaterRipples ripples = CreateWater();
            Frames(2, 1f / 30f);
            ripples.enabled = false;
            int buffers = UnityEngine.Rendering.CommandBuffer.liveCount;
            for (int i = 0; i < 50; i++)
            {
                ripples.enabled = true;
                Frames(3, 1f / 30f);
                Assert.That(ripples.stepCount, Is.GreaterThan(0), "iteration " + i);
                ripples.enabled = false;
            }
            Assert.That(UnityEngine.Rendering.CommandBuffer.liveCount, Is.EqualTo(buffers));
        }

        static void Frames(int count, float step)
        {
            for (int i = 0; i < count; i++) PlayerLoop.Frame(step);
        }

        // Half-float storage, as lavapipe's RGBA16F target stores each pass's output: rounded toward zero (llvmpipe's
        // float-to-half conversion; Vulkan leaves the rounding of such conversions to the implementation).
        static float Half(float x)
        {
            System.Half h = (System.Half)x;
            if (Math.Abs((float)h) > Math.Abs(x)) h = BitConverter.Int16BitsToHalf((short)(BitConverter.HalfToInt16Bits(h) - 1));
            return (float)h;
        }

        static (float[] h, float[] previous) Reference(Vector4 drop, long steps, RippleCoefficients k, bool wrongNeighbour = false)
        {
            float[] current = new float[N * N], previous = new float[N * N], next = new float[N * N];
            RippleSimulation.AddSource(current, previous, N, N, drop);
            for (int i = 0; i < N * N; i++) { current[i] = Half(current[i]); previous[i] = Half(previous[i]); }
            for (long s = 0; s < steps; s++)
            {
                RippleSimulation.Step(current, previous, next, N, N, k);
                for (int i = 0; i < N * N; i++) next[i] = Half(next[i]);
                float[] old = previous;
                previous = current;
                current = next;
                next = old;
            }
            return (current, previous);
        }

        static float Channel(float[] rgba, int cell, int c) => rgba[cell * 4 + c];

        [Test]
        public void TheShaderStepsADropAsTheCSharpReferenceDoes()
        {
            WaterRipples ripples = CreateWater();
            Frames(2, 1f / 60f);
            Assert.That(ripples.isRunning, Is.True, string.Join("\n", _logs));
            Assert.That(ripples.resolution, Is.EqualTo(new Vector2Int(N, N)));
            Assert.That(ripples.textureFormat, Is.EqualTo(GraphicsFormat.R16G16B16A16_SFloat));
            long before = ripples.stepCount;
            var point = new Vector3(0.021f, 0f, -0.013f);
            Assert.That(ripples.Drop(point, 2f, 0.015f), Is.True);
            Frames(40, 1f / 60f);
            long steps = (ripples.stepCount - before) * ripples.subSteps;
            Assert.That(steps, Is.EqualTo(80));

            Assert.That(RippleSources.TryCell(point, Vector3.zero, Vector3.right, Vector3.forward, Vector3.up, new Vector2(WaterSize, WaterSize), ripples.resolution, 1f, 0f, out Vector2 cell));
            Vector4 drop = RippleSources.Source(cell, 0.015f, new Vector2(WaterSize / N, WaterSize / N), 2f);
            var (h, previous) = Reference(drop, steps, ripples.coefficients);
            float[] gpu = _blits.Read(ripples.texture);
            float peak = h.Max(Math.Abs);
            Assert.That(peak, Is.GreaterThan(0.05f), "the ring is still there");
            var mismatches = new List<string>();
            float slopeScale = ripples.strength / (1000f * WaterSize / N);
            for (int y = 0; y < N; y++)
                for (int x = 0; x < N; x++)
                {
                    int i = y * N + x;
                    float l = h[y * N + Math.Max(x - 1, 0)], r = h[y * N + Math.Min(x + 1, N - 1)];
                    float d = h[Math.Max(y - 1, 0) * N + x], u = h[Math.Min(y + 1, N - 1) * N + x];
                    // The slope the last pass wrote is of the heights a step before the last (its input).
                    float pl = previous[y * N + Math.Max(x - 1, 0)], pr = previous[y * N + Math.Min(x + 1, N - 1)];
                    float pd = previous[Math.Max(y - 1, 0) * N + x], pu = previous[Math.Min(y + 1, N - 1) * N + x];
                    Vector2 slope = RippleSimulation.Gradient(pl, pr, pd, pu) * slopeScale;
                    Check(mismatches, "h", x, y, Channel(gpu, i, 0), h[i], 2e-3f * peak);
                    Check(mismatches, "h previous", x, y, Channel(gpu, i, 1), previous[i], 2e-3f * peak);
                    Check(mismatches, "slope x", x, y, Channel(gpu, i, 2), slope.x, 2e-3f * peak * slopeScale + 1e-3f * Math.Abs(slope.x));
                    Check(mismatches, "slope z", x, y, Channel(gpu, i, 3), slope.y, 2e-3f * peak * slopeScale + 1e-3f * Math.Abs(slope.y));
                }
            Assert.That(mismatches, Is.Empty, string.Join("\n", mismatches.Take(20)));
        }

        static void Check(List<string> mismatches, string what, int x, int y, float gpu, float reference, float tolerance)
        {
            if (float.IsFinite(gpu) && Math.Abs(gpu - reference) <= tolerance) return;
            mismatches.Add($"{what} at cell ({x}, {y}): gpu {gpu:G6}, reference {reference:G6}, tolerance {tolerance:G3}");
        }

        // The same fixed steps whatever the frame rate: 6 s at 30 and at 60 fps leave the very same texture (the 10 minutes
        // of the issue run on the CPU reference, RippleSimulationTests, and on the component's clock, WaterRipplesTests).
        [Test]
        public void At30And60FpsTheShaderLeavesTheSameSurface()
        {
            float[] Run(float step, int frames)
            {
                Engine.Reset();
                PlayModeEntry.Enter();
                GraphicsSettings.defaultRenderPipeline = UniversalRenderPipelineAsset.Create(ScriptableObject.CreateInstance<UniversalRendererData>());
                WaterRipples ripples = CreateWater();
                ripples.damping = 0.1f;
                ripples.edgeLoss = 0f;
                PlayerLoop.Frame(step);
                Assert.That(ripples.Drop(new Vector3(0.01f, 0f, 0.02f), 2f, 0.015f), Is.True);
                Frames(frames, step);
                Assert.That(ripples.stepCount, Is.EqualTo(60L * 6));
                return _blits.Read(ripples.texture);
            }
            float[] at30 = Run(1f / 30f, 30 * 6), at60 = Run(1f / 60f, 60 * 6);
            Assert.That(at30.Max(Math.Abs), Is.GreaterThan(0.01f), "the ring is still there");
            Assert.That(at60, Is.EqualTo(at30));
        }

        [Test]
        public void ABurstOf100DropsDrainsInBatchesAndLeavesNoNaN()
        {
            WaterRipples ripples = CreateWater();
            Frames(2, 1f / 60f);
            var random = new System.Random(100);
            for (int i = 0; i < 100; i++)
            {
                var p = new Vector3(((float)random.NextDouble() - 0.5f) * WaterSize, 0f, ((float)random.NextDouble() - 0.5f) * WaterSize);
                Assert.That(ripples.Drop(p, 20f * (float)random.NextDouble() - 10f, 0.001f + 0.05f * (float)random.NextDouble()), Is.True);
            }
            Assert.That(ripples.pendingSources, Is.EqualTo(100));
            Frames(1, 1f / 60f);
            Assert.That(ripples.pendingSources, Is.EqualTo(100 - WaterRipples.SourcesPerPass), "one batch of 16 per frame");
            Frames(120, 1f / 60f);
            Assert.That(ripples.pendingSources, Is.EqualTo(0));
            float[] gpu = _blits.Read(ripples.texture);
            Assert.That(gpu.All(float.IsFinite), "no NaN or infinity");
            Assert.That(gpu.Max(Math.Abs), Is.GreaterThan(0f));
        }

        // A device that renders to no RGBA half or float texture: one clear message, no texture, _RIPPLES off.
        [Test]
        public void WithoutARenderableFloatFormatTheRipplesSayWhyAndStayOff()
        {
            SystemInfo.unsupported.Add((GraphicsFormat.R16G16B16A16_SFloat, GraphicsFormatUsage.Render));
            SystemInfo.unsupported.Add((GraphicsFormat.R32G32B32A32_SFloat, GraphicsFormatUsage.Render));
            WaterRipples ripples = CreateWater();
            Frames(30, 1f / 60f);
            Assert.That(ripples.isRunning, Is.False);
            Assert.That(ripples.texture, Is.Null);
            Assert.That(_logs.Count(l => l.Contains(RippleTextureRules.Unsupported)), Is.EqualTo(1), string.Join("\n", _logs));
            Material water = ripples.GetComponent<WaterSurface>().runtimeMaterial;
            Assert.That(water.IsKeywordEnabled(ShaderIDs.KeywordRipples), Is.False);
        }

        [Test]
        public void OnlyHalfFloatMissingFallsBackToFloat()
        {
            SystemInfo.unsupported.Add((GraphicsFormat.R16G16B16A16_SFloat, GraphicsFormatUsage.Render));
            WaterRipples ripples = CreateWater();
            Frames(3, 1f / 60f);
            Assert.That(ripples.isRunning, Is.True);
            Assert.That(ripples.texture.graphicsFormat, Is.EqualTo(GraphicsFormat.R32G32B32A32_SFloat));
        }
    }
}
