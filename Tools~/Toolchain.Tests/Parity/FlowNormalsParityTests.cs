using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Vulkan;
using static SailingPlus.ARWater.Tools.Tests.Parity.ShaderReference;

namespace SailingPlus.ARWater.Tools.Tests.Parity
{
    // ARWaterFlowNormalTS (FlowNormals.hlsl) on the flow-map sample at its UV: both phases' normal-map samples and their
    // blend, with the caustics the map carries in B, on lavapipe with small synthetic maps, against Flow + WaterNormals'
    // references and a C# bilinear sampler.
    // The flow map is point-sampled at its texel centres (so the decoded flow and noise are exact); the normal map is
    // a smooth 32x32 wave, sampled linearly with repeat as the water's is, so 8-bit filtering stays within Half.
    public class FlowNormalsParityTests
    {
        const int FlowSize = 4, NormalSize = 32;
        static readonly SamplerDesc FlowSampler = SamplerDesc.PointClamp, NormalSampler = SamplerDesc.LinearRepeat;

        ParityRunner _runner;
        GpuTexture _flowMap, _normalMap;

        [OneTimeSetUp]
        public void Compile()
        {
            _runner = new ParityRunner("FlowNormals.comp.hlsl");
            _flowMap = _runner.Texture(FlowSize, FlowSize, FlowTexels);
            _normalMap = _runner.Texture(NormalSize, NormalSize, NormalTexels);
        }

        [OneTimeTearDown]
        public void Release()
        {
            _flowMap?.Dispose();
            _normalMap?.Dispose();
            _runner?.Dispose();
        }

        // Flow (r, g) around 128 (no flow) in both directions, noise (a) over its range, per texel.
        static readonly byte[] FlowTexels = Enumerable.Range(0, FlowSize * FlowSize).SelectMany(i => new[]
        {
            (byte)(32 + 64 * (i % 4)), (byte)(224 - 64 * (i / 4)), (byte)0, (byte)((i * 97) % 256),
        }).ToArray();

        // A slope up to ~0.35 along a wave with the texture's period (so the map tiles), as the shipped map stores it:
        // the normal's x and y at z = 1 in RG; in B caustics along another wave, and A (unread) at 0.
        static readonly byte[] NormalTexels = Enumerable.Range(0, NormalSize * NormalSize).SelectMany(i =>
        {
            double x = 2 * Math.PI * ((i % NormalSize) + 0.5) / NormalSize, y = 2 * Math.PI * ((i / NormalSize) + 0.5) / NormalSize;
            double nx = 0.35 * Math.Sin(x + 0.5 * Math.Cos(y)), ny = 0.3 * Math.Cos(y - x);
            double caustics = 0.5 + 0.45 * Math.Sin(2 * x - y);
            static byte Encode(double n) => (byte)Math.Round((n * 0.5 + 0.5) * 255);
            return new[] { Encode(nx), Encode(ny), (byte)Math.Round(caustics * 255), (byte)0 };
        }).ToArray();

        // Vulkan's sampling formulas (texel centres at half-integers, row 0 at v = 0), RGBA8 as unorm.
        static double[] Sample(byte[] texels, int size, double u, double v, SamplerDesc sampler)
        {
            int Wrap(int i) => sampler.Wrap == TextureWrap.Repeat ? ((i % size) + size) % size : Math.Clamp(i, 0, size - 1);
            double Texel(int x, int y, int c) => texels[(Wrap(y) * size + Wrap(x)) * 4 + c] / 255.0;
            double tx = u * size, ty = v * size;
            if (sampler.Filter == TextureFilter.Point)
                return Enumerable.Range(0, 4).Select(c => Texel((int)Math.Floor(tx), (int)Math.Floor(ty), c)).ToArray();
            double fx = tx - 0.5, fy = ty - 0.5;
            int x0 = (int)Math.Floor(fx), y0 = (int)Math.Floor(fy);
            double a = fx - x0, b = fy - y0;
            return Enumerable.Range(0, 4).Select(c => (1 - a) * (1 - b) * Texel(x0, y0, c) + a * (1 - b) * Texel(x0 + 1, y0, c)
                                                      + (1 - a) * b * Texel(x0, y0 + 1, c) + a * b * Texel(x0 + 1, y0 + 1, c)).ToArray();
        }

        // The function's steps in C#; phaseOffsetB is 0.5 in the shader (a planted mistake passes another).
        static Expected Reference(float[] r, float phaseOffsetB = 0.5f, bool swapFlow = false, bool storedZ = false,
                                  int causticsChannel = 2, bool causticsPhaseAOnly = false)
        {
            var flowSample = Sample(FlowTexels, FlowSize, r[0], r[1], FlowSampler);
            var (fu, fv) = DecodeFlow(flowSample[swapFlow ? 1 : 0], flowSample[swapFlow ? 0 : 1]);
            fu *= r[3];
            fv *= r[3];
            float noise = (float)flowSample[3];
            D3 Normal(double u, double v)
            {
                var p = Sample(NormalTexels, NormalSize, u, v, NormalSampler);
                // The slope (ARWaterUnpackNormalRG): z = 1; a planted mistake reads B as z.
                double z = storedZ ? p[2] * 2 - 1 : 1;
                return new D3((p[0] * 2 - 1) * r[11], (p[1] * 2 - 1) * r[11], z);
            }
            var a = FlowUVW(r[0], r[1], fu, fv, r[8], r[9], r[5], r[6], r[10], r[2], r[4], noise, 0f);
            var b = FlowUVW(r[0], r[1], fu, fv, r[8], r[9], r[5], r[6], r[10], r[2], r[4], noise, phaseOffsetB);
            var n = BlendFlowNormals(Normal(a.u, a.v), a.weight, Normal(b.u, b.v), b.weight);
            double causticsA = Sample(NormalTexels, NormalSize, a.u, a.v, NormalSampler)[causticsChannel];
            double causticsB = Sample(NormalTexels, NormalSize, b.u, b.v, NormalSampler)[causticsChannel];
            double caustics = causticsPhaseAOnly ? causticsA : causticsA * a.weight + causticsB * b.weight;
            return Expected.Of(n.X, n.Y, n.Z, caustics);
        }

        // Every flow texel's centre, phases across the cycle incl. the wrap, two jump bases, tiling, flow strength
        // (0 = the normal map scrolled by the jump alone) and normal strength.
        // lavapipe filters RGBA8 in 8-bit fixed point: the filtered texel is off by up to one 8-bit step per channel
        // (measured 2.6e-3 at an exact half-texel), 2/255 in the unpacked normal, on top of Half.
        static readonly Tolerance EightBitFiltering = new Tolerance(Tolerance.Half.Absolute + 2.0 / 255, Tolerance.Half.Relative);

        public static ParityCase Case() => new ParityCase("ARWaterFlowNormalTS", ShaderFunction.FlowNormalTS, EightBitFiltering,
            (from texel in Enumerable.Range(0, FlowSize * FlowSize)
             from phase in new[] { 0f, 0.1f, 0.25f, 0.5f, 0.75f, 0.9f, 0.9999f }
             from jumpBase in new[] { (0f, 0f), (0.37f, 0.81f) }
             from tiling in new[] { 1f, 3f }
             from flowStrength in new[] { 0f, 0.1f }
             from normalStrength in new[] { 1f, 0.5f }
             select new[]
             {
                 (texel % FlowSize + 0.5f) / FlowSize, (texel / FlowSize + 0.5f) / FlowSize, tiling, flowStrength,
                 phase, jumpBase.Item1, jumpBase.Item2, 0f,
                 0.24f, 0.2f, -0.5f, normalStrength,
             }).ToList(),
            r => Reference(r));

        float[][] Run(ParityCase parity) => _runner.Run(parity.Function, parity.Records,
            set => set.Texture(3, _flowMap).Sampler(4, FlowSampler).Texture(5, _normalMap).Sampler(6, NormalSampler));

        static string Report(List<string> mismatches) =>
            $"{mismatches.Count} mismatches, first ones:\n" + string.Join("\n", mismatches.Take(12));

        [Test]
        public void MatchesTheReference()
        {
            var parity = Case();
            var mismatches = parity.Compare(Run(parity));
            Assert.That(mismatches, Is.Empty, Report(mismatches));
        }

        // The maps and the grid make the phases and the flow matter (so a pass means something): the normal map
        // varies, the two phases read different normals, and the flow texels decode to flows in both directions.
        [Test]
        public void GridMakesThePhasesAndTheFlowMatter()
        {
            var parity = Case();
            int differ = parity.Records.Count(r =>
            {
                var right = Reference(r).Components;
                var oneSample = Reference(r, phaseOffsetB: 0f).Components;
                return Math.Abs(right[0].Value - oneSample[0].Value) + Math.Abs(right[1].Value - oneSample[1].Value) > 0.05;
            });
            Assert.That(differ, Is.GreaterThan(parity.Records.Count / 4), "phase B's normal differs clearly from phase A's");
            var flows = Enumerable.Range(0, FlowSize * FlowSize).Select(i => DecodeFlow(FlowTexels[i * 4] / 255.0, FlowTexels[i * 4 + 1] / 255.0)).ToList();
            Assert.That(flows.Any(f => f.x < -0.4) && flows.Any(f => f.x > 0.4) && flows.Any(f => f.y < -0.4) && flows.Any(f => f.y > 0.4), "flows both ways");
        }

        public static IEnumerable<TestCaseData> Perturbations()
        {
            yield return new TestCaseData((Func<float[], Expected>)(r => Reference(r, phaseOffsetB: 0f)))
                .SetName("Perturbed FlowNormalTS: phase B at phase offset 0, not 0.5");
            yield return new TestCaseData((Func<float[], Expected>)(r => Reference(r, swapFlow: true)))
                .SetName("Perturbed FlowNormalTS: the flow map's r and g swapped");
            yield return new TestCaseData((Func<float[], Expected>)(r => Reference(r, storedZ: true)))
                .SetName("Perturbed FlowNormalTS: z read from B, not the slope's 1");
            yield return new TestCaseData((Func<float[], Expected>)(r => Reference(r, causticsChannel: 0)))
                .SetName("Perturbed FlowNormalTS: caustics read from R, not B");
            yield return new TestCaseData((Func<float[], Expected>)(r => Reference(r, causticsPhaseAOnly: true)))
                .SetName("Perturbed FlowNormalTS: caustics of phase A alone, not blended");
        }

        [TestCaseSource(nameof(Perturbations))]
        public void WrongReferenceIsCaught(Func<float[], Expected> wrongReference)
        {
            var parity = Case();
            var results = Run(parity);
            Assert.That(parity.Compare(results), Is.Empty, "the right reference agrees");
            Assert.That(parity.Compare(results, wrongReference), Is.Not.Empty, "the wrong reference must be reported");
        }
}
}
