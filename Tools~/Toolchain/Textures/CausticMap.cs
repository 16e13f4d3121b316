using System;

namespace SailingPlus.ARWater.Tools.Textures
{
    // Parameters of the caustics packed into the normal map's blue channel (WaterNormalSettings.Caustics). The
    // defaults are what the committed Textures/WaterWaves.png is made with.
    public sealed class CausticMapSettings
    {
        // Rays per side of a height-field texel: a dense grid, RaysPerTexel^2 rays per texel (the gradient bilinear
        // between texels), so every output texel receives many rays even where the light spreads.
        public int RaysPerTexel { get; set; } = 3;

        // Depth of the ground the rays land on, in texture widths. The ripples' curvature focuses the refracted
        // sunlight into a network of lines at about this depth: at 0.05 the lines are faint, beyond 0.2 they cross
        // and break into spots.
        public double Depth { get; set; } = 0.1;

        public double RefractiveIndex { get; set; } = 1.33;

        // Gaussian filter of the landed light, in texels (sigma): rays are points, light is not.
        public double FilterSigma { get; set; } = 1.0;

        // Stored value = 1 - exp(-(irradiance / mean - 1) / Range) where above the mean, else 0: only the light the
        // focusing adds, so the water adds it to what lies behind and never darkens (the spread-out parts store 0).
        public double Range { get; set; } = 1.5;
    }

    // The caustics (the normal map's B, ShaderLibrary/FlowNormals.hlsl): forward light transport through the
    // normal map's own height field, so the light is what the ripples the water shows focus, texel for texel, and
    // moves with them. Sunlight falls straight down on the surface, each ray of a dense grid refracts at the
    // surface normal and travels to the ground Depth below, where it is splatted (bilinear, wrapping, so the map
    // tiles exactly); the landed irradiance, filtered and relative to its mean, is where light focuses: a connected
    // network of bright lines.
    public static class CausticMap
    {
        // Stored values (Value) per texel, j from the bottom: what the normal map's blue channel holds.
        public static float[] Values(double[] heights, WaterNormalSettings surface)
        {
            var irradiance = Irradiance(heights, surface);
            var values = new float[irradiance.Length];
            var settings = surface.Caustics ?? new CausticMapSettings();
            for (int k = 0; k < values.Length; k++) values[k] = (float)Value(irradiance[k], settings.Range);
            return values;
        }

        // The stored value of a relative irradiance: 0 at or below the mean, 1 - exp(-excess / range) above it,
        // so the brightest lines keep their shape instead of clipping into flat white.
        public static double Value(double relativeIrradiance, double range)
            => relativeIrradiance <= 1.0 ? 0.0 : 1.0 - Math.Exp(-(relativeIrradiance - 1.0) / range);

        // Landed irradiance per texel of the surface (j from the bottom) relative to the mean (a flat surface gives
        // 1 everywhere), after the filter.
        public static double[] Irradiance(WaterNormalSettings surface) => Irradiance(WaterNormalMap.HeightField(surface), surface);

        public static double[] Irradiance(double[] heights, WaterNormalSettings surface)
        {
            var settings = surface.Caustics ?? new CausticMapSettings();
            int n = surface.Size;
            if (heights.Length != n * n) throw new ArgumentException($"a {n}x{n} height field needs {n * n} values, got {heights.Length}");
            if (!(settings.Depth >= 0) || !(settings.RefractiveIndex >= 1) || settings.RaysPerTexel < 1 || !(settings.FilterSigma >= 0) || !(settings.Range > 0))
                throw new ArgumentOutOfRangeException(nameof(surface), "caustics: depth >= 0, refractive index >= 1, rays per texel >= 1, filter sigma >= 0 and range > 0");
            int m = n;
            var (gu, gv) = Gradient(heights, m, surface.RmsSlope);

            double eta = 1.0 / settings.RefractiveIndex;
            var accumulated = new double[n * n];
            int rays = m * settings.RaysPerTexel;
            for (int b = 0; b < rays; b++)
            {
                double v = (b + 0.5) / rays;
                for (int a = 0; a < rays; a++)
                {
                    double u = (a + 0.5) / rays;
                    Bilinear(gu, gv, m, u, v, out double du, out double dv);
                    // Tangent-space normal as the normal map stores it; sunlight d = (0, 0, -1).
                    double nx = -du, ny = -dv, nz = 1.0;
                    double inv = 1.0 / Math.Sqrt(nx * nx + ny * ny + nz * nz);
                    nx *= inv; ny *= inv; nz *= inv;
                    double cosI = nz;
                    double k = 1.0 - eta * eta * (1.0 - cosI * cosI);
                    double c = eta * cosI - Math.Sqrt(k);
                    double tx = c * nx, ty = c * ny, tz = -eta + c * nz;
                    // Travel Depth down (tz < 0): the horizontal offset where the ray meets the ground.
                    double x = u + tx / -tz * settings.Depth, y = v + ty / -tz * settings.Depth;
                    Splat(accumulated, n, x * n - 0.5, y * n - 0.5);
                }
            }
            var filtered = Blur(accumulated, n, settings.FilterSigma);
            double mean = 0;
            foreach (double e in filtered) mean += e;
            mean /= filtered.Length;
            for (int i = 0; i < filtered.Length; i++) filtered[i] /= mean;
            return filtered;
        }

        // Central-difference gradient of the heights (wrapping), scaled as WaterNormalMap scales its normals so
        // the RMS slope is rmsSlope: exactly the slopes the normal map encodes.
        static (double[] du, double[] dv) Gradient(double[] heights, int size, double rmsSlope)
        {
            var du = new double[heights.Length];
            var dv = new double[heights.Length];
            double sumSquares = 0, inverseStep = size / 2.0;
            for (int j = 0; j < size; j++)
            {
                int down = Texels.WrapIndex(j - 1, size), up = Texels.WrapIndex(j + 1, size);
                for (int i = 0; i < size; i++)
                {
                    int left = Texels.WrapIndex(i - 1, size), right = Texels.WrapIndex(i + 1, size);
                    int k = j * size + i;
                    du[k] = (heights[j * size + right] - heights[j * size + left]) * inverseStep;
                    dv[k] = (heights[up * size + i] - heights[down * size + i]) * inverseStep;
                    sumSquares += du[k] * du[k] + dv[k] * dv[k];
                }
            }
            double rms = Math.Sqrt(sumSquares / heights.Length);
            double scale = rmsSlope > 0 && rms > 0 ? rmsSlope / rms : 1;
            for (int k = 0; k < du.Length; k++)
            {
                du[k] *= scale;
                dv[k] *= scale;
            }
            return (du, dv);
        }

        // The gradient at (u, v) in [0, 1), bilinear between texel centres, wrapping.
        static void Bilinear(double[] gu, double[] gv, int size, double u, double v, out double du, out double dv)
        {
            double x = u * size - 0.5, y = v * size - 0.5;
            int x0 = (int)Math.Floor(x), y0 = (int)Math.Floor(y);
            double fx = x - x0, fy = y - y0;
            int i0 = Wrap(x0, size), i1 = Wrap(x0 + 1, size), j0 = Wrap(y0, size), j1 = Wrap(y0 + 1, size);
            double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
            du = gu[j0 * size + i0] * w00 + gu[j0 * size + i1] * w10 + gu[j1 * size + i0] * w01 + gu[j1 * size + i1] * w11;
            dv = gv[j0 * size + i0] * w00 + gv[j0 * size + i1] * w10 + gv[j1 * size + i0] * w01 + gv[j1 * size + i1] * w11;
        }

        // One ray's light onto the four texels around (x, y) (texel-centre coordinates), wrapping.
        static void Splat(double[] grid, int size, double x, double y)
        {
            int x0 = (int)Math.Floor(x), y0 = (int)Math.Floor(y);
            double fx = x - x0, fy = y - y0;
            int i0 = Wrap(x0, size), i1 = Wrap(x0 + 1, size), j0 = Wrap(y0, size), j1 = Wrap(y0 + 1, size);
            grid[j0 * size + i0] += (1 - fx) * (1 - fy);
            grid[j0 * size + i1] += fx * (1 - fy);
            grid[j1 * size + i0] += (1 - fx) * fy;
            grid[j1 * size + i1] += fx * fy;
        }

        // Separable Gaussian, wrapping (the map stays tileable).
        static double[] Blur(double[] grid, int size, double sigma)
        {
            if (sigma <= 0) return (double[])grid.Clone();
            int radius = (int)Math.Ceiling(3 * sigma);
            var kernel = new double[2 * radius + 1];
            double sum = 0;
            for (int k = -radius; k <= radius; k++) sum += kernel[k + radius] = Math.Exp(-k * k / (2 * sigma * sigma));
            for (int k = 0; k < kernel.Length; k++) kernel[k] /= sum;
            var rows = new double[grid.Length];
            var result = new double[grid.Length];
            for (int j = 0; j < size; j++)
                for (int i = 0; i < size; i++)
                {
                    double s = 0;
                    for (int k = -radius; k <= radius; k++) s += grid[j * size + Wrap(i + k, size)] * kernel[k + radius];
                    rows[j * size + i] = s;
                }
            for (int j = 0; j < size; j++)
                for (int i = 0; i < size; i++)
                {
                    double s = 0;
                    for (int k = -radius; k <= radius; k++) s += rows[Wrap(j + k, size) * size + i] * kernel[k + radius];
                    result[j * size + i] = s;
                }
            return result;
        }

        static int Wrap(int i, int size)
        {
            i %= size;
            return i < 0 ? i + size : i;
        }
    }
}
