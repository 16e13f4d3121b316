using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Preview;
using SailingPlus.ARWater.Tools.Preview.Scene;
using UnityEngine;
using static SailingPlus.ARWater.Tools.Tests.Parity.ShaderReference;

namespace SailingPlus.ARWater.Tools.Tests.Parity
{
    // Each ShaderLibrary function compiled by glslang and run on lavapipe over a deterministic grid, against
    // the C# reference of DESIGN.md. Runs in CI; without Vulkan it fails with the install hint.
    public class ShaderLibraryParityTests
    {
        ParityRunner _runner;

        [OneTimeSetUp]
        public void Compile() => _runner = new ParityRunner();

        [OneTimeTearDown]
        public void Release() => _runner?.Dispose();

        public static IEnumerable<ParityCase> Cases() => ParityCases.All();

        static string Report(List<string> mismatches) =>
            $"{mismatches.Count} mismatches, first ones:\n" + string.Join("\n", mismatches.Take(12));

        [TestCaseSource(nameof(Cases))]
        public void MatchesTheReference(ParityCase parity)
        {
            Assert.That(parity.Records.Count, Is.GreaterThan(0));
            var results = _runner.Run(parity.Function, parity.Records);
            var mismatches = parity.Compare(results);
            Assert.That(mismatches, Is.Empty, Report(mismatches));
        }

        // The grids reach the branches and edges they are meant to (so a pass means something).
        [Test]
        public void GridsReachTheEdgeCases()
        {
            static int Count(ParityCase c, int component, Func<double, bool> where) =>
                c.Records.Select(c.Reference).Count(e => e.Components.Length > component && e.Components[component] is double v && where(v));

            var flow = ParityCases.FlowUVW();
            Assert.That(Count(flow, 2, w => w == 0), Is.GreaterThan(0), "flow weight 0 (phase wrap)");
            Assert.That(Count(flow, 2, w => w == 1), Is.GreaterThan(0), "flow weight 1 (mid-phase)");
            var blend = ParityCases.BlendFlowNormals();
            Assert.That(blend.Records.Count(r => r[3] != r[7] && Math.Abs(r[3] + r[7] - 1) < 1e-6 && D3.Dot(D3.Of(r, 0) - D3.Of(r, 4), D3.Of(r, 0) - D3.Of(r, 4)) > 0.01),
                Is.GreaterThan(100), "normal blend: unequal weights summing to 1 over two different normals");
            var vertex = ParityCases.BackgroundUVVertex();
            Assert.That(Count(vertex, 0, uw => true), Is.GreaterThan(100), "background hits (u w compared)");
            Assert.That(vertex.Records.Select(vertex.Reference).Count(e => e.Components[0] == null), Is.GreaterThan(100), "background misses");
            Assert.That(Count(vertex, 2, w => w > 0), Is.GreaterThan(100), "mirrored rays leaving the plane");
            Assert.That(Count(vertex, 3, side => side < 0), Is.GreaterThan(100), "water points behind the plane");
            var quad = ParityCases.BackgroundUVFragment();
            var expected = quad.Records.Select(quad.Reference).ToList();
            foreach (var (u, v) in new[] { (0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0) })
                Assert.That(expected.Count(e => e.Components[0] == u && e.Components[1] == v), Is.GreaterThan(10), $"background quad corner ({u}, {v})");
            Assert.That(Count(quad, 0, u => u > 0 && u < 1), Is.GreaterThan(100), "inside the quad");
            Assert.That(Count(quad, 2, v => v == 0), Is.GreaterThan(100), "off the quad (and on its edges)");
            Assert.That(Count(quad, 2, v => v > 0 && v < 1), Is.GreaterThan(100), "inside the edge fade");
            Assert.That(Count(quad, 2, v => v == 1), Is.GreaterThan(100), "fully visible");
            foreach (var uv in new[] { ParityCases.RefractionUV(), ParityCases.ScreenUV() })
            {
                Assert.That(Count(uv, 0, u => u == 0), Is.GreaterThan(0), uv.Name + " at the left edge");
                Assert.That(Count(uv, 0, u => u == 1), Is.GreaterThan(0), uv.Name + " at the right edge");
            }
            var fresnel = ParityCases.FresnelSchlick();
            Assert.That(Count(fresnel, 0, f => f == 1), Is.GreaterThan(0), "grazing Fresnel = 1");
            var specular = ParityCases.Specular();
            Assert.That(Count(specular, 1, g => g == 0), Is.GreaterThan(1000), "no glint (light off, below the horizon, behind, strength 0)");
            Assert.That(Count(specular, 1, g => g > 30), Is.GreaterThan(20), "at the peak of a sharp lobe ((512 + 8) / 8 = 65 times the light)");
            Assert.That(Count(specular, 1, g => g > 1e-3 && g < 30), Is.GreaterThan(1000), "on the flanks");
            var edge = ParityCases.DepthEdge();
            Assert.That(Count(edge, 0, e => e == 0), Is.GreaterThan(10), "hidden: the real surface beyond the band in front");
            Assert.That(Count(edge, 0, e => e > 0 && e < 1), Is.GreaterThan(10), "inside the soft edge");
            Assert.That(Count(edge, 0, e => e == 1), Is.GreaterThan(10), "on the surface or behind it");
            var virtualCase = ParityCases.VirtualInFront();
            Assert.That(Count(virtualCase, 0, v => v == 1), Is.GreaterThan(10), "a virtual object in front of the water");
            Assert.That(virtualCase.Records.Count(r => r[4] == 1 && r[0] <= r[2] && virtualCase.Reference(r).Components[0] == 0), Is.GreaterThan(10),
                "the real world in front of the water (within the tolerance): not virtual");
            Assert.That(virtualCase.Records.Count(r => r[4] == 1 && r[1] < r[3] && r[0] <= r[2]), Is.GreaterThan(10), "the real world unknown, a virtual object in front");
            var cover = ParityCases.AbsorbedCover();
            Assert.That(cover.Records.Count(r => r[0] >= 0 && r[0] < 1 && r[2] > 0 && r[1] > 0 && cover.Reference(r).Components[0] > Math.Max(r[0], 0) + 0.01),
                Is.GreaterThan(10), "the cover grows with the thickness");
            // Degenerate input, which must not give NaN (the comparison rejects a non-finite result).
            Assert.That(ParityCases.Thickness().Records.Count(r => r[1] == 0 && r[2] == 0), Is.GreaterThan(0), "water eye depth 0 at distance 0");
            Assert.That(edge.Records.Count(r => r[2] == 0 && r[1] == 0), Is.GreaterThan(0), "bias 0 at distance 0: no band at all");
            Assert.That(ParityCases.DepthTestPosition().Records.Count(r => r[3] == 0), Is.GreaterThan(0), "bias 0");
            var known = ParityCases.DepthKnown();
            Assert.That(Count(known, 0, k => k == 0), Is.EqualTo(2), "the far value of each convention is unknown");
            Assert.That(Count(known, 0, k => k == 1), Is.GreaterThan(10), "every other depth is known");
            var refractionScale = ParityCases.DepthRefraction();
            Assert.That(Count(refractionScale, 0, m => m == 1), Is.GreaterThan(5), "the paper's offset on the surface");
            Assert.That(Count(refractionScale, 0, m => m > 1.9), Is.GreaterThan(5), "deep water, near twice the offset");
        }

        [Test]
        public void FlowWeightsOfBothPhasesSumToOne()
        {
            var flow = ParityCases.FlowUVW();
            var phaseA = flow.Records.Where(r => r[12] == 0f).ToList();
            var phaseB = phaseA.Select(r => r.Take(12).Append(0.5f).ToArray()).ToList();
            var a = _runner.Run(ShaderFunction.FlowUVW, phaseA);
            var b = _runner.Run(ShaderFunction.FlowUVW, phaseB);
            for (int i = 0; i < a.Length; i++)
            {
                Assert.That(a[i][2] + b[i][2], Is.EqualTo(1f).Within(1e-6f), $"phase {phaseA[i][10]}, noise {phaseA[i][11]}");
                Assert.That(a[i][2], Is.InRange(0f, 1f));
            }
        }

        // A deliberately wrong reference must make the comparison fail: the grids and tolerances can tell
        // the right math from a plausible mistake.
        public static IEnumerable<TestCaseData> Perturbations()
        {
            var flow = ParityCases.FlowUVW();
            yield return new TestCaseData(flow, (Func<float[], Expected>)(r =>
            {
                var right = flow.Reference(r);
                double progress = Frac((float)((float)(r[10] + r[11]) + r[12]));
                return right with { Components = new[] { right.Components[0], right.Components[1], progress } };
            })).SetName("Perturbed FlowUVW: weight p instead of 1 - |1 - 2p|");

            yield return new TestCaseData(flow, (Func<float[], Expected>)(r =>
            {
                var (u, v, w) = ShaderReference.FlowUVW(r[0], r[1], r[2], r[3], r[4], r[5], 0, 0, r[8], r[9], r[10], r[11], r[12]);
                return new Expected(new double?[] { u, v, w }, 1 + Math.Abs(u) + Math.Abs(v));
            })).SetName("Perturbed FlowUVW: jumpBase (the CPU-wrapped jump) ignored");

            var blend = ParityCases.BlendFlowNormals();
            yield return new TestCaseData(blend, (Func<float[], Expected>)(r =>
            {
                var n = ShaderReference.BlendFlowNormals(D3.Of(r, 0), r[7], D3.Of(r, 4), r[3]);
                return Expected.Of(n.X, n.Y, n.Z);
            })).SetName("Perturbed BlendFlowNormals: the phases' weights swapped");

            yield return new TestCaseData(blend, (Func<float[], Expected>)(r =>
            {
                var n = D3.Of(r, 0) * r[3] + D3.Of(r, 4) * r[7];
                return Expected.Of(n.X, n.Y, Math.Max(n.Z, 1e-3));
            })).SetName("Perturbed BlendFlowNormals: the blend not normalised");

            var refraction = ParityCases.RefractionUV();
            yield return new TestCaseData(refraction, (Func<float[], Expected>)(r =>
            {
                var (u, v) = OffsetUV(r[0], r[1], -D3.Of(r, 4), r[2]);
                return Expected.Of(u, v);
            })).SetName("Perturbed RefractionUV: normal offset sign flipped");

            yield return new TestCaseData(refraction, (Func<float[], Expected>)(r =>
                Expected.Of(r[0] + r[4] * r[2], r[1] + r[6] * r[2]))).SetName("Perturbed RefractionUV: no clamp to the screen");

            var fresnel = ParityCases.FresnelSchlick();
            yield return new TestCaseData(fresnel, (Func<float[], Expected>)(r =>
                Expected.Of(r[1] + (1 - r[1]) * Math.Pow(1 - Saturate(r[0]), 4)))).SetName("Perturbed FresnelSchlick: power 4");

            var quad = ParityCases.BackgroundUVFragment();
            yield return new TestCaseData(quad, (Func<float[], Expected>)(r =>
            {
                var swapped = (float[])r.Clone();
                (swapped[0], swapped[1], swapped[4], swapped[5]) = (r[1], r[0], r[5], r[4]);
                Array.Copy(r, 12, swapped, 16, 4);
                Array.Copy(r, 16, swapped, 12, 4);
                return ParityCases.BackgroundUVFragmentReference(swapped);
            })).SetName("Perturbed BackgroundUVFragment: U and V swapped");

            yield return new TestCaseData(quad, (Func<float[], Expected>)(r =>
            {
                var right = ParityCases.BackgroundUVFragmentReference(r);
                return right.Components[0] == null ? right : right with { Components = new[] { right.Components[0], 1 - right.Components[1], right.Components[2] } };
            })).SetName("Perturbed BackgroundUVFragment: the camera image upside down (1 - v)");

            yield return new TestCaseData(quad, (Func<float[], Expected>)(r =>
            {
                var unmoved = (float[])r.Clone();
                unmoved[4] = unmoved[5] = 0f;
                return ParityCases.BackgroundUVFragmentReference(unmoved);
            })).SetName("Perturbed BackgroundUVFragment: the ripples' offset ignored");

            var background = ParityCases.BackgroundUVVertex();
            yield return new TestCaseData(background, (Func<float[], Expected>)(r =>
            {
                var mirrored = (float[])r.Clone();
                mirrored[9] = -mirrored[9]; // reflect about a normal with y flipped
                return background.Reference(mirrored);
            })).SetName("Perturbed BackgroundUVVertex: normal y sign flipped");

            var specular = ParityCases.Specular();
            yield return new TestCaseData(specular, (Func<float[], Expected>)(r =>
            {
                // Phong: the view direction reflected about the normal, against the light, with the same exponent.
                D3 n = D3.Of(r, 0), v = D3.Of(r, 4), l = D3.Of(r, 8);
                var reflected = n * (2 * D3.Dot(n, v)) - v;
                double e = Math.Max(r[16], 1);
                double g = Math.Pow(Saturate(D3.Dot(reflected, l)), e) * (e + 8) / 8 * Saturate(D3.Dot(n, l)) * Math.Max(r[17], 0);
                return new Expected(new double?[] { r[12] * g, r[13] * g, r[14] * g }, 1 + e / 8);
            })).SetName("Perturbed Specular: Phong (reflected view) instead of Blinn-Phong (half vector)");

            yield return new TestCaseData(specular, (Func<float[], Expected>)(r =>
            {
                var right = ParityCases.SpecularReference(r);
                double e = Math.Max(r[16], 1);
                return right with { Components = right.Components.Select(c => c * 8 / (e + 8)).ToArray() };
            })).SetName("Perturbed Specular: lobe not normalised ((e + 8) / 8 missing)");

            yield return new TestCaseData(specular, (Func<float[], Expected>)(r =>
            {
                var right = ParityCases.SpecularReference(r);
                double nl = Saturate(D3.Dot(D3.Of(r, 0), D3.Of(r, 8)));
                return right with { Components = right.Components.Select(c => nl > 0 ? c / nl : c).ToArray() };
            })).SetName("Perturbed Specular: no n.l (light from behind the waves)");

            var pull = ParityCases.DepthTestPosition();
            yield return new TestCaseData(pull, (Func<float[], Expected>)(r =>
            {
                D3 p = D3.Of(r, 0);
                var q = p + (p - D3.Of(r, 4)) * Saturate(r[3]);
                return Expected.Of(q.X, q.Y, q.Z);
            })).SetName("Perturbed DepthTestPosition: pulled away from the camera");

            var thickness = ParityCases.Thickness();
            yield return new TestCaseData(thickness, (Func<float[], Expected>)(r =>
                Expected.Of(r[0] - r[1]))).SetName("Perturbed Thickness: eye depths subtracted, not scaled along the view ray");

            var edge = ParityCases.DepthEdge();
            yield return new TestCaseData(edge, (Func<float[], Expected>)(r =>
                Expected.Of(Saturate(2 + 2 * r[0] / Math.Max(r[2], 1e-5))))).SetName("Perturbed DepthEdge: band not scaled by the distance");
            yield return new TestCaseData(edge, (Func<float[], Expected>)(r =>
                Expected.Of(Saturate(1 + r[0] / Math.Max(r[2] * r[1], 1e-5))))).SetName("Perturbed DepthEdge: fading from the surface on (depth noise dims the water)");

            var refractionScale = ParityCases.DepthRefraction();
            yield return new TestCaseData(refractionScale, (Func<float[], Expected>)(r =>
                Expected.Of(1 + Math.Max(r[0], 0) / Math.Max(r[1], 1e-4)))).SetName("Perturbed DepthRefraction: linear in the thickness, unbounded");

            var known = ParityCases.DepthKnown();
            yield return new TestCaseData(known, (Func<float[], Expected>)(r =>
                Expected.Of(r[0] != 0 ? 1 : 0))).SetName("Perturbed DepthKnown: raw depth 0 taken as the far value whatever the API (GLES writes 1)");

            var cover = ParityCases.AbsorbedCover();
            yield return new TestCaseData(cover, (Func<float[], Expected>)(r =>
                Expected.Of(Saturate(r[0])))).SetName("Perturbed AbsorbedCover: the paper's constant cover (thickness ignored)");

            var lit = ParityCases.CausticsLit();
            yield return new TestCaseData(lit, (Func<float[], Expected>)(r =>
            {
                // The paper's blend: the caustics painted over what is behind by alpha = saturate(r + g + b).
                double c = Math.Max(r[3], 0) * Math.Max(r[4], 0);
                double alpha = Saturate(3 * c);
                return Expected.Of(r[0] * (1 - alpha) + c * r[8] * alpha, r[1] * (1 - alpha) + c * r[9] * alpha, r[2] * (1 - alpha) + c * r[10] * alpha);
            })).SetName("Perturbed CausticsLit: painted over by alpha (the paper's blend), not added as light");

            var unleaked = ParityCases.UnleakedUV();
            yield return new TestCaseData(unleaked, (Func<float[], Expected>)(r =>
                Expected.Of(r[0], r[1]))).SetName("Perturbed UnleakedUV: always the refracted UV (today's leak)");
            yield return new TestCaseData(unleaked, (Func<float[], Expected>)(r =>
            {
                var (u, v) = ShaderReference.UnleakedUV(r[0], r[1], r[2], r[3], r[4], r[5], 0);
                return Expected.Of(u, v);
            })).SetName("Perturbed UnleakedUV: no tolerance (the real surface under the water counts as in front)");

            var outline = ParityCases.OutlineFade();
            yield return new TestCaseData(outline, (Func<float[], Expected>)(r =>
                Expected.Of(Saturate(Math.Min(Math.Min(r[0], 1 - r[0]), Math.Min(r[1], 1 - r[1])) / Math.Max(r[2], 1e-4)))))
                .SetName("Perturbed OutlineFade: linear ramp, not smooth");

            var reflectionCover = ParityCases.ReflectionCover();
            yield return new TestCaseData(reflectionCover, (Func<float[], Expected>)(r =>
                Expected.Of(r[0]))).SetName("Perturbed ReflectionCover: alpha ignored (empty texels reflect black)");

            var depthUV = ParityCases.EnvironmentDepthUV();
            yield return new TestCaseData(depthUV, (Func<float[], Expected>)(r =>
                Expected.Of(r[0] * r[4] + r[1] * r[8] + r[6], r[0] * r[5] + r[1] * r[9] + r[10])))
                .SetName("Perturbed EnvironmentDepthUV: the display transform applied as a column vector (transposed)");

            var virtualInFront = ParityCases.VirtualInFront();
            yield return new TestCaseData(virtualInFront, (Func<float[], Expected>)(r =>
                Expected.Of(ShaderReference.VirtualInFront(r[0], r[1], r[2], 0, r[4]))))
                .SetName("Perturbed VirtualInFront: the near plane ignored (no estimate, or nearer than it, counts as the real world)");
            yield return new TestCaseData(virtualInFront, (Func<float[], Expected>)(r =>
                Expected.Of(ShaderReference.VirtualInFront(r[0], r[1], r[2] * 1.2, r[3], r[4]))))
                .SetName("Perturbed VirtualInFront: virtual objects behind the water hide it too");

            var caustics = ParityCases.CausticsRay();
            yield return new TestCaseData(caustics, (Func<float[], Expected>)(r =>
            {
                var ray = ShaderReference.CausticsRay(D3.Of(r, 0), 1 / r[3]);
                return Expected.Of(ray.X, ray.Y, ray.Z);
            })).SetName("Perturbed CausticsRay: eta instead of 1 / eta");
        }

        [TestCaseSource(nameof(Perturbations))]
        public void WrongReferenceIsCaught(ParityCase parity, Func<float[], Expected> wrongReference)
        {
            var results = _runner.Run(parity.Function, parity.Records);
            Assert.That(parity.Compare(results), Is.Empty, "the right reference agrees");
            Assert.That(parity.Compare(results, wrongReference), Is.Not.Empty, "the wrong reference must be reported");
        }

        // DESIGN "Time", end to end: WaterClock.FlowPhase on the CPU (double) + ARWaterFlowUVW on the GPU equal
        // Catlike Coding's FlowUVW at the unwrapped time, mod 1 in UV (phase B shifted by the constant
        // phaseOffset * jump), at t = 0 and a day later, though the day's time never reaches the GPU.
        [TestCase(0.0)]
        [TestCase(0.37)]
        [TestCase(86400.0)]
        [TestCase(86400.61)]
        public void CpuPhaseAndShaderFlowEqualCatlikeAtTheUnwrappedTime(double seconds)
        {
            const float speed = 0.25f, flowOffset = -0.5f, tiling = 3f;
            var jump = new Vector2(0.24f, 0.2f);
            Vector4 phase = WaterClock.FlowPhase(seconds, speed, jump);
            var inputs = (from uv in new[] { (0f, 0f), (0.3f, 0.7f), (1f, 1f) }
                          from flow in new[] { (-0.1f, -0.1f), (0.1f, -0.05f), (0f, 0f) }
                          from noise in new[] { 0f, 0.25f, 0.5f, 0.8f, 1f }
                          from phaseOffset in new[] { 0f, 0.5f }
                          select (uv, flow, noise, phaseOffset)).ToList();
            var records = inputs.Select(i => new[]
            {
                i.uv.Item1, i.uv.Item2, i.flow.Item1, i.flow.Item2, jump.x, jump.y, phase.y, phase.z,
                flowOffset, tiling, phase.x, i.noise, i.phaseOffset,
            }).ToList();
            var results = _runner.Run(ShaderFunction.FlowUVW, records);

            static double Mod1Distance(double a, double b) => Math.Abs(Frac(a - b + 0.5) - 0.5);
            for (int k = 0; k < inputs.Count; k++)
            {
                var i = inputs[k];
                double time = seconds * speed + i.noise;
                var (u, v, w) = CatlikeFlowUVW(i.uv.Item1, i.uv.Item2, i.flow.Item1, i.flow.Item2, jump.x, jump.y, flowOffset, tiling, time, i.phaseOffset > 0);
                u += i.phaseOffset * jump.x;
                v += i.phaseOffset * jump.y;
                string at = $"t = {seconds} s, uv {i.uv}, flow {i.flow}, noise {i.noise}, phase {(i.phaseOffset > 0 ? "B" : "A")}";
                Assert.That(Mod1Distance(results[k][0], u), Is.LessThan(5e-5), "u " + at);
                Assert.That(Mod1Distance(results[k][1], v), Is.LessThan(5e-5), "v " + at);
                Assert.That(results[k][2], Is.EqualTo(w).Within(5e-5), "weight " + at);
            }
        }

        // The background quad as PlanarReflection and BackgroundPlane place it for the preview's phone poses (and
        // some turned and rolled ones), with the components' defaults: pose on the orbit, size covering the
        // mirrored view, and the UV covectors the analytic tier gets.
        public static IEnumerable<TestCaseData> Phones()
        {
            var settings = new FrameSettings();
            var extra = new[]
            {
                new CameraPose { Name = "turned", Position = new Vector3(-1.3f, 0.8f, 0.4f), Target = new Vector3(0.1f, 0f, -0.1f) },
                new CameraPose { Name = "rolled", Position = new Vector3(0.6f, 0.5f, 1.2f), Target = Vector3.zero, Roll = 25f, PrincipalOffset = new Vector2(-0.03f, 0.02f) },
            };
            foreach (var pose in CameraPath.All.Concat(extra))
                yield return new TestCaseData(pose, settings.BackgroundRadius, settings.BackgroundHeight, settings.BackgroundMinimumSize).SetArgDisplayNames(pose.Name);
        }

        static (Vector3 camera, Matrix4x4 viewProjection, Matrix4x4 mirrorView, Vector4 water, Pose plane, Vector2 size, Vector4 u, Vector4 v) Place(CameraPose phone, float radius, float height, float minimumSize)
        {
            var waterSize = new Vector2(1.2f, 1.2f);
            Assert.That(PlanarReflectionMath.TryMakePlane(Vector3.zero, Vector3.up, out Vector4 water), Is.True);
            Matrix4x4 view = Matrix4x4.Scale(new Vector3(1f, 1f, -1f)) * Matrix4x4.TRS(phone.Position, phone.Rotation, Vector3.one).inverse;
            Matrix4x4 projection = UnityCamera.ArProjection(phone.VerticalFov, 270f / 600f, phone.PrincipalOffset, phone.Near, phone.Far);
            Pose plane = BackgroundOrbit.PlanePose(Vector3.zero, Vector3.up, BackgroundOrbit.Radius(radius, waterSize), height, phone.Rotation);
            Vector2 size = BackgroundOrbit.ReflectedPlaneSize(plane, view, projection, water, minimumSize);
            BackgroundOrbit.PlaneUVMapping(plane, size, out Vector4 u, out Vector4 v);
            return (phone.Position, projection * view, PlanarReflectionMath.ReflectedWorldToCamera(view, water), water, plane, size, u, v);
        }

        // ARWaterBackgroundUVVertex's record for the flat water y = 0 (normal up).
        static float[] VertexRecord(Vector3 p, Vector3 camera, Vector4 plane, Vector4 u, Vector4 v) => new[]
        {
            p.x, p.y, p.z, 0f, camera.x, camera.y, camera.z, 0f, 0f, 1f, 0f, 0f, plane.x, plane.y, plane.z, plane.w, u.x, u.y, u.z, u.w, v.x, v.y, v.z, v.w,
        };

        // ARWaterBackgroundUVFragment's record for an interpolated vertex output, no offset.
        static float[] FragmentRecord(float[] homogeneous, float fade) => new[] { homogeneous[0], homogeneous[1], homogeneous[2], homogeneous[3], 0f, 0f, fade, 0f };

        // Both stages at one water point, as the rasterizer gives a vertex's own value: (u, v, visibility).
        float[][] AnalyticLookup(IEnumerable<Vector3> waterPoints, Vector3 camera, Vector4 plane, Vector4 u, Vector4 v, float fade)
        {
            var vertex = _runner.Run(ShaderFunction.BackgroundUVVertex, waterPoints.Select(p => VertexRecord(p, camera, plane, u, v)).ToList());
            return _runner.Run(ShaderFunction.BackgroundUVFragment, vertex.Select(h => FragmentRecord(h, fade)).ToList());
        }

        // End to end, C# and HLSL: BackgroundOrbit.PlaneUVMapping's covectors through the analytic tier's two stages
        // give the quad the preview draws (Shapes.VerticalQuad, a Unity Quad, under the pose and size BackgroundPlane
        // gives it) its own mesh UVs, at the corners and inside, where the water mirrors them: each quad point is
        // looked up from the water point where the camera's mirrored ray towards it crosses the water.
        [TestCaseSource(nameof(Phones))]
        public void PlaneUVMappingAndTheShaderGiveTheQuadItsMeshUVs(CameraPose phone, float radius, float height, float minimumSize)
        {
            var (camera, _, _, _, plane, size, u, v) = Place(phone, radius, height, minimumSize);
            Vector4 analytic = BackgroundOrbit.AnalyticPlane(plane);
            Matrix4x4 quadToWorld = Matrix4x4.TRS(plane.position, plane.rotation, new Vector3(size.x, size.y, 1f));
            MeshData quad = Shapes.VerticalQuad(Vector2.one);
            var points = quad.Positions.Zip(quad.Uvs, (p, uv) => (p, uv)).ToList();
            for (float x = 0.1f; x < 1f; x += 0.2f)
                for (float y = 0.1f; y < 1f; y += 0.2f)
                    points.Add((new Vector3(x - 0.5f, y - 0.5f, 0f), new Vector2(x, y)));
            // The water only mirrors what is above it.
            var mirror = new Vector3(camera.x, -camera.y, camera.z);
            var seen = points.Select((p, i) => (p.p, p.uv, i, hit: quadToWorld.MultiplyPoint(p.p))).Where(q => q.hit.y > 1e-3f).ToList();
            var waterPoints = seen.Select(q => mirror + (q.hit - mirror) * (mirror.y / (mirror.y - q.hit.y))).ToList();
            var results = AnalyticLookup(waterPoints, camera, analytic, u, v, 0.1f);
            Assert.That(seen.Count(q => q.i >= quad.VertexCount), Is.AtLeast(10), $"{phone.Name}: inner quad points above the water");
            Assert.That(seen.Any(q => q.i == quad.VertexCount + 12), $"{phone.Name}: the quad's centre is above the water");
            for (int k = 0; k < seen.Count; k++)
            {
                string at = $"{phone.Name}: quad {size}, vertex uv {seen[k].uv}";
                Assert.That(results[k][0], Is.EqualTo(seen[k].uv.x).Within(1e-4), "u " + at);
                Assert.That(results[k][1], Is.EqualTo(seen[k].uv.y).Within(1e-4), "v " + at);
                if (seen[k].i < quad.VertexCount) Assert.That(results[k][2], Is.EqualTo(0f).Within(1e-3), "a corner is on the edge: " + at);
                if (seen[k].i == quad.VertexCount + 12) Assert.That(results[k][2], Is.EqualTo(1f), $"{phone.Name}: the quad's centre is fully visible");
            }
        }

        // The vertex stage's homogeneous lookup interpolates exactly: at points inside the water quad's two triangles,
        // the affine blend of its corners' outputs (what the rasterizer's perspective-correct interpolation gives, as it
        // is affine in the world position) divides to the lookup computed at the point itself. Blending the corners'
        // divided UVs instead, as a plain per-vertex UV would, misses by far more.
        [TestCaseSource(nameof(Phones))]
        public void TheAnalyticLookupInterpolatesExactlyAcrossTheWater(CameraPose phone, float radius, float height, float minimumSize)
        {
            var (camera, _, _, _, plane, _, u, v) = Place(phone, radius, height, minimumSize);
            Vector4 analytic = BackgroundOrbit.AnalyticPlane(plane);
            var corners = new[] { new Vector3(-0.6f, 0f, -0.6f), new Vector3(-0.6f, 0f, 0.6f), new Vector3(0.6f, 0f, 0.6f), new Vector3(0.6f, 0f, -0.6f) };
            var cornerOutputs = _runner.Run(ShaderFunction.BackgroundUVVertex, corners.Select(p => VertexRecord(p, camera, analytic, u, v)).ToList());
            var cornerUVs = _runner.Run(ShaderFunction.BackgroundUVFragment, cornerOutputs.Select(h => FragmentRecord(h, 0.1f)).ToList());
            var inside = new List<(Vector3 p, float[] blended, double plainU, double plainV)>();
            foreach (var (a, b, c) in new[] { (0, 1, 2), (0, 2, 3) })
                for (int i = 1; i < 6; i++)
                    for (int j = 1; i + j < 6; j++)
                    {
                        float wb = i / 6f, wc = j / 6f, wa = 1f - wb - wc;
                        var p = corners[a] * wa + corners[b] * wb + corners[c] * wc;
                        var blended = Enumerable.Range(0, 4).Select(k => cornerOutputs[a][k] * wa + cornerOutputs[b][k] * wb + cornerOutputs[c][k] * wc).ToArray();
                        inside.Add((p, blended, cornerUVs[a][0] * wa + cornerUVs[b][0] * wb + cornerUVs[c][0] * wc, cornerUVs[a][1] * wa + cornerUVs[b][1] * wb + cornerUVs[c][1] * wc));
                    }
            var interpolated = _runner.Run(ShaderFunction.BackgroundUVFragment, inside.Select(q => FragmentRecord(q.blended, 0.1f)).ToList());
            var direct = AnalyticLookup(inside.Select(q => q.p), camera, analytic, u, v, 0.1f);
            double worstPlain = 0;
            int compared = 0;
            for (int k = 0; k < inside.Count; k++)
            {
                string at = $"{phone.Name}: water point {inside[k].p}";
                Assert.That(interpolated[k][2], Is.EqualTo(direct[k][2]).Within(1e-3), "visibility " + at);
                if (direct[k][2] == 0f) continue;
                compared++;
                Assert.That(interpolated[k][0], Is.EqualTo(direct[k][0]).Within(1e-4), "u " + at);
                Assert.That(interpolated[k][1], Is.EqualTo(direct[k][1]).Within(1e-4), "v " + at);
                if (cornerUVs.All(c => c[2] > 0f))
                    worstPlain = Math.Max(worstPlain, Math.Max(Math.Abs(inside[k].plainU - direct[k][0]), Math.Abs(inside[k].plainV - direct[k][1])));
            }
            Assert.That(compared, Is.GreaterThan(0), $"{phone.Name}: water points that reflect the camera image");
            if (cornerUVs.All(c => c[2] > 0f)) Assert.That(worstPlain, Is.GreaterThan(1e-3), $"{phone.Name}: a plain per-vertex UV would be off");
        }

        // End to end, the claim of the analytic tier: for a flat water, its lookup (ARWaterBackgroundUVVertex with
        // BackgroundOrbit.AnalyticPlane, then ARWaterBackgroundUVFragment) meets the camera image on the plane where the
        // planar tier's reflection camera, at the camera's mirror image, sees BackgroundPlane's quad through that
        // point: both tiers reflect the same picture.
        [TestCaseSource(nameof(Phones))]
        public void TheAnalyticTierSeesTheQuadWhereThePlanarReflectionCameraDoes(CameraPose phone, float radius, float height, float minimumSize)
        {
            var (camera, viewProjection, mirrorView, water, plane, size, u, v) = Place(phone, radius, height, minimumSize);
            Vector4 analytic = BackgroundOrbit.AnalyticPlane(plane);
            var waterPoints = new List<Vector3>();
            for (int x = 0; x <= 12; x++)
                for (int z = 0; z <= 12; z++)
                    waterPoints.Add(new Vector3(x * 0.1f - 0.6f, 0f, z * 0.1f - 0.6f));
            var image = AnalyticLookup(waterPoints, camera, analytic, u, v, 0.1f);

            // The reflection camera's ray through the water point, met with the quad's plane, in the quad's UV.
            Vector3 mirror = PlanarReflectionMath.ReflectPoint(water, camera);
            static D3 D(Vector3 a) => new D3(a.x, a.y, a.z);
            D3 centre = D(plane.position), normal = D(plane.rotation * Vector3.forward), right = D(plane.rotation * Vector3.right), up = D(plane.rotation * Vector3.up);
            int seen = 0, onQuad = 0, reaching = 0;
            for (int i = 0; i < waterPoints.Count; i++)
            {
                Vector4 clip = viewProjection * new Vector4(waterPoints[i].x, 0f, waterPoints[i].z, 1f);
                bool inView = clip.w > 0 && Mathf.Abs(clip.x) <= clip.w && Mathf.Abs(clip.y) <= clip.w;
                seen += inView ? 1 : 0;
                D3 from = D(mirror), through = D(waterPoints[i]);
                double t = D3.Dot(centre - from, normal) / D3.Dot(through - from, normal);
                string at = $"{phone.Name}: water point {waterPoints[i]}";
                if (!(t > 1))
                {
                    // The mirrored ray runs away from the plane (a point under or behind the camera): neither tier
                    // has anything to reflect there.
                    Assert.That(image[i][2], Is.EqualTo(0f), "the reflected ray runs away from the plane: " + at);
                    continue;
                }
                D3 hit = from + (through - from) * t, local = hit - centre;
                // Beyond the far plane the reflection camera draws nothing (and the quad only covers up to it).
                if (-mirrorView.MultiplyPoint(new Vector3((float)hit.X, (float)hit.Y, (float)hit.Z)).z > phone.Far) continue;
                reaching += inView ? 1 : 0;
                double lu = D3.Dot(local, right) / size.x + 0.5, lv = D3.Dot(local, up) / size.y + 0.5;
                if (lu < 0 || lu > 1 || lv < 0 || lv > 1)
                {
                    Assert.That(inView, Is.False, "the quad covers what the reflection camera sees: " + at);
                    Assert.That(image[i][2], Is.EqualTo(0f), "off the quad, nothing to reflect: " + at);
                    continue;
                }
                onQuad += inView ? 1 : 0;
                Assert.That(image[i][0], Is.EqualTo(lu).Within(1e-4), "u " + at);
                Assert.That(image[i][1], Is.EqualTo(lv).Within(1e-4), "v " + at);
            }
            // The quad covers the mirrored view: every water point in view whose reflection reaches the plane finds
            // the camera image, and for a phone above the water that is most of what it sees of the water.
            Assert.That(onQuad, Is.EqualTo(reaching), $"{phone.Name}: in view, reaching the plane, on the quad");
            Assert.That(seen, Is.GreaterThan(20), $"{phone.Name}: water points in view");
            Assert.That(onQuad, Is.GreaterThan(seen / 2), $"{phone.Name}: water points in view whose reflection shows the camera image");
        }
    }
}
