using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;

namespace SailingPlus.ARWater.Tools.Bench
{
    // Offline Adreno 6xx statistics of one GLSL ES fragment shader, from Mesa's open-source freedreno ir3
    // compiler through shared/tools/adreno-shader-stats/stats.sh (one "key=value ..." line per shader).
    // Not Qualcomm's driver compiler: compare variants with it, do not read the counts as cycles on a phone.
    public sealed class AdrenoStats
    {
        // The keys the bench reports (stats.sh prints more; all are kept in Values).
        public static readonly IReadOnlyList<string> ReportedKeys = new[] { "instr", "non_nops", "tex_total", "full_regs", "max_waves" };

        public string Gpu { get; }
        // Every numeric key of the line; keys printed as NA (the compiler gave no figure) are absent.
        public IReadOnlyDictionary<string, int> Values { get; }

        AdrenoStats(string gpu, IReadOnlyDictionary<string, int> values)
        {
            Gpu = gpu;
            Values = values;
        }

        public int? this[string key] => Values.TryGetValue(key, out int v) ? v : (int?)null;

        // Parses one stats.sh line ("file=x.frag gpu=619 instr=192 nops=41 ... preamble_instr=11"), and from the
        // disassembly --disasm prints, where given, `alu` and `alu_half` (Ir3Disassembly.CountAlu).
        // Throws FormatException for anything else, naming what is wrong.
        public static AdrenoStats Parse(string line, string disassembly = null)
        {
            if (string.IsNullOrWhiteSpace(line)) throw new FormatException("empty Adreno statistics line");
            string gpu = null;
            var values = new Dictionary<string, int>(StringComparer.Ordinal);
            foreach (string token in line.Trim().Split(' ', StringSplitOptions.RemoveEmptyEntries))
            {
                int eq = token.IndexOf('=');
                if (eq <= 0) throw new FormatException($"'{token}' is not key=value in the Adreno statistics line: {line}");
                string key = token.Substring(0, eq), value = token.Substring(eq + 1);
                if (key == "file") continue;
                if (key == "gpu") { gpu = value; continue; }
                if (value == "NA") continue;
                if (!int.TryParse(value, NumberStyles.Integer, CultureInfo.InvariantCulture, out int n))
                    throw new FormatException($"{key}={value} is not a whole number in the Adreno statistics line: {line}");
                values[key] = n;
            }
            if (gpu == null) throw new FormatException("no gpu= in the Adreno statistics line: " + line);
            if (!values.ContainsKey("instr")) throw new FormatException("no instr= in the Adreno statistics line: " + line);
            if (!string.IsNullOrEmpty(disassembly))
            {
                var (alu, half) = Ir3Disassembly.CountAlu(disassembly);
                if (alu > 0)
                {
                    values["alu"] = alu;
                    values["alu_half"] = half;
                }
            }
            return new AdrenoStats(gpu, values);
        }
    }

    // Statistics of one shader, or why there are none.
    public sealed class AdrenoResult
    {
        public AdrenoStats Stats { get; }
        public string Error { get; }

        AdrenoResult(AdrenoStats stats, string error)
        {
            Stats = stats;
            Error = error;
        }

        public static AdrenoResult Failed(string error) => new AdrenoResult(null, error);

        // What stats.sh gave for one file: its exit code, stdout (the line) and stderr (the compiler's complaint).
        public static AdrenoResult FromToolOutput(string shader, int exitCode, string stdout, string stderr)
        {
            string line = (stdout ?? "").Split('\n').Select(l => l.Trim()).LastOrDefault(l => l.StartsWith("file=", StringComparison.Ordinal));
            if (exitCode != 0 || line == null)
            {
                string why = (stderr ?? "").Trim();
                if (why.Length == 0) why = (stdout ?? "").Trim();
                if (why.Length > 600) why = why.Substring(0, 600) + " ...";
                return Failed($"ir3_compiler failed for {shader} (exit {exitCode}){(why.Length > 0 ? ": " + why : ", no output")}");
            }
            try
            {
                return new AdrenoResult(AdrenoStats.Parse(line, stderr), null);
            }
            catch (FormatException e)
            {
                return Failed($"unreadable Adreno statistics for {shader}: {e.Message}");
            }
        }
    }

    // Finds, builds and runs Mesa's ir3_compiler (shared/tools/adreno-shader-stats).
    public sealed class AdrenoCompiler
    {
        public const string Gpu = "619";
        public const string ToolFolder = "adreno-shader-stats";

        public string CompilerPath { get; }
        public string StatsScript { get; }

        AdrenoCompiler(string compiler, string stats)
        {
            CompilerPath = compiler;
            StatsScript = stats;
        }

        // shared/tools/adreno-shader-stats beside the checkout (as RepoPaths.SharedUnityApi finds shared/unity-api),
        // or $ARWATER_ADRENO_TOOLS; null when there is none.
        public static string FindToolFolder(Func<string, string> env = null)
        {
            env ??= Environment.GetEnvironmentVariable;
            string fromEnv = env("ARWATER_ADRENO_TOOLS");
            if (!string.IsNullOrEmpty(fromEnv)) return Directory.Exists(fromEnv) ? Path.GetFullPath(fromEnv) : null;
            for (var dir = new DirectoryInfo(RepoPaths.Root); dir != null; dir = dir.Parent)
            {
                string candidate = Path.Combine(dir.FullName, "shared", "tools", ToolFolder);
                if (File.Exists(Path.Combine(candidate, "stats.sh"))) return candidate;
            }
            return null;
        }

        // Where ir3_compiler is looked for, in order: $IR3_COMPILER, $ADRENO_STATS_DIR/bin, ~/.cache/adreno-shader-stats/bin.
        public static IReadOnlyList<string> CompilerCandidates(Func<string, string> env = null)
        {
            env ??= Environment.GetEnvironmentVariable;
            var list = new List<string>();
            string direct = env("IR3_COMPILER");
            if (!string.IsNullOrEmpty(direct)) list.Add(direct);
            string dir = env("ADRENO_STATS_DIR");
            if (!string.IsNullOrEmpty(dir)) list.Add(Path.Combine(dir, "bin", "ir3_compiler"));
            string home = env("HOME");
            if (string.IsNullOrEmpty(home)) home = Environment.GetFolderPath(Environment.SpecialFolder.UserProfile);
            if (!string.IsNullOrEmpty(home)) list.Add(Path.Combine(home, ".cache", ToolFolder, "bin", "ir3_compiler"));
            return list;
        }

        // The compiler and stats.sh, or null with a message saying how to get them.
        public static AdrenoCompiler Locate(out string skipMessage, Func<string, string> env = null, string toolFolder = null)
        {
            env ??= Environment.GetEnvironmentVariable;
            toolFolder ??= FindToolFolder(env);
            var candidates = CompilerCandidates(env);
            string compiler = candidates.FirstOrDefault(File.Exists);
            string stats = toolFolder == null ? null : Path.Combine(toolFolder, "stats.sh");
            if (compiler == null)
            {
                skipMessage = "Adreno statistics skipped: no ir3_compiler (looked for " + string.Join(", ", candidates) + "). " +
                              "Build it with `Tools~/bench --build-adreno` (runs " +
                              (toolFolder != null ? Path.Combine(toolFolder, "build.sh") : "shared/tools/adreno-shader-stats/build.sh") +
                              ": Mesa's freedreno compiler from Debian bookworm's mesa source package, a few minutes; needs apt with deb-src entries).";
                return null;
            }
            if (stats == null || !File.Exists(stats))
            {
                skipMessage = $"Adreno statistics skipped: ir3_compiler is at {compiler} but stats.sh is not (looked for shared/tools/{ToolFolder}/stats.sh beside the checkout; set ARWATER_ADRENO_TOOLS to its folder).";
                return null;
            }
            skipMessage = null;
            return new AdrenoCompiler(compiler, stats);
        }

        // Statistics of one GLSL ES 3.00 fragment shader file on an Adreno 619.
        public AdrenoResult Run(string glesFragmentPath, string label = null)
        {
            label ??= glesFragmentPath;
            if (!File.Exists(glesFragmentPath)) return AdrenoResult.Failed("no such GLES file: " + glesFragmentPath);
            var (code, stdout, stderr) = Execute("bash", new[] { StatsScript, "--disasm", "--gpu", Gpu, "--bin", CompilerPath, glesFragmentPath }, redirect: true);
            return AdrenoResult.FromToolOutput(label, code, stdout, stderr);
        }

        // Runs build.sh in the foreground (its progress goes to this console). Returns its exit code.
        public static int Build(TextWriter log)
        {
            string folder = FindToolFolder();
            if (folder == null)
            {
                log.WriteLine($"bench: no shared/tools/{ToolFolder}/build.sh beside the checkout (set ARWATER_ADRENO_TOOLS to its folder)");
                return 1;
            }
            string script = Path.Combine(folder, "build.sh");
            log.WriteLine($"bench: building ir3_compiler with {script} (minutes; it installs its apt build dependencies)");
            var (code, _, _) = Execute("bash", new[] { script }, redirect: false);
            return code;
        }

        static (int code, string stdout, string stderr) Execute(string file, IEnumerable<string> args, bool redirect)
        {
            var psi = new ProcessStartInfo(file) { UseShellExecute = false, RedirectStandardOutput = redirect, RedirectStandardError = redirect };
            foreach (string a in args) psi.ArgumentList.Add(a);
            using var process = Process.Start(psi) ?? throw new InvalidOperationException("cannot start " + file);
            if (!redirect)
            {
                process.WaitForExit();
                return (process.ExitCode, "", "");
            }
            var stderr = process.StandardError.ReadToEndAsync();
            string stdout = process.StandardOutput.ReadToEnd();
            process.WaitForExit();
            return (process.ExitCode, stdout, stderr.Result);
        }
    }
}
