using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Textures;

namespace SailingPlus.ARWater.Tools.Tests.Textures
{
    // The files in Textures/ are exactly what `Tools~/tool textures` makes.
    public class CommittedTexturesTests
    {
        static string Folder => TexturesCommand.DefaultFolder;

        [Test]
        public void CommittedPngsAreWhatTheGeneratorsMake()
        {
            foreach (var o in TextureChecks.Generated)
            {
                string path = Path.Combine(Folder, o.FileName);
                Assert.That(File.Exists(path), Is.True, $"{path} is missing; run Tools~/tool textures");
                byte[] committed = File.ReadAllBytes(path);
                // Pixels first: if only the bytes differ, this runtime's zlib compresses differently.
                Assert.That(Image.MaxDifference(Png.Decode(committed), Png.Decode(o.Png)), Is.EqualTo(0f), $"{o.FileName}: pixels differ from the generator's; run Tools~/tool textures");
                Assert.That(committed, Is.EqualTo(o.Png), $"{o.FileName}: same pixels but other bytes (another zlib?); run Tools~/tool textures");
            }
        }

        [Test]
        public void CommittedMetasHoldTheImportSettings()
        {
            foreach (var o in TextureChecks.Generated)
            {
                string path = Path.Combine(Folder, o.FileName);
                Assert.That(File.ReadAllText(path + ".meta"), Is.EqualTo(TextureMeta.ContentsFor(path, o.Import)), o.FileName + ".meta");
            }
            Assert.That(File.ReadAllText(Folder + ".meta"), Does.Contain("folderAsset: yes"), "Textures/ has its folder .meta");
            var guids = TextureChecks.Generated.Select(o => TextureMeta.ExistingGuid(Path.Combine(Folder, o.FileName) + ".meta")).ToList();
            Assert.That(guids, Is.Unique);
        }

        [Test]
        public void CommandWritesAndChecksAFolder()
        {
            string dir = Path.Combine(Path.GetTempPath(), "arwater-textures-" + Guid.NewGuid().ToString("N"));
            try
            {
                Assert.That(TexturesCommand.Run(new[] { "--out", dir }), Is.EqualTo(0));
                Assert.That(Directory.GetFiles(dir).Select(Path.GetFileName).OrderBy(n => n, StringComparer.Ordinal), Is.EqualTo(new[]
                {
                    "CausticsSun.png", "CausticsSun.png.meta", "FlowMap.png", "FlowMap.png.meta", "WaterWaves.png", "WaterWaves.png.meta",
                }));
                Assert.That(TexturesCommand.Run(new[] { "--out", dir, "--check" }), Is.EqualTo(0), "fresh output is up to date");

                string guid = TextureMeta.ExistingGuid(Path.Combine(dir, "FlowMap.png.meta"));
                Assert.That(TexturesCommand.Run(new[] { "--out", dir }), Is.EqualTo(0));
                Assert.That(TextureMeta.ExistingGuid(Path.Combine(dir, "FlowMap.png.meta")), Is.EqualTo(guid), "regenerating keeps the GUID");

                string sun = Path.Combine(dir, "CausticsSun.png");
                byte[] bytes = File.ReadAllBytes(sun);
                bytes[bytes.Length / 2] ^= 0x40;
                File.WriteAllBytes(sun, bytes);
                Assert.That(TexturesCommand.Run(new[] { "--out", dir, "--check" }), Is.EqualTo(1), "a changed file is caught");
                Assert.That(TexturesCommand.Run(new[] { "--bogus" }), Is.EqualTo(2));
            }
            finally
            {
                if (Directory.Exists(dir)) Directory.Delete(dir, true);
            }
        }
    }
}
