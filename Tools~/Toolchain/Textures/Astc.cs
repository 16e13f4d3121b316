using System;
using System.IO;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Textures
{
    // What Android's ASTC does to a texture's data: Arm's astcenc (Debian's astcenc, Tools~/install-deps) compresses and
    // decodes it as linear LDR at Unity's Normal compression quality, and the decoded texels are compared with the
    // source's. The shaders read every channel of the package's textures as data, so the error is measured per channel
    // against that channel's own contrast.
    public static class Astc
    {
        // TextureImporterFormat values of the ASTC blocks (csharp-api.tsv) and -1, Automatic.
        public const int Automatic = -1, Block4x4 = 48, Block5x5 = 49, Block6x6 = 50, Block8x8 = 51;

        // The block a platform setting gives on Android with ASTC. Automatic: 6x6, the block users report Unity picking for
        // a Normal quality RGB(A) texture (its choice is native code, not verified here).
        public static string BlockOf(int importerFormat) => importerFormat switch
        {
            Automatic or Block6x6 => "6x6",
            Block4x4 => "4x4",
            Block5x5 => "5x5",
            Block8x8 => "8x8",
            _ => throw new ArgumentOutOfRangeException(nameof(importerFormat), importerFormat, "not an ASTC format of TextureImporterFormat"),
        };

        public static bool Available => Find() != null;

        // The PNG at pngPath compressed with block (e.g. "4x4") and decoded again: what the phone samples.
        public static Image RoundTrip(string pngPath, string block)
        {
            string tool = Find() ?? throw new InvalidOperationException("astcenc is not installed: Tools~/install-deps installs it (Debian package astcenc)");
            string output = Path.Combine(Path.GetTempPath(), $"arwater-astc-{Guid.NewGuid():N}.png");
            try
            {
                // -tl: compress and decompress, linear LDR (the textures are imported with sRGB off); -medium: Normal quality.
                var run = ShaderTools.Run(tool, new[] { "-tl", pngPath, output, block, "-medium", "-silent" }, Directory.GetCurrentDirectory());
                if (run.ExitCode != 0 || !File.Exists(output))
                    throw new InvalidOperationException($"astcenc failed on {pngPath} ({block}, exit {run.ExitCode}): {run.Output}");
                return Png.Read(output);
            }
            finally
            {
                if (File.Exists(output)) File.Delete(output);
            }
        }

        // Per channel: the RMS difference of decoded from source over the source channel's standard deviation (0: exact;
        // a channel without contrast gives 0 when unchanged, infinity otherwise).
        public static double[] RelativeError(Image source, Image decoded)
        {
            if (source.Width != decoded.Width || source.Height != decoded.Height)
                throw new ArgumentException($"sizes differ: {source.Width}x{source.Height} and {decoded.Width}x{decoded.Height}");
            int n = source.Width * source.Height;
            var result = new double[4];
            for (int c = 0; c < 4; c++)
            {
                double mean = 0;
                for (int i = 0; i < n; i++) mean += source.Pixels[i * 4 + c];
                mean /= n;
                double variance = 0, error = 0;
                for (int i = 0; i < n; i++)
                {
                    double s = source.Pixels[i * 4 + c], d = decoded.Pixels[i * 4 + c] - s;
                    variance += (s - mean) * (s - mean);
                    error += d * d;
                }
                result[c] = variance > 0 ? Math.Sqrt(error / variance) : error > 0 ? double.PositiveInfinity : 0.0;
            }
            return result;
        }

        static string Find() => ShaderTools.Find("astcenc");
    }
}
