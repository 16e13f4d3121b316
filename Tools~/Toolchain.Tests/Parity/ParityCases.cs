using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using UnityEngine;
using static SailingPlus.ARWater.Tools.Tests.Parity.ShaderReference;

namespace SailingPlus.ARWater.Tools.Tests.Parity
{
    // The deterministic input grids (edge cases included) and the reference of every ShaderLibrary function.
    // Record layout = the fixture's float4 arguments a, b, c, d, e, f (see ShaderLibrary.comp.hlsl).
    public static class ParityCases
    {
        static float[] R(params float[] values) => values;

        static IEnumerable<T> Each<T>(params T[] values) => values;

        static float[] N(double x, double y, double z)
        {
            var n = new D3(x, y, z).Normalized;
            return new[] { (float)n.X, (float)n.Y, (float)n.Z };
        }

        // Water normals (y up): straight up, tilted, steep, and grazing (almost horizontal).
        static readonly float[][] WorldNormals =
        {
            N(0, 1, 0), N(0.3, 1, 0), N(-0.2, 1, 0.4), N(1, 1, -1), N(1, 0.05, 0), N(-0.3, 0.02, -1), N(0, 1e-3, 1),
        };

        // Tangent-space normals (z up) as the normal map gives them, plus a flipped and a zero (broken map) one.
        static readonly float[][] TangentNormals =
        {
            new[] { 0f, 0f, 1f }, N(0.6, 0, 0.8), N(-0.6, 0.48, 0.64), N(0.99, 0, 0.141), N(0, -0.995, 0.0998), new[] { 0f, 0f, -1f }, new[] { 0f, 0f, 0f },
        };

        // Flow progress values incl. the wrap: the weight of phase A is 1 - |1 - 2p|, of B the same at p + 0.5.
        static readonly float[] Progress = { 0f, 1e-4f, 0.1f, 0.25f, 0.5f, 0.75f, 0.9f, 0.9999f, 1f };

        static double TriangleWeight(double p) => 1 - Math.Abs(1 - 2 * Frac(p));

        public static ParityCase DecodeFlow() => new ParityCase("ARWaterDecodeFlow", ShaderFunction.DecodeFlow, Tolerance.Float,
            (from x in Each(0f, 0.25f, 0.5f, 0.75f, 1f) from y in Each(0f, 1f / 255f, 0.5f, 128f / 255f, 1f) select R(x, y)).ToList(),
            r =>
            {
                var (x, y) = ShaderReference.DecodeFlow(r[0], r[1]);
                return Expected.Of(x, y);
            });

        // uv at 0, inside and at 1; flow +-1 and 0 (already times strength); jump of the material default, none
        // and negative; jumpBase 0 / inside / just below 1; phase 0, 0.5, 1 and just below 1; noise 0..1; A and B.
        public static ParityCase FlowUVW() => new ParityCase("ARWaterFlowUVW", ShaderFunction.FlowUVW, Tolerance.Float,
            (from uv in Each(R(0, 0), R(0.3f, 0.7f), R(1, 1))
             from flow in Each(R(-1, -1), R(1, -0.5f), R(0, 0), R(0.1f, 0.1f))
             from jump in Each(R(0.24f, 0.2f), R(0, 0), R(-0.25f, 0.5f))
             from jumpBase in Each(R(0, 0), R(0.37f, 0.81f), R(0.9999999f, 0.5f))
             from flowOffset in Each(-0.5f, 0f)
             from tiling in Each(1f, 3f)
             from phase in Each(0f, 0.25f, 0.5f, 0.9999999f, 1f)
             from noise in Each(0f, 0.5f, 0.73f, 1f)
             from phaseOffset in Each(0f, 0.5f)
             select R(uv[0], uv[1], flow[0], flow[1], jump[0], jump[1], jumpBase[0], jumpBase[1], flowOffset, tiling, phase, noise, phaseOffset)).ToList(),
            r =>
            {
                var (u, v, w) = ShaderReference.FlowUVW(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], r[9], r[10], r[11], r[12]);
                // uv grows to ~10 and carries float rounding of each term: scale the absolute tolerance with it.
                return new Expected(new double?[] { u, v, w }, 1 + Math.Abs(u) + Math.Abs(v));
            });

        // The two phases' weights from the flow (A at p, B at p + 0.5), and arbitrary weights.
        public static ParityCase BlendFlowNormals() => new ParityCase("ARWaterBlendFlowNormals", ShaderFunction.BlendFlowNormals, Tolerance.Half,
            (from a in TangentNormals
             from b in TangentNormals
             from weights in Progress.Select(p => R((float)TriangleWeight(p), (float)TriangleWeight(p + 0.5))).Append(R(0.3f, 0.3f)).Append(R(0, 0))
             select R(a[0], a[1], a[2], weights[0], b[0], b[1], b[2], weights[1])).ToList(),
            r =>
            {
                var n = ShaderReference.BlendFlowNormals(D3.Of(r, 0), r[3], D3.Of(r, 4), r[7]);
                return Expected.Of(n.X, n.Y, n.Z);
            });

        public static ParityCase NormalTangentToWorld()
        {
            // Unity's frame for a horizontal water plane (tangent x, bitangent z, normal y), a tilted one and a
            // non-orthogonal interpolated one.
            var frames = new[]
            {
                (t: R(1, 0, 0), b: R(0, 0, 1), n: R(0, 1, 0)),
                (t: N(1, 0.3, 0), b: N(0, 0.2, 1), n: N(-0.3, 1, -0.2)),
                (t: N(1, 0, 0.1), b: N(0.1, 0, 1), n: N(0, 1, 0.05)),
            };
            return new ParityCase("ARWaterNormalTangentToWorld", ShaderFunction.NormalTangentToWorld, Tolerance.Half,
                (from f in frames
                 from n in TangentNormals.Where(n => n[0] != 0 || n[1] != 0 || n[2] != 0)
                 select R(n[0], n[1], n[2], 0, f.t[0], f.t[1], f.t[2], 0, f.b[0], f.b[1], f.b[2], 0, f.n[0], f.n[1], f.n[2], 0)).ToList(),
                r =>
                {
                    var n = ShaderReference.NormalTangentToWorld(D3.Of(r, 0), D3.Of(r, 4), D3.Of(r, 8), D3.Of(r, 12));
                    return Expected.Of(n.X, n.Y, n.Z);
                });
        }

        // Clip positions at the screen edges (x, y = +-w), centre and beyond, tiny and large w, both flips.
        static IEnumerable<float[]> ClipPositions() =>
            from w in Each(1f, 2.5f, 1e-3f, 40f)
            from x in Each(-1f, -0.5f, 0f, 1f, 1.25f)
            from y in Each(-1f, 0f, 0.3f, 1f)
            from z in Each(0f, 0.5f)
            select R(x * w, y * w, z * w, w);

        public static ParityCase ScreenPosition() => new ParityCase("ARWaterScreenPosition", ShaderFunction.ScreenPosition, Tolerance.Float,
            (from p in ClipPositions() from flip in Each(1f, -1f) select R(p[0], p[1], p[2], p[3], flip)).ToList(),
            r =>
            {
                var (x, y, z, w) = ShaderReference.ScreenPosition(r[0], r[1], r[2], r[3], r[4]);
                return new Expected(new double?[] { x, y, z, w }, Math.Max(1, r[3]));
            });

        public static ParityCase ScreenUV() => new ParityCase("ARWaterScreenUV", ShaderFunction.ScreenUV, Tolerance.Float,
            ClipPositions().Select(p => R((p[0] + p[3]) * 0.5f, (p[1] + p[3]) * 0.5f, p[2], p[3])).ToList(),
            r =>
            {
                var (u, v) = ShaderReference.ScreenUV(r[0], r[1], r[3]);
                return Expected.Of(u, v);
            });

        // Screen UV at and near the edges, pushed out (must clamp) and in by the normal; zero and large strength.
        static List<float[]> OffsetUVRecords() =>
            (from u in Each(0f, 1e-3f, 0.5f, 0.999f, 1f)
             from v in Each(0f, 0.25f, 1f)
             from n in WorldNormals
             from strength in Each(0f, 0.05f, 1f)
             select R(u, v, strength, 0, n[0], n[1], n[2])).ToList();

        static Expected OffsetUVReference(float[] r)
        {
            var (u, v) = OffsetUV(r[0], r[1], D3.Of(r, 4), r[2]);
            return Expected.Of(u, v);
        }

        public static ParityCase RefractionUV() => new ParityCase("ARWaterRefractionUV", ShaderFunction.RefractionUV, Tolerance.Half, OffsetUVRecords(), OffsetUVReference);

        public static ParityCase ReflectionUV() => new ParityCase("ARWaterReflectionUV", ShaderFunction.ReflectionUV, Tolerance.Half, OffsetUVRecords(), OffsetUVReference);

        // cos(theta) below 0, 0 (grazing), tiny, mid, 1 (straight down) and above 1; f0 0, water, 0.5, 1.
        public static ParityCase FresnelSchlick() => new ParityCase("ARWaterFresnelSchlick", ShaderFunction.FresnelSchlick, Tolerance.Half,
            (from cos in Each(-0.5f, 0f, 1e-3f, 0.05f, 0.25f, 0.5f, 0.75f, 0.99f, 1f, 1.5f)
             from f0 in Each(0f, 0.02f, 0.5f, 1f)
             select R(cos, f0)).ToList(),
            r => Expected.Of(ShaderReference.FresnelSchlick(r[0], r[1])));

        // Cameras above the water, water points around it, water planes (their normals) up to grazing; background planes
        // in front (vertical and tilted), behind the water point, and parallel to the mirrored rays; two quad layouts.
        // Record: (p, camera, water normal, plane, u, v). Reference: the camera ray reflected at p meets the plane
        // (ShaderReference.AnalyticBackgroundHit), the quad UV there times w = dot(n, p - C'), C' the camera mirrored in
        // the water plane; w itself; and the water point's side of the plane.
        public static ParityCase BackgroundUVVertex()
        {
            var planes = new[]
            {
                R(0, 0, -1, 10),                                // vertical, 10 ahead (+z), facing the camera
                R(0.6f, 0, -0.8f, 6),                           // yawed
                R(0, 0, -1, -0.5f),                             // at z = -0.5: some water points lie behind it
                R(-1, 0, 0, 5),                                 // facing -x: parallel to rays reflected in the yz plane
            };
            var layouts = new[] { BackgroundQuadCase.Of(new D3(0, 0.5, 10), 0, 4, 3), BackgroundQuadCase.Of(new D3(1.2, 0.8, -3), 215, 12.5, 7.25) };
            return new ParityCase("ARWaterBackgroundUVVertex", ShaderFunction.BackgroundUVVertex, Tolerance.Float,
                (from camera in Each(R(0, 1.5f, -2), R(0.3f, 0.2f, -1), R(0, 8, -0.5f))
                 from x in Each(-2f, 0f, 1.5f)
                 from z in Each(-1f, 0f, 3f)
                 from n in WorldNormals
                 from plane in planes
                 from layout in layouts
                 select R(x, 0, z, 0, camera[0], camera[1], camera[2], 0, n[0], n[1], n[2], 0, plane[0], plane[1], plane[2], plane[3])
                     .Concat(layout.U).Concat(layout.V).ToArray()).ToList(),
                BackgroundUVVertexReference);
        }

        public static Expected BackgroundUVVertexReference(float[] r)
        {
            D3 p = D3.Of(r, 0), camera = D3.Of(r, 4), normal = D3.Of(r, 8), n = D3.Of(r, 12);
            var (hit, isHit, distance, along) = ShaderReference.AnalyticBackgroundHit(p, camera, normal, n, r[15]);
            D3 mirrored = camera - normal * (2 * D3.Dot(camera - p, normal));
            double w = D3.Dot(n, p - mirrored), side = D3.Dot(n, p) + r[15];
            double scale = 1 + D3.Dot(p - mirrored, p - mirrored) + D3.Dot(mirrored, mirrored);
            // Rays within 1e-4 of parallel are the shader's epsilon to decide; a miss has no hit to compare u and v at.
            if (!isHit || along > -1e-4) return new Expected(new double?[] { null, null, w, side }, scale);
            double u = D3.Dot(hit, D3.Of(r, 16)) + r[19], v = D3.Dot(hit, D3.Of(r, 20)) + r[23];
            // The products carry the float rounding of hits `distance` away and of the quad's covectors.
            return new Expected(new double?[] { u * w, v * w, w, side }, scale * (1 + distance) * (1 + Math.Abs(u) + Math.Abs(v)));
        }

        // A background quad: its centre, axes and size, and the covectors of DESIGN's mapping, u = (right / width,
        // 0.5 - dot(centre, right) / width) and v the same with up and height. yaw turns its facing direction
        // about y; right = (cos yaw, 0, -sin yaw) as Unity's LookRotation(forward, up) gives it.
        public sealed record BackgroundQuadCase(D3 Centre, D3 Right, D3 Up, D3 Normal, double Width, double Height, float[] U, float[] V)
        {
            public static BackgroundQuadCase Of(D3 centre, double yawDegrees, double width, double height)
            {
                double yaw = yawDegrees * Math.PI / 180;
                var right = new D3(Math.Cos(yaw), 0, -Math.Sin(yaw));
                var up = new D3(0, 1, 0);
                float[] Axis(D3 axis, double size) => new[]
                {
                    (float)(axis.X / size), (float)(axis.Y / size), (float)(axis.Z / size), (float)(0.5 - D3.Dot(centre, axis) / size),
                };
                return new BackgroundQuadCase(centre, right, up, new D3(-Math.Sin(yaw), 0, -Math.Cos(yaw)), width, height, Axis(right, width), Axis(up, height));
            }

            // The world point at quad UV (lu, lv), `offset` off the plane along its normal.
            public D3 At(double lu, double lv, double offset) => Centre + Right * ((lu - 0.5) * Width) + Up * ((lv - 0.5) * Height) + Normal * offset;
        }

        // The reference of a BackgroundUVFragment record: (u w, v w, w, side), (offset, fade), then for the reference
        // the hit point on the plane, u and v (ShaderReference.BackgroundUV of the hit, moved by the offset).
        public static Expected BackgroundUVFragmentReference(float[] r)
        {
            static double[] Of(float[] r, int at) => new double[] { r[at], r[at + 1], r[at + 2], r[at + 3] };
            double fade = r[6];
            if (!(r[2] < 0 && r[3] >= 0)) return new Expected(new double?[] { null, null, 0 }, ExactMask: 0b100);
            var (u0, v0, _, _, terms) = ShaderReference.BackgroundUV(D3.Of(r, 8), Of(r, 12), Of(r, 16), fade);
            double rawU = D3.Dot(D3.Of(r, 8), D3.Of(r, 12)) + r[15] + r[4], rawV = D3.Dot(D3.Of(r, 8), D3.Of(r, 16)) + r[19] + r[5];
            double edge = Math.Min(Math.Min(rawU, 1 - rawU), Math.Min(rawV, 1 - rawV));
            double visibility = ShaderReference.Saturate(edge / Math.Max(fade, 1e-4));
            // uv carries the float rounding of each term and of the division by w: the tolerance grows with their size,
            // and with 1 / fade for the visibility. A hard edge (fade 0) is compared away from the edge itself.
            double scale = 1 + terms;
            if (fade > 0) return new Expected(new double?[] { ShaderReference.Saturate(rawU), ShaderReference.Saturate(rawV), visibility }, scale / fade);
            bool atEdge = Math.Abs(edge) < 1e-3 * scale;
            return new Expected(new double?[] { ShaderReference.Saturate(rawU), ShaderReference.Saturate(rawV), atEdge ? null : visibility }, scale);
        }

        // Quads ahead of the water (one mirrored: a negative width), points at the corners, on the edges, in the
        // fade band, inside and outside, on the plane and off it along its normal; a hard edge (0) and three fades;
        // denominators w of several sizes (the division must undo them), no offset and an offset (the ripples);
        // mirrored rays that leave the plane (w >= 0) or water points behind it (side < 0): no reflection.
        public static ParityCase BackgroundUVFragment()
        {
            var quads = new[]
            {
                BackgroundQuadCase.Of(new D3(0, 0.5, 2), 0, 4, 3),
                BackgroundQuadCase.Of(new D3(1.2, 0.8, -3), 215, 12.5, 7.25),
                BackgroundQuadCase.Of(new D3(8, 1, 8), -120, 0.2, 0.1),
                BackgroundQuadCase.Of(new D3(-0.4, 0.3, 1.6), 35, -2.5, 1.5),
            };
            var at = new[] { -0.4, 0, 0.03, 0.06, 0.25, 0.5, 0.9, 0.97, 1, 1.02, 1.5 };
            return new ParityCase("ARWaterBackgroundUVFragment", ShaderFunction.BackgroundUVFragment, Tolerance.Float,
                (from q in quads
                 from lu in at
                 from lv in at
                 from offset in Each(0.0, 0.3)
                 from fade in Each(0f, 0.0625f, 0.125f, 0.5f)
                 from ws in Each((-0.37, 1.0), (-6.5, 0.2), (-0.002, 3.0), (0.8, 1.0), (-1.0, -0.1))
                 from shift in Each((0f, 0f), (0.021f, -0.013f))
                 let p = q.At(lu, lv, offset)
                 let uu = D3.Dot(p, D3.Of(q.U, 0)) + q.U[3]
                 let vv = D3.Dot(p, D3.Of(q.V, 0)) + q.V[3]
                 select R((float)(uu * ws.Item1), (float)(vv * ws.Item1), (float)ws.Item1, (float)ws.Item2, shift.Item1, shift.Item2, fade, 0,
                          (float)p.X, (float)p.Y, (float)p.Z, 0).Concat(q.U).Concat(q.V).Concat(R(0, 0, 0, 0)).ToArray()).ToList(),
                BackgroundUVFragmentReference);
        }

        // Straight-up, tilted and grazing water normals; no refraction (eta 1), water, glass.
        public static ParityCase CausticsRay() => new ParityCase("ARWaterCausticsRay", ShaderFunction.CausticsRay, Tolerance.Half,
            (from n in WorldNormals from eta in Each(1f, 1.33f, 1.5f) select R(n[0], n[1], n[2], eta)).ToList(),
            r =>
            {
                var ray = ShaderReference.CausticsRay(D3.Of(r, 0), r[3]);
                return Expected.Of(ray.X, ray.Y, ray.Z);
            });

        // Refracted rays from the normals above plus a horizontal and an almost horizontal one (y clamped at 1e-3).
        public static ParityCase SunMapUV() => new ParityCase("ARWaterSunMapUV", ShaderFunction.SunMapUV, Tolerance.Float,
            (from ray in WorldNormals.Select(n => ShaderReference.CausticsRay(new D3(n[0], n[1], n[2]), 1.33))
                 .Select(d => R((float)d.X, (float)d.Y, (float)d.Z)).Append(R(1, 0, 0)).Append(R(0.6f, 1e-4f, -0.8f)).Append(R(0, 1, 0))
             from depth in Each(0f, 0.2f, 1f)
             from scale in Each(1f, 2.5f, 20f)
             select R(ray[0], ray[1], ray[2], 0, depth, scale)).ToList(),
            r =>
            {
                var (u, v) = ShaderReference.SunMapUV(D3.Of(r, 0), r[4], r[5]);
                return Expected.Of(u, v);
            });

        // Floors dark to bright and HDR, no caustics, lines and negative (clamped); strength off, default, negative
        // (clamped); the preview's window light, none, a bright one and a negative channel (clamped).
        public static ParityCase CausticsLit() => new ParityCase("ARWaterCausticsLit", ShaderFunction.CausticsLit, Tolerance.Half,
            (from behind in Each(R(0, 0, 0), R(0.45f, 0.3f, 0.18f), R(1, 1, 1), R(2, 1.5f, 0.5f))
             from caustics in Each(-0.5f, 0f, 0.3f, 1f)
             from strength in Each(-1f, 0f, 0.6f, 2f)
             from light in Each(R(1.05f, 1f, 0.92f), R(0, 0, 0), R(3, 2, 1), R(-1, 0.5f, 1))
             select R(behind[0], behind[1], behind[2], caustics, strength, 0, 0, 0, light[0], light[1], light[2])).ToList(),
            r =>
            {
                var c = ShaderReference.CausticsLit(D3.Of(r, 0), r[3], r[4], D3.Of(r, 8));
                return Expected.Of(c.X, c.Y, c.Z);
            });

        // Scene eye depths in front of, at and behind the water, at the tolerance's edge; tolerances 0 (no real
        // depth), a few centimetres and negative (clamped); the far clip value's eye depth (far behind).
        public static ParityCase UnleakedUV() => new ParityCase("ARWaterUnleakedUV", ShaderFunction.UnleakedUV, Tolerance.Float,
            (from uv in Each(R(0.52f, 0.31f, 0.5f, 0.3f), R(0, 1, 0.02f, 0.98f))
             from water in Each(0.5f, 1.4f)
             from scene in Each(0.1f, 0.45f, 1.0f, 1.3f, 1.39f, 1.4f, 1.45f, 3f, 20f)
             from tolerance in Each(-0.1f, 0f, 0.042f)
             select R(uv[0], uv[1], uv[2], uv[3], scene, water, tolerance)).ToList(),
            r =>
            {
                var (u, v) = ShaderReference.UnleakedUV(r[0], r[1], r[2], r[3], r[4], r[5], r[6]);
                return Expected.Of(u, v);
            });

        // Points on the edges and corners, in the band and inside, outside the square (clamped); widths 0 (a hard
        // edge, at the 1e-4 floor), the default, a half.
        public static ParityCase OutlineFade() => new ParityCase("ARWaterOutlineFade", ShaderFunction.OutlineFade, Tolerance.Half,
            (from u in Each(-0.1f, 0f, 0.01f, 0.03f, 0.06f, 0.2f, 0.5f, 0.97f, 1f)
             from v in Each(0f, 0.02f, 0.5f, 0.99f)
             from width in Each(0f, 0.06f, 0.5f)
             select R(u, v, width)).ToList(),
            r => Expected.Of(ShaderReference.OutlineFade(r[0], r[1], r[2])));

        // Reflection weights off, partial, full; alpha of a cleared texel (0), an edge, an object and beyond (clamped).
        public static ParityCase ReflectionCover() => new ParityCase("ARWaterReflectionCover", ShaderFunction.ReflectionCover, Tolerance.Half,
            (from k in Each(0f, 0.2f, 0.35f, 1f) from alpha in Each(-0.5f, 0f, 0.5f, 1f, 2f) select R(k, alpha)).ToList(),
            r => Expected.Of(ShaderReference.ReflectionCover(r[0], r[1])));

        // The package's own remap (ReflectionViewport.TextureUV) of screen UVs inside, on the edges of and beyond the
        // viewports it renders: the whole texture, a centred one, one at a corner, a sliver of a texel of 540 x 1200.
        public static ParityCase ReflectionTextureUV()
        {
            var parts = new[]
            {
                new UnityEngine.Rect(0f, 0f, 1f, 1f), UnityEngine.Rect.MinMaxRect(0.126f, 0.25f, 0.755f, 0.6875f),
                UnityEngine.Rect.MinMaxRect(0.8814f, 0.9375f, 1f, 1f), new UnityEngine.Rect(17f / 540f, 0.5f, 1f / 540f, 1f / 1200f),
            };
            var records = (from part in parts
                           let t = ReflectionViewport.UVTransform(part)
                           from u in Each(-0.1f, 0f, 0.126f, 0.5f, 0.999f, 1f)
                           from v in Each(0f, 0.25f, 0.5001f, 0.9375f, 1f, 1.2f)
                           select R(u, v, 0f, 0f, t.x, t.y, t.z, t.w)).ToList();
            return new ParityCase("ARWaterReflectionTextureUV", ShaderFunction.ReflectionTextureUV, Tolerance.Float, records, r =>
            {
                UnityEngine.Vector2 uv = ReflectionViewport.TextureUV(new UnityEngine.Vector2(r[0], r[1]), new UnityEngine.Vector4(r[4], r[5], r[6], r[7]));
                return Expected.Of(uv.x, uv.y);
            });
        }

        // Views from above, tilted, straight down and grazing; lights as the preview's window, overhead, low ahead,
        // below the horizon and straight behind the surface (l = -v: no half vector). Per view and light the grid's
        // water normals plus the half vector itself and two normals 1 and 4 degrees off it, so the sharp lobes
        // (shininess 512) are met at their peak and on their flanks. Colours white-ish, none and bright; shininess
        // below 1 (clamped) to sharp; strength negative (clamped), off, water-like and 1.
        public static ParityCase Specular()
        {
            var views = new[] { N(0, 0.57, -0.82), N(0.3, 0.9, -0.3), N(0, 1, 0), N(0, 0.05, -1) };
            var colors = new[] { R(1.05f, 1f, 0.92f), R(0, 0, 0), R(3, 2, 1) };
            var records = new List<float[]>();
            foreach (var view in views)
            {
                var v = new D3(view[0], view[1], view[2]);
                var lights = new[] { N(-0.45, 0.8, 0.4), N(0, 1, 0), N(0.2, 0.3, 0.93), N(0, -0.5, 0.87), new[] { -view[0], -view[1], -view[2] } };
                foreach (var light in lights)
                {
                    var l = new D3(light[0], light[1], light[2]);
                    var normals = WorldNormals.ToList();
                    var sum = l + v;
                    if (sum.Length > 1e-3)
                    {
                        var h = sum.Normalized;
                        var side = new D3(h.Z, 0, -h.X).Length > 1e-3 ? new D3(h.Z, 0, -h.X).Normalized : new D3(1, 0, 0);
                        foreach (double degrees in new[] { 0.0, 1.0, 4.0 })
                        {
                            double a = degrees * Math.PI / 180;
                            normals.Add(N(h.X * Math.Cos(a) + side.X * Math.Sin(a), h.Y * Math.Cos(a) + side.Y * Math.Sin(a), h.Z * Math.Cos(a) + side.Z * Math.Sin(a)));
                        }
                    }
                    foreach (var n in normals)
                        foreach (var color in colors)
                            foreach (float shininess in Each(-5f, 0f, 1f, 16f, 512f))
                                foreach (float strength in Each(-1f, 0f, 0.05f, 1f))
                                    records.Add(R(n[0], n[1], n[2], 0, view[0], view[1], view[2], 0, light[0], light[1], light[2], 0,
                                        color[0], color[1], color[2], 0, shininess, strength));
                }
            }
            return new ParityCase("ARWaterSpecular", ShaderFunction.Specular, Tolerance.Half, records, SpecularReference);
        }

        // The reference of a Specular record. A mediump normal moves n.h by ~1e-3, which the exponent multiplies:
        // the absolute tolerance grows with the (clamped) shininess.
        public static Expected SpecularReference(float[] r)
        {
            var g = ShaderReference.Specular(D3.Of(r, 0), D3.Of(r, 4), D3.Of(r, 8), D3.Of(r, 12), r[16], r[17]);
            return new Expected(new double?[] { g.X, g.Y, g.Z }, 1 + Math.Max(r[16], 1) / 8);
        }

        // Water vertices on the preview's floor and far out, cameras of the preview's poses and one on the vertex;
        // bias below 0 and above 1 (clamped), 0 (exactly the vertex), the default 0.03, half and all the way.
        public static ParityCase DepthTestPosition() => new ParityCase("ARWaterDepthTestPosition", ShaderFunction.DepthTestPosition, Tolerance.Float,
            (from p in Each(R(0, 0, 0), R(0.3f, 0, -0.2f), R(-0.6f, 0, 0.6f), R(12.5f, -0.4f, 30f))
             from camera in Each(R(0.15f, 1.05f, -1.45f), R(0.02f, 0.36f, -0.8f), R(0.3f, 0, -0.2f))
             from bias in Each(-0.5f, 0f, 0.03f, 0.5f, 1f, 2f)
             select R(p[0], p[1], p[2], bias, camera[0], camera[1], camera[2])).ToList(),
            r =>
            {
                var q = ShaderReference.DepthTestPosition(D3.Of(r, 0), D3.Of(r, 4), r[3]);
                // No bias leaves the vertex exactly where it was: the paper's tier renders bit for bit as before.
                return new Expected(new double?[] { q.X, q.Y, q.Z }, 1, r[3] <= 0 ? 7 : 0);
            });

        // Real surfaces in front of, at and behind the water; water eye depths 0 and below the 1e-4 clamp, near and
        // far; distances 0, along the axis (= eye depth) and off-axis.
        public static ParityCase Thickness() => new ParityCase("ARWaterThickness", ShaderFunction.Thickness, Tolerance.Float,
            (from scene in Each(0.1f, 0.9f, 1f, 1.2f, 5f, 20f)
             from water in Each(0f, 1e-5f, 0.5f, 1f, 3f)
             from distance in Each(0f, 1f, 1.3f, 4f)
             select R(scene, water, distance)).ToList(),
            r => Expected.Of(ShaderReference.Thickness(r[0], r[1], r[2])));

        // Thickness far in front (hidden), across the band (its far half fading, its near half within the noise
        // tolerance), on the surface and behind; distances 0 (the 1e-5 band), near and far; bias 0 (a hard cut at the
        // surface), the default, wide and the whole distance.
        public static ParityCase DepthEdge() => new ParityCase("ARWaterDepthEdge", ShaderFunction.DepthEdge, Tolerance.Half,
            (from thickness in Each(-1.5f, -1f, -0.7f, -0.35f, -0.15f, -0.08f, -0.06f, -0.045f, -0.03f, -0.0225f, -0.02f, -0.015f, -0.0125f, -0.0075f, -1e-4f, 0f, 0.01f, 1f)
             from distance in Each(0f, 0.5f, 1f, 2f)
             from bias in Each(0f, 0.03f, 0.1f, 1f)
             select R(thickness, distance, bias)).ToList(),
            r => Expected.Of(ShaderReference.DepthEdge(r[0], r[1], r[2])));

        // Thickness in front (0), on the surface, around the scale and very deep; scale negative and 0 (clamped to
        // 1e-4), below the clamp, the default and wide.
        public static ParityCase DepthRefraction() => new ParityCase("ARWaterDepthRefraction", ShaderFunction.DepthRefraction, Tolerance.Half,
            (from thickness in Each(-1f, 0f, 0.01f, 0.05f, 0.2f, 1f, 100f)
             from scale in Each(-1f, 0f, 1e-5f, 0.05f, 0.5f)
             select R(thickness, scale)).ToList(),
            r => Expected.Of(ShaderReference.DepthRefraction(r[0], r[1])));

        // Covers below 0 and above 1 (clamped), none, the default quarter and opaque; thickness in front, 0, shallow,
        // the default's half-absorption depth, deep; absorption negative (none), none, the default and strong.
        public static ParityCase AbsorbedCover() => new ParityCase("ARWaterAbsorbedCover", ShaderFunction.AbsorbedCover, Tolerance.Half,
            (from cover in Each(-0.5f, 0f, 0.25f, 1f, 1.5f)
             from thickness in Each(-1f, 0f, 0.05f, 0.23f, 1f, 10f)
             from absorption in Each(-1f, 0f, 3f, 20f)
             select R(cover, thickness, absorption)).ToList(),
            r => Expected.Of(ShaderReference.AbsorbedCover(r[0], r[1], r[2])));

        // Raw depths at the far clip value of either convention (0 reversed, 1 not), just beside it, near and mid
        // range; far values 0 (Vulkan, D3D, Metal) and 1 (GLES3, GLCore).
        public static ParityCase DepthKnown() => new ParityCase("ARWaterDepthKnown", ShaderFunction.DepthKnown, Tolerance.Float,
            (from raw in Each(0f, 1e-5f, 0.005f, 0.5f, 0.995f, 0.9999f, 1f)
             from far in Each(0f, 1f)
             select R(raw, far)).ToList(),
            r => Expected.Of(ShaderReference.DepthKnown(r[0], r[1])));

        // Display transforms as ARCore gives them (identity, the portrait rotations, a mirrored and a cropped one) over
        // screen UVs at the corners, the centre and off-screen; the reference is the package's C# mirror
        // (EnvironmentDepthImage.DepthUV of TryDisplayUVRows), which EnvironmentDepthImageTests check against ARCore's
        // row-vector product.
        public static IEnumerable<Matrix4x4> DisplayMatrices()
        {
            yield return Matrix4x4.identity;
            yield return Rows(new Vector3(0, 1, 0), new Vector3(-1, 0, 1));    // u' = v, v' = 1 - u
            yield return Rows(new Vector3(0, -1, 1), new Vector3(1, 0, 0));    // u' = 1 - v, v' = u
            yield return Rows(new Vector3(-1, 0, 1), new Vector3(0, -1, 1));   // upside down
            yield return Rows(new Vector3(0.8f, 0, 0.1f), new Vector3(0, 0.9f, 0.05f));   // cropped
        }

        // A display matrix whose row-vector product gives depth-image u = dot((u, v, 1), u3), v = dot((u, v, 1), v3).
        static Matrix4x4 Rows(Vector3 u3, Vector3 v3)
        {
            var m = Matrix4x4.identity;
            m.m00 = u3.x; m.m10 = u3.y; m.m20 = u3.z;
            m.m01 = v3.x; m.m11 = v3.y; m.m21 = v3.z;
            return m;
        }

        static float[] DisplayRows(Matrix4x4 m)
        {
            Assert.That(SailingPlus.ARWater.EnvironmentDepthImage.TryDisplayUVRows(m, out Vector4 u, out Vector4 v), Is.True, m.ToString());
            return new[] { u.x, u.y, u.z, u.w, v.x, v.y, v.z, v.w };
        }

        public static ParityCase EnvironmentDepthUV() => new ParityCase("ARWaterEnvironmentDepthUV", ShaderFunction.EnvironmentDepthUV, Tolerance.Float,
            (from m in DisplayMatrices()
             from uv in Each(R(0, 0), R(1, 0), R(0, 1), R(1, 1), R(0.5f, 0.5f), R(0.25f, 0.8f), R(-0.2f, 1.3f))
             let rows = DisplayRows(m)
             select R(uv[0], uv[1], 0, 0, rows[0], rows[1], rows[2], rows[3], rows[4], rows[5], rows[6], rows[7])).ToList(),
            r =>
            {
                Vector2 q = SailingPlus.ARWater.EnvironmentDepthImage.DepthUV(new Vector2(r[0], r[1]), new Vector4(r[4], r[5], r[6], r[7]), new Vector4(r[8], r[9], r[10], r[11]));
                return new Expected(new double?[] { q.x, q.y });
            });

        // The real world at, just behind, within and beyond the 0.1 % tolerance of the depth texture, unknown (0, and
        // nearer than the near plane); the depth texture in front of, at and behind the water; published or not.
        public static ParityCase VirtualInFront() => new ParityCase("ARWaterVirtualInFront", ShaderFunction.VirtualInFront, Tolerance.Float,
            (from scene in Each(0.5f, 0.99f, 1f, 1.2f, 20f)
             from realShare in Each(0f, 0.05f, 1f, 1.0005f, 1.0015f, 1.05f, 3f)
             from water in Each(0.9f, 1f, 1.1f, 1.25f)
             from available in Each(0f, 1f)
             select R(scene, scene * realShare, water, 0.1f, available)).ToList(),
            r => Expected.Of(ShaderReference.VirtualInFront(r[0], r[1], r[2], r[3], r[4])));

        public static IEnumerable<ParityCase> All() => new[]
        {
            DecodeFlow(), FlowUVW(), BlendFlowNormals(), NormalTangentToWorld(), ScreenPosition(), ScreenUV(),
            RefractionUV(), ReflectionUV(), FresnelSchlick(), BackgroundUVVertex(), BackgroundUVFragment(),
            CausticsRay(), SunMapUV(), CausticsLit(), Specular(),
            DepthTestPosition(), Thickness(), DepthEdge(), DepthRefraction(), AbsorbedCover(), DepthKnown(),
            UnleakedUV(), OutlineFade(), ReflectionCover(), EnvironmentDepthUV(), VirtualInFront(), ReflectionTextureUV(),
        };
    }
}
