using System;
using System.Collections.Generic;
using System.IO;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Meta;

namespace SailingPlus.ARWater.Tools.Textures
{
    // `arwater-tools textures [--out DIR] [--check]`: writes the package's generated textures and their
    // .meta files (default DIR: Textures/ at the package root). --check writes nothing and fails when a
    // file in DIR differs from what the generators make now.
    public static class TexturesCommand
    {
        public sealed class Output
        {
            public string FileName { get; }
            public byte[] Png { get; }
            public TextureImportSettings Import { get; }

            public Output(string fileName, byte[] png, TextureImportSettings import)
            {
                FileName = fileName;
                Png = png;
                Import = import;
            }
        }

        public const string FlowMapFile = "FlowMap.png";
        public const string NormalMapFile = "WaterWaves.png";
        public const string SunMapFile = "CausticsSun.png";

        public static string DefaultFolder => Path.Combine(RepoPaths.Root, "Textures");

        // Every texture with its default settings, encoded: exactly what the committed files must be.
        public static IReadOnlyList<Output> GenerateAll() => new[]
        {
            new Output(FlowMapFile, Images.Png.Encode(FlowMap.Generate(), FlowMap.Format), TextureImportSettings.LinearData(clamp: false, readable: true)),
            // ASTC 4x4 on Android: Automatic's 6x6 blurs the ripples' slopes and the thin caustic lines they carry
            // (AstcTests).
            new Output(NormalMapFile, Images.Png.Encode(WaterNormalMap.Generate(), WaterNormalMap.Format),
                new TextureImportSettings { TextureType = TextureMeta.TypeDefault, SRgb = false, WrapMode = TextureMeta.WrapRepeat, AndroidFormat = Astc.Block4x4 }),
            new Output(SunMapFile, Images.Png.Encode(SunMap.Generate(), SunMap.Format), TextureImportSettings.LinearData(clamp: true)),
        };

        public static int Run(string[] args)
        {
            string dir = null;
            bool check = false;
            for (int i = 0; i < args.Length; i++)
            {
                if (args[i] == "--out" && i + 1 < args.Length) dir = args[++i];
                else if (args[i] == "--check") check = true;
                else
                {
                    Console.Error.WriteLine("usage: arwater-tools textures [--out DIR] [--check]   (default DIR: Textures/ of the package)");
                    return 2;
                }
            }
            bool packageFolder = dir == null;
            dir = Path.GetFullPath(dir ?? DefaultFolder);
            var outputs = GenerateAll();

            if (check)
            {
                int differences = 0;
                foreach (var o in outputs)
                {
                    string path = Path.Combine(dir, o.FileName);
                    if (!File.Exists(path) || !File.ReadAllBytes(path).AsSpan().SequenceEqual(o.Png))
                    {
                        Console.Error.WriteLine($"{path}: differs from what the generator makes (run `Tools~/tool textures`)");
                        differences++;
                    }
                    string meta = path + ".meta";
                    if (!File.Exists(meta) || File.ReadAllText(meta) != TextureMeta.ContentsFor(path, o.Import))
                    {
                        Console.Error.WriteLine($"{meta}: missing or not the import settings TextureMeta writes");
                        differences++;
                    }
                }
                Console.WriteLine(differences == 0 ? $"textures: {outputs.Count} up to date in {dir}" : $"textures: {differences} file(s) out of date");
                return differences == 0 ? 0 : 1;
            }

            Directory.CreateDirectory(dir);
            if (packageFolder && MetaFiles.Create(dir)) Console.WriteLine("wrote " + dir + ".meta");
            foreach (var o in outputs)
            {
                string path = Path.Combine(dir, o.FileName);
                File.WriteAllBytes(path, o.Png);
                TextureMeta.Write(path, o.Import);
                Console.WriteLine($"wrote {path} ({o.Png.Length} bytes) and its .meta");
            }
            return 0;
        }
    }
}
