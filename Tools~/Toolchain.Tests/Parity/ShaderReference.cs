using System;

namespace SailingPlus.ARWater.Tools.Tests.Parity
{
    public readonly record struct D3(double X, double Y, double Z)
    {
        public static D3 operator +(D3 a, D3 b) => new D3(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
        public static D3 operator -(D3 a, D3 b) => new D3(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
        public static D3 operator -(D3 a) => new D3(-a.X, -a.Y, -a.Z);
        public static D3 operator *(D3 a, double s) => new D3(a.X * s, a.Y * s, a.Z * s);
        public static double Dot(D3 a, D3 b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;
        public double Length => Math.Sqrt(Dot(this, this));
        public D3 Normalized => this * (1.0 / Length);
        public static D3 Of(float[] r, int at) => new D3(r[at], r[at + 1], r[at + 2]);
    }

    // The ShaderLibrary math in double, written from Tools~/DESIGN.md ("Time", "HLSL functions") rather than
    // from the .hlsl files, so a disagreement between the two shows as a parity failure.
    public static class ShaderReference
    {
        public static double Frac(double x) => x - Math.Floor(x);
        public static double Saturate(double x) => Math.Clamp(x, 0.0, 1.0);

        public static (double x, double y) DecodeFlow(double ex, double ey) => (ex * 2 - 1, ey * 2 - 1);

        // DESIGN "Time": s = phase + noise + phaseOffset; progress = frac(s); cycles = s - progress;
        // uv' = (uv - flow * (progress + flowOffset)) * tiling + phaseOffset + jumpBase + cycles * jump;
        // weight = 1 - |1 - 2 progress|. s is summed in float as the shader does: where phase + noise lands
        // within rounding of a whole cycle, double and float would otherwise disagree on which cycle it is.
        public static (double u, double v, double weight) FlowUVW(double u, double v, double flowU, double flowV, double jumpU, double jumpV,
            double jumpBaseU, double jumpBaseV, double flowOffset, double tiling, float phase, float noise, float phaseOffset)
        {
            double s = (float)((float)(phase + noise) + phaseOffset);
            double progress = Frac(s);
            double cycles = s - progress;
            return ((u - flowU * (progress + flowOffset)) * tiling + phaseOffset + jumpBaseU + cycles * jumpU,
                    (v - flowV * (progress + flowOffset)) * tiling + phaseOffset + jumpBaseV + cycles * jumpV,
                    1 - Math.Abs(1 - 2 * progress));
        }

        // Catlike Coding's FlowUVW ("Texture Distortion") at the unwrapped time = speed * seconds + noise.
        public static (double u, double v, double weight) CatlikeFlowUVW(double u, double v, double flowU, double flowV, double jumpU, double jumpV,
            double flowOffset, double tiling, double time, bool flowB)
        {
            double phaseOffset = flowB ? 0.5 : 0.0;
            double progress = Frac(time + phaseOffset);
            return ((u - flowU * (progress + flowOffset)) * tiling + phaseOffset + (time - progress) * jumpU,
                    (v - flowV * (progress + flowOffset)) * tiling + phaseOffset + (time - progress) * jumpV,
                    1 - Math.Abs(1 - 2 * progress));
        }

        // normalize(a * wa + b * wb) with z kept >= 1e-3.
        public static D3 BlendFlowNormals(D3 a, double wa, D3 b, double wb)
        {
            var n = a * wa + b * wb;
            return new D3(n.X, n.Y, Math.Max(n.Z, 1e-3)).Normalized;
        }

        public static D3 NormalTangentToWorld(D3 n, D3 tangent, D3 bitangent, D3 normal) =>
            (tangent * n.X + bitangent * n.Y + normal * n.Z).Normalized;

        // Clip -> screen position, xy in [0, w], y scaled by the projection flip (URP's positionNDC).
        public static (double x, double y, double z, double w) ScreenPosition(double x, double y, double z, double w, double flip) =>
            ((x + w) * 0.5, (y * flip + w) * 0.5, z, w);

        public static (double u, double v) ScreenUV(double x, double y, double w) => (x / w, y / w);

        // saturate(screenUV + normal.xz * strength): refraction and planar reflection alike.
        public static (double u, double v) OffsetUV(double u, double v, D3 normal, double strength) =>
            (Saturate(u + normal.X * strength), Saturate(v + normal.Z * strength));

        public static double FresnelSchlick(double cosTheta, double f0) => f0 + (1 - f0) * Math.Pow(1 - Saturate(cosTheta), 5);

        // The view ray reflected at the surface, met with the plane dot(n, p) + d = 0 (n towards the camera).
        // Miss when the ray is parallel to or leaves the plane, or the water point is behind it.
        // along = dot(plane normal, reflected ray): < 0 heads into the plane.
        public static (D3 hit, bool isHit, double distance, double along) AnalyticBackgroundHit(D3 position, D3 camera, D3 normal, D3 planeNormal, double planeD)
        {
            var incident = (position - camera).Normalized;
            var reflected = incident - normal * (2 * D3.Dot(normal, incident));
            double along = D3.Dot(planeNormal, reflected);
            double side = D3.Dot(planeNormal, position) + planeD;
            if (along >= 0 || side < 0) return (default, false, 0, along);
            double t = -side / along;
            return (position + reflected * t, true, t, along);
        }

        // The background quad's UV at a world point: uv = (dot(p, u.xyz) + u.w, dot(p, v.xyz) + v.w); xy clamped
        // to [0, 1]; z = saturate(distance to the nearest quad edge in UV / edgeFade), 0 off the quad, with
        // edgeFade below 1e-4 taken as 1e-4 (a hard edge). edge: that distance, unclamped (< 0 off the quad);
        // terms: the larger sum of the magnitudes of the summed terms, for tolerances.
        public static (double u, double v, double visibility, double edge, double terms) BackgroundUV(D3 hit, double[] u, double[] v, double edgeFade)
        {
            double uu = hit.X * u[0] + hit.Y * u[1] + hit.Z * u[2] + u[3];
            double vv = hit.X * v[0] + hit.Y * v[1] + hit.Z * v[2] + v[3];
            double terms = Math.Max(Math.Abs(hit.X * u[0]) + Math.Abs(hit.Y * u[1]) + Math.Abs(hit.Z * u[2]) + Math.Abs(u[3]),
                                    Math.Abs(hit.X * v[0]) + Math.Abs(hit.Y * v[1]) + Math.Abs(hit.Z * v[2]) + Math.Abs(v[3]));
            double edge = Math.Min(Math.Min(uu, 1 - uu), Math.Min(vv, 1 - vv));
            return (Saturate(uu), Saturate(vv), Saturate(edge / Math.Max(edgeFade, 1e-4)), edge, terms);
        }

        // Sunlight travelling straight down, refracted into water (index eta over air) at the unit normal n
        // by Snell's law in vector form; returned pointing up, towards the sun.
        public static D3 CausticsRay(D3 n, double eta)
        {
            var down = new D3(0, -1, 0);
            double ratio = 1 / eta;
            double cosIncident = -D3.Dot(n, down);
            double sin2Refracted = ratio * ratio * (1 - cosIncident * cosIncident);
            var refracted = down * ratio + n * (ratio * cosIncident - Math.Sqrt(1 - sin2Refracted));
            return -refracted;
        }

        public static (double u, double v) SunMapUV(D3 ray, double depth, double scale) =>
            (0.5 + ray.X / Math.Max(ray.Y, 1e-3) * depth * scale, 0.5 + ray.Z / Math.Max(ray.Y, 1e-3) * depth * scale);

        // behind * (1 + max(caustics, 0) * max(strength, 0) * max(light, 0)), per channel.
        public static D3 CausticsLit(D3 behind, double caustics, double strength, D3 light)
        {
            double k = Math.Max(caustics, 0) * Math.Max(strength, 0);
            return new D3(behind.X * (1 + k * Math.Max(light.X, 0)), behind.Y * (1 + k * Math.Max(light.Y, 0)), behind.Z * (1 + k * Math.Max(light.Z, 0)));
        }

        // The unshifted UV where the scene at the refracted one is nearer than the water (less the tolerance).
        public static (double u, double v) UnleakedUV(double refractedU, double refractedV, double screenU, double screenV,
            double sceneEyeDepth, double waterEyeDepth, double tolerance)
            => sceneEyeDepth >= waterEyeDepth - Math.Max(tolerance, 0) ? (refractedU, refractedV) : (screenU, screenV);

        // smoothstep(0, max(width, 1e-4), distance to the nearest edge of the unit square).
        public static double OutlineFade(double u, double v, double width)
        {
            double d = Math.Min(Math.Min(u, 1 - u), Math.Min(v, 1 - v));
            double t = Saturate(d / Math.Max(width, 1e-4));
            return t * t * (3 - 2 * t);
        }

        public static double ReflectionCover(double k, double alpha) => k * Saturate(alpha);

        // Normalised Blinn-Phong glint: lightColor * max(strength, 0) * (e + 8) / 8 * saturate(n.h)^e * saturate(n.l),
        // e = max(shininess, 1), h = normalize(l + v) (zero when l = -v, so the glint is 0).
        public static D3 Specular(D3 normal, D3 view, D3 light, D3 color, double shininess, double strength)
        {
            var sum = light + view;
            var half = sum * (1 / Math.Sqrt(Math.Max(D3.Dot(sum, sum), 1e-8)));
            double e = Math.Max(shininess, 1);
            double glint = Math.Pow(Saturate(D3.Dot(normal, half)), e) * (e + 8) / 8 * Saturate(D3.Dot(normal, light)) * Math.Max(strength, 0);
            return color * glint;
        }

        // The depth tier (WaterDepth.hlsl). The vertex pulled towards the camera by the fraction bias (clamped to
        // [0, 1]) of its distance.
        public static D3 DepthTestPosition(D3 position, D3 camera, double bias) => position + (camera - position) * Saturate(bias);

        // Signed thickness along the view ray: the eye-depth difference scaled by distance / water eye depth (>= 1e-4).
        public static double Thickness(double sceneEyeDepth, double waterEyeDepth, double distance) =>
            (sceneEyeDepth - waterEyeDepth) * distance / Math.Max(waterEyeDepth, 1e-4);

        // The soft edge: saturate(2 + 2 * thickness / (bias * distance)), the band at least 1e-5: 1 down to half the
        // band in front of the water, 0 at the whole band.
        public static double DepthEdge(double thickness, double distance, double bias) =>
            Saturate(2 + 2 * thickness / Math.Max(bias * distance, 1e-5));

        // Refraction factor: 1 + t / (t + scale) for the thickness t >= 0 behind the water (scale at least 1e-4).
        public static double DepthRefraction(double thickness, double scale)
        {
            double t = Math.Max(thickness, 0);
            return 1 + t / (t + Math.Max(scale, 1e-4));
        }

        // Known depth: 0 where the raw scene depth is the far clip value (within 1e-6), else 1.
        public static double DepthKnown(double rawSceneDepth, double rawFarClip) => Math.Abs(rawSceneDepth - rawFarClip) >= 1e-6 ? 1 : 0;

        // Beer-Lambert: 1 - (1 - saturate(cover)) * exp(-max(absorption, 0) * max(thickness, 0)).
        public static double AbsorbedCover(double cover, double thickness, double absorption) =>
            1 - (1 - Saturate(cover)) * Math.Exp(-Math.Max(absorption, 0) * Math.Max(thickness, 0));

        // A virtual object in front of the water: the depth texture nearer than the real world's depth by more than
        // 0.1 % of it (or the real world unknown: nearer than the near plane, 0 included) and no farther than the water.
        public static double VirtualInFront(double scene, double real, double water, double near, double available)
        {
            bool realKnown = real >= near;
            bool isReal = realKnown && scene >= real * (1 - 0.001);
            return Saturate(available) * (!isReal && scene <= water ? 1 : 0);
        }
    }
}
