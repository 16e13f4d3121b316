using System;
using System.Collections.Generic;
using SailingPlus.ARWater.Tools.Images;

namespace SailingPlus.ARWater.Tools.Textures
{
    // Parameters of Textures/WaterWaves.png. The defaults are what the committed file is made with.
    public sealed class WaterNormalSettings
    {
        public const int DefaultSize = 512;
        public const uint DefaultSeed = 7;

        public int Size { get; set; } = DefaultSize;
        public uint Seed { get; set; } = DefaultSeed;

        // The height field is a sum of WaveCount sine waves, evenly spread over all directions, each with a
        // whole number of cycles across the texture (so it tiles exactly), between MinCycles and MaxCycles
        // (log-uniform), with random phases.
        public int WaveCount { get; set; } = 128;
        public double MinCycles { get; set; } = 6;
        public double MaxCycles { get; set; } = 48;

        // Amplitude ~ cycles^-SpectrumExponent: 1 gives every wave the same slope; higher calms the small ripples.
        public double SpectrumExponent { get; set; } = 1.2;

        // Root-mean-square slope |grad h| of the surface (0.3 is a tilt of about 17 degrees); heights are
        // scaled to hit it. The shader scales the tilt further with _NormalStrength.
        public double RmsSlope { get; set; } = 0.3;

        // The light this surface focuses, baked into the blue channel.
        public CausticMapSettings Caustics { get; set; } = new CausticMapSettings();
    }

    // The water normal map (_NormalMap): the slopes of a tileable height field of small ripples, the tangent-space
    // normal (-dh/du, -dh/dv, 1) before normalising, by central differences with wrap-around, x and y stored as
    // x * 0.5 + 0.5 in RG (Unity's convention, OpenGL style: +X = +u, +Y = +v = up in the image; the shader
    // normalises, ShaderLibrary/WaterNormals.hlsl), and in B the light the same ripples focus on the ground
    // (CausticMap): the water's flow samples carry its caustics at no extra fetch. Imported as linear data
    // (textureType 0), not as a Normal map, which would re-encode RG as a unit normal and drop B.
    public static class WaterNormalMap
    {
        public const PngFormat Format = PngFormat.Rgb8;

        public static Image Generate(WaterNormalSettings settings = null)
        {
            settings ??= new WaterNormalSettings();
            int n = settings.Size;
            if (n < 4) throw new ArgumentOutOfRangeException(nameof(settings), $"normal map size must be at least 4, got {n}");
            if (!(settings.MinCycles >= 1 && settings.MaxCycles >= settings.MinCycles && settings.MaxCycles < n / 2.0))
                throw new ArgumentOutOfRangeException(nameof(settings), $"wave cycles must satisfy 1 <= MinCycles <= MaxCycles < Size / 2 (got {settings.MinCycles}..{settings.MaxCycles} for {n})");
            var heights = HeightField(settings);
            return NormalsFromHeight(heights, n, settings.RmsSlope, CausticMap.Values(heights, settings));
        }

        // Heights h[j * size + i] (j from the bottom), one period of the wave sum over the texture.
        public static double[] HeightField(WaterNormalSettings settings)
        {
            int n = settings.Size;
            // sin(2 pi m / n) for m = 0..n-1: with whole cycles, kx * i + ky * j wraps mod n exactly.
            var sin = new double[n];
            var cos = new double[n];
            for (int m = 0; m < n; m++)
            {
                sin[m] = Math.Sin(2 * Math.PI * m / n);
                cos[m] = Math.Cos(2 * Math.PI * m / n);
            }
            var waves = Waves(settings);
            var heights = new double[n * n];
            // Row by row, every wave per row, so the row stays in cache; each texel still sums the waves in order.
            for (int j = 0; j < n; j++)
            {
                int k = j * n;
                foreach (var w in waves)
                {
                    double sp = Math.Sin(w.phase) * w.amplitude, cp = Math.Cos(w.phase) * w.amplitude;
                    int kx = ((w.kx % n) + n) % n, ky = ((w.ky % n) + n) % n;
                    int m = (int)((long)ky * j % n);
                    for (int i = 0; i < n; i++)
                    {
                        // sin(theta + phase) = sin(theta) cos(phase) + cos(theta) sin(phase)
                        heights[k + i] += sin[m] * cp + cos[m] * sp;
                        m += kx;
                        if (m >= n) m -= n;
                    }
                }
            }
            return heights;
        }

        // The waves: integer wave vector (cycles across the texture), amplitude, phase.
        public static List<(int kx, int ky, double amplitude, double phase)> Waves(WaterNormalSettings settings)
        {
            var waves = new List<(int, int, double, double)>();
            uint state = PeriodicNoise.Hash(settings.Seed);
            double Next()
            {
                state = PeriodicNoise.Hash(state + 0x9E3779B9u);
                return PeriodicNoise.Unit(state);
            }
            while (waves.Count < settings.WaveCount)
            {
                double cycles = settings.MinCycles * Math.Pow(settings.MaxCycles / settings.MinCycles, Next());
                // Stratified over half a turn (a wave and its opposite have the same crests): every
                // direction gets its share, so no direction dominates by chance.
                double angle = Math.PI * (waves.Count + Next()) / settings.WaveCount;
                double phase = 2 * Math.PI * Next();
                int kx = (int)Math.Round(cycles * Math.Cos(angle)), ky = (int)Math.Round(cycles * Math.Sin(angle));
                if (kx == 0 && ky == 0) continue;
                double k = Math.Sqrt(kx * kx + ky * ky);
                waves.Add((kx, ky, Math.Pow(k, -settings.SpectrumExponent), phase));
            }
            return waves;
        }

        // Tangent-space normals of heights (j from the bottom, in units where the texture is 1 wide), scaled
        // so the RMS slope is rmsSlope (0 or less: use the heights as they are), in RG; blue[j * size + i] in B.
        public static Image NormalsFromHeight(double[] heights, int size, double rmsSlope, float[] blue)
        {
            if (heights.Length != size * size) throw new ArgumentException($"a {size}x{size} height field needs {size * size} values, got {heights.Length}");
            if (blue.Length != heights.Length) throw new ArgumentException($"a {size}x{size} map needs {size * size} blue values, got {blue.Length}");
            var du = new double[heights.Length];
            var dv = new double[heights.Length];
            double sumSquares = 0;
            double inverseStep = size / 2.0; // central difference over two texels of 1 / size each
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

            var image = new Image(size, size);
            for (int j = 0; j < size; j++)
            {
                int row = Texels.Row(image, j);
                for (int i = 0; i < size; i++)
                {
                    int k = j * size + i;
                    // Slopes beyond 1 (45 degrees) are clipped: the shipped ripples stay far below (a test checks).
                    double x = Math.Clamp(-du[k] * scale, -1, 1), y = Math.Clamp(-dv[k] * scale, -1, 1);
                    image.SetPixel(i, row, (float)(x * 0.5 + 0.5), (float)(y * 0.5 + 0.5), blue[k], 1f);
                }
            }
            return image;
        }

        // The unit tangent-space normal the shader makes of texel (i, j), j counted from the bottom
        // (ARWaterUnpackNormalRG at strength 1, normalised).
        public static (double x, double y, double z) Decode(Image normalMap, int i, int j)
        {
            var p = normalMap.GetPixel(i, Texels.Row(normalMap, j));
            double x = p.r * 2.0 - 1.0, y = p.g * 2.0 - 1.0, length = Math.Sqrt(x * x + y * y + 1.0);
            return (x / length, y / length, 1.0 / length);
        }

        // The caustics the shader reads from texel (i, j): the blue channel.
        public static double Caustics(Image normalMap, int i, int j) => normalMap.GetPixel(i, Texels.Row(normalMap, j)).b;
    }
}
