using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Textures;

namespace SailingPlus.ARWater.Tools.Tests.Textures
{
    // The package's textures as an Android phone samples them: each compressed with the ASTC block its .meta gives
    // Android (Automatic: 6x6) keeps every channel the shaders read within a tenth of that channel's contrast (RMS
    // error over standard deviation). astcenc comes with Tools~/install-deps.
    public class AstcTests
    {
        const double Tolerance = 0.10;

        static string PathOf(string file) => Path.Combine(TexturesCommand.DefaultFolder, file);

        static double[] ErrorAtItsAndroidFormat(string file, out string block)
        {
            block = Astc.BlockOf(TextureMeta.AndroidFormat(File.ReadAllText(PathOf(file) + ".meta")));
            return Astc.RelativeError(Png.Read(PathOf(file)), Astc.RoundTrip(PathOf(file), block));
        }

        static string Describe(double[] e) => string.Join(", ", "RGBA".Select((c, i) => $"{c} {e[i]:F3}"));

        [SetUp]
        public void NeedsTheEncoder()
        {
            Assert.That(Astc.Available, Is.True, "astcenc is missing: run Tools~/install-deps (Debian package astcenc)");
        }

        // RG the ripples' slopes, B the caustics they focus: Automatic's 6x6 blurs both past the tolerance, so the
        // .meta gives Android ASTC 4x4.
        [Test]
        public void TheNormalMapKeepsItsSlopesAndCausticsAtItsAndroidFormat()
        {
            double[] e = ErrorAtItsAndroidFormat(TexturesCommand.NormalMapFile, out string block);
            for (int c = 0; c < 3; c++) Assert.That(e[c], Is.LessThan(Tolerance), $"{block}: {Describe(e)}");

            double[] automatic = Astc.RelativeError(Png.Read(PathOf(TexturesCommand.NormalMapFile)), Astc.RoundTrip(PathOf(TexturesCommand.NormalMapFile), Astc.BlockOf(Astc.Automatic)));
            Assert.That(automatic.Take(3).Max(), Is.GreaterThan(Tolerance), $"why the override: 6x6 gives {Describe(automatic)}");
        }

        // RG the flow, A its phase offset; smooth, so Automatic keeps them.
        [Test]
        public void TheFlowMapKeepsItsFlowAndPhaseAtItsAndroidFormat()
        {
            double[] e = ErrorAtItsAndroidFormat(TexturesCommand.FlowMapFile, out string block);
            foreach (int c in new[] { 0, 1, 3 }) Assert.That(e[c], Is.LessThan(Tolerance), $"{block}: {Describe(e)}");
        }

        [Test]
        public void TheSunMapKeepsItsLightAtItsAndroidFormat()
        {
            double[] e = ErrorAtItsAndroidFormat(TexturesCommand.SunMapFile, out string block);
            for (int c = 0; c < 3; c++) Assert.That(e[c], Is.LessThan(Tolerance), $"{block}: {Describe(e)}");
        }

        [Test]
        public void TheErrorIsPerChannelOverItsContrast()
        {
            var source = new Image(2, 1);
            source.SetPixel(0, 0, 0f, 0.5f, 0.2f, 1f);
            source.SetPixel(1, 0, 1f, 0.5f, 0.2f, 1f);
            var decoded = source.Clone();
            decoded[0, 0, 0] = 0.1f;   // R: std 0.5, RMS 0.1 / sqrt(2)
            decoded[1, 0, 2] = 0.3f;   // B: no contrast, changed
            double[] e = Astc.RelativeError(source, decoded);
            Assert.That(e[0], Is.EqualTo(0.1 / Math.Sqrt(2) / 0.5).Within(1e-6));
            Assert.That(e[1], Is.EqualTo(0.0));
            Assert.That(double.IsPositiveInfinity(e[2]), Is.True);
            Assert.That(e[3], Is.EqualTo(0.0));
        }

        [Test]
        public void TheAndroidFormatIsReadFromItsOwnPlatformEntry()
        {
            string guid = "0123456789abcdef0123456789abcdef";
            Assert.That(TextureMeta.AndroidFormat(TextureMeta.Contents(guid, TextureImportSettings.LinearData(clamp: false))), Is.EqualTo(Astc.Automatic));
            var overridden = TextureImportSettings.LinearData(clamp: false);
            overridden.AndroidFormat = Astc.Block4x4;
            string meta = TextureMeta.Contents(guid, overridden);
            Assert.That(TextureMeta.AndroidFormat(meta), Is.EqualTo(Astc.Block4x4));
            // The default platform's entry stays Automatic, not overridden.
            Assert.That(meta, Does.Contain("    buildTarget: DefaultTexturePlatform\n    maxTextureSize: 2048\n    resizeAlgorithm: 0\n    textureFormat: -1\n"));
            Assert.Throws<ArgumentOutOfRangeException>(() => TextureMeta.Contents(guid, new TextureImportSettings { SRgb = false, AndroidFormat = 4 }));
        }
    }
}
