using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using SailingPlus.ARWater.Tools.Shaders;

namespace SailingPlus.ARWater.Tools.Bench
{
    // arwater-tools bench: the paper's configurations measured in one run. Prints the tables and writes
    // Documentation~/performance.md. Numbers only: nothing here passes or fails on a time.
    public static class BenchCommand
    {
        public const string Help = "performance of the paper's configurations: shader statistics (SPIR-V, Adreno), lavapipe frame times; writes " + PerformanceMarkdown.RelativePath;

        public sealed class Options
        {
            public int Frames = 40;
            public int Warmup = 2;
            public int Width = 1080;
            public int Height = 2400;
            public string Pose = "default";       // a CameraPath pose: default, close, far, down
            public bool Timing = true;
            public bool BuildAdreno;
            public bool AutoBuildAdreno = true;   // build ir3_compiler when it is missing (--no-build-adreno: skip it)
            public bool Write = true;
            public string Output;                 // null: Documentation~/performance.md
            public List<string> Only = new List<string>();
        }

        const string Usage =
            "usage: arwater-tools bench [--frames N] [--warmup N] [--size small|phone|WxH] [--pose NAME] [--no-timing] [--build-adreno | --no-build-adreno]\n" +
            "                           [--out FILE | --no-write] [--only ID[,ID...]]\n" +
            "  --frames N      timed frames per configuration (default 40)\n" +
            "  --warmup N      untimed frames first, per configuration (default 2; pipelines are created on first use)\n" +
            "  --size S        frame size as in the preview: small = 270x600, phone = 1080x2400 (OPPO A54 5G, portrait;\n" +
            "                  the default) or WxH (8..4096)\n" +
            "  --pose NAME     the preview's camera pose: default, close, far, down (default: default)\n" +
            "  --no-timing     shader statistics only\n" +
            "  --build-adreno  build Mesa's ir3_compiler first (shared/tools/adreno-shader-stats/build.sh, minutes); the bench\n" +
            "                  also does this by itself when no ir3_compiler is found\n" +
            "  --no-build-adreno  do not build it when missing: the Adreno columns and the estimate are skipped\n" +
            "  --out FILE      write the Markdown there instead of " + PerformanceMarkdown.RelativePath + "\n" +
            "  --no-write      print only\n" +
            "  --only IDS      these configurations only (then nothing is written unless --out is given)";

        public static int Run(string[] args)
        {
            Options o;
            try
            {
                o = Parse(args);
            }
            catch (ArgumentException e)
            {
                Console.Error.WriteLine("bench: " + e.Message);
                Console.Error.WriteLine(Usage);
                return 2;
            }
            if (o == null) { Console.WriteLine(Usage); return 0; }

            var clock = Stopwatch.StartNew();
            string missing = ShaderTools.Missing();
            if (missing != null) { Console.Error.WriteLine("bench: " + missing); return 1; }

            if (!o.BuildAdreno && o.AutoBuildAdreno && AdrenoCompiler.Locate(out _) == null)
            {
                Console.Error.WriteLine("bench: no ir3_compiler yet: building it once with shared/tools/adreno-shader-stats/build.sh " +
                                        "(apt packages and Mesa's source, about 5 to 10 minutes on 2 cores; --no-build-adreno skips it)");
                o.BuildAdreno = true;
            }
            if (o.BuildAdreno)
            {
                int built = AdrenoCompiler.Build(Console.Error);
                if (built != 0) Console.Error.WriteLine($"bench: build.sh failed (exit {built}); going on without Adreno statistics");
            }

            var configurations = o.Only.Count == 0 ? BenchConfiguration.All.ToList() : o.Only.Select(BenchConfiguration.Find).ToList();
            if (o.Only.Count > 0 && !configurations.Any(c => c.Id == BenchConfiguration.BaseId))
                configurations.Insert(0, BenchConfiguration.Base);   // every ratio is to the base shader of the same run

            var result = new BenchResult
            {
                CommandLine = "Tools~/bench" + (args.Length > 0 ? " " + string.Join(" ", args) : ""),
                Configurations = configurations,
                Machine = MachineProbe.Describe(),
                Width = o.Width,
                Height = o.Height,
                Frames = o.Frames,
                WarmupFrames = o.Warmup,
            };

            var adreno = AdrenoCompiler.Locate(out string skip);
            result.AdrenoNote = skip;
            if (skip != null) Console.Error.WriteLine("bench: " + skip);
            result.Machine.AdrenoCompiler = adreno == null ? null : DescribeAdreno(adreno);

            Console.Error.WriteLine($"bench: shader statistics of {configurations.Count} configurations");
            result.Shaders = ShaderCosts.Measure(configurations, adreno);

            if (o.Timing) FrameBench.Measure(result, o, Console.Error);
            else result.TimingNote = "run with --no-timing.";

            result.ElapsedSeconds = clock.Elapsed.TotalSeconds;
            Console.WriteLine(ConsoleReport(result));

            string output = o.Output ?? (o.Only.Count == 0 && o.Write ? Path.Combine(RepoPaths.Root, PerformanceMarkdown.RelativePath) : null);
            if (o.Write && output != null)
            {
                Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(output)));
                File.WriteAllText(output, PerformanceMarkdown.Write(result));
                Console.WriteLine($"bench: wrote {output} ({F(result.ElapsedSeconds)} s)");
            }
            else
            {
                Console.WriteLine($"bench: done in {F(result.ElapsedSeconds)} s (nothing written)");
            }
            return 0;
        }

        // Null for --help.
        public static Options Parse(string[] args)
        {
            var o = new Options();
            for (int i = 0; i < args.Length; i++)
            {
                string a = args[i];
                string Next() => i + 1 < args.Length ? args[++i] : throw new ArgumentException(a + " needs a value");
                switch (a)
                {
                    case "-h":
                    case "--help": return null;
                    case "--frames": o.Frames = Positive(a, Next()); break;
                    case "--warmup": o.Warmup = Positive(a, Next(), allowZero: true); break;
                    case "--size": (o.Width, o.Height) = Preview.PreviewCommand.ParseSize(Next()); break;
                    case "--pose":
                    {
                        string v = Next();
                        if (!Preview.CameraPath.All.Any(p => string.Equals(p.Name, v, StringComparison.OrdinalIgnoreCase)))
                            throw new ArgumentException($"--pose {v}: expected one of {string.Join(", ", Preview.CameraPath.All.Select(p => p.Name))}");
                        o.Pose = v;
                        break;
                    }
                    case "--no-timing": o.Timing = false; break;
                    case "--build-adreno": o.BuildAdreno = true; break;
                    case "--no-build-adreno": o.AutoBuildAdreno = false; break;
                    case "--out": o.Output = Next(); break;
                    case "--no-write": o.Write = false; break;
                    case "--only":
                        foreach (string id in Next().Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries))
                        {
                            BenchConfiguration.Find(id);
                            o.Only.Add(id);
                        }
                        break;
                    default: throw new ArgumentException("unknown option " + a);
                }
            }
            return o;
        }

        static int Positive(string option, string value, bool allowZero = false)
        {
            if (!int.TryParse(value, NumberStyles.Integer, CultureInfo.InvariantCulture, out int n) || n < (allowZero ? 0 : 1))
                throw new ArgumentException($"{option} {value}: expected a whole number {(allowZero ? ">= 0" : ">= 1")}");
            return n;
        }

        // The compiler and the Mesa source it was built from (build.sh keeps it beside bin/ as src/mesa-<version>).
        static string DescribeAdreno(AdrenoCompiler adreno)
        {
            string version = null;
            string src = Path.Combine(Path.GetDirectoryName(Path.GetDirectoryName(adreno.CompilerPath)) ?? "", "src");
            if (Directory.Exists(src))
                version = Directory.GetDirectories(src, "mesa-*").Select(Path.GetFileName).OrderBy(n => n, StringComparer.Ordinal).LastOrDefault();
            return $"Mesa's freedreno ir3_compiler{(version != null ? " (" + version.Replace("mesa-", "Mesa ") + ")" : "")}, --gpu {AdrenoCompiler.Gpu}, " +
                   $"at {Home(adreno.CompilerPath)}, through {Home(adreno.StatsScript)}";
        }

        // ~ for the home folder: the page is checked in, the user's name is not part of the record.
        static string Home(string path)
        {
            string home = Environment.GetFolderPath(Environment.SpecialFolder.UserProfile);
            return home.Length > 1 && path.StartsWith(home + "/", StringComparison.Ordinal) ? "~" + path.Substring(home.Length) : path;
        }

        public static string ConsoleReport(BenchResult r)
        {
            var sb = new System.Text.StringBuilder();
            sb.Append("Per fragment shader (SPIR-V: samples, arith; Adreno ").Append(AdrenoCompiler.Gpu).Append(" via Mesa ir3):\n");
            if (r.AdrenoNote != null) sb.Append(r.AdrenoNote).Append('\n');
            sb.Append(PerformanceMarkdown.ShaderTable(r)).Append('\n');
            sb.Append("Frame times on lavapipe (a CPU proxy, not phone times):\n");
            sb.Append(PerformanceMarkdown.TimingSection(r)).Append('\n');
            sb.Append("Adreno 619 estimate of the package's passes (a static model, not a measurement):\n");
            sb.Append(PerformanceMarkdown.EstimateSection(r)).Append('\n');
            sb.Append("Next to the paper's Table 1 (").Append(PaperTable1.Device).Append(", 30 fps cap):\n");
            sb.Append(PerformanceMarkdown.ComparisonTable(r)).Append('\n');
            sb.Append(PerformanceMarkdown.DistortionSection(r)).Append('\n');
            sb.Append("Reflection only where the water is:\n");
            sb.Append(PerformanceMarkdown.ReflectionBoundsSection(r));
            string opaque = PerformanceMarkdown.OpaqueDownsamplingSection(r);
            if (opaque != null) sb.Append("\nRefraction and URP's opaque-texture downsampling:\n").Append(opaque);
            return sb.ToString();
        }

        static string F(double seconds) => seconds.ToString("F0", CultureInfo.InvariantCulture);
    }
}
