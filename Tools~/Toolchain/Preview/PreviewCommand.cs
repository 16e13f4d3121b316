using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Vulkan;

namespace SailingPlus.ARWater.Tools.Preview
{
    // arwater-tools preview: the AR frame without a phone. Writes the stills of Figures, the simulated camera
    // and depth images, and an animated PNG of the moving water into one folder, with a line per frame.
    public static class PreviewCommand
    {
        public const string Help = "render the AR water headlessly (PNG stills after the paper's figures + an animated PNG); --help";

        const string Usage = @"usage: arwater-tools preview [options]
  --size small|phone|WxH   small = 270x600 (default), phone = 1080x2400 (OPPO A54 5G, portrait)
  --out DIR                output folder (default Tools~/.out/preview)
  --shots all|none|frame|NAME,...   stills to write (default all; 'frame' = one still from --pose/--effects)
  --frames N               frames of the animated PNG (default 24; 0 = none)
  --fps N                  animation frame rate (default 12)
  --time SECONDS           time of the stills and of the first animation frame (default 1.25)
  --pose default|close|far|down|walk   pose of --shots frame and of the animation ('walk' moves through all)
  --effects all|none|LIST  effects of --shots frame and of the animation, e.g. distortion,refraction,planar,caustics,objects
                           (causticsplane: the caustics on the paper's ground plane instead of in the water)
                           (planar or analytic picks the reflection; 'water' alone draws the base water)
  --set water._Name=v[,v..] | caustics._Name=v[,v..]   material overrides on top of the package's defaults (repeatable)
  --depth                  a phone with depth (ARWaterDepth's Depth Texture level): the background writes the simulated
                           depth image into the depth buffer, URP's depth texture is copied after the opaques, and the
                           water renders its depth tier (_DEPTH); without it, a phone without depth (the paper's)
  --play SECONDS           instead of the stills: play the sample scene (Samples~/ARWaterDemo) in the emulated engine for
                           SECONDS (2..600) of simulated time at 30 fps, with a scripted tap on the floor, a pinch and a pass
                           through the effects panel; writes play.png (every 3rd frame, 10 fps) and play.log (every message
                           and scripted event with its frame); exits 1 if anything but an info message was logged.
                           --size, --pose (not walk), --depth and --out apply
  --write-references       re-render the golden-image references (Toolchain.Tests/Preview/ReferenceImages) and exit";

        public static int Run(string[] args)
        {
            Options o;
            try
            {
                o = Options.Parse(args);
            }
            catch (ArgumentException e)
            {
                Console.Error.WriteLine("preview: " + e.Message);
                Console.Error.WriteLine(Usage);
                return 2;
            }
            if (o.Help)
            {
                Console.WriteLine(Usage);
                return 0;
            }
            string missing = Shaders.ShaderTools.Missing();
            if (missing != null)
            {
                Console.Error.WriteLine("preview: " + missing);
                return 1;
            }

            var total = Stopwatch.StartNew();
            PreviewRenderer renderer;
            try
            {
                renderer = new PreviewRenderer();
            }
            catch (VulkanUnavailableException e)
            {
                Console.Error.WriteLine("preview: " + e.Message);
                return 1;
            }
            using (renderer)
            {
                if (o.WriteReferences)
                {
                    GoldenScenes.WriteReferences(renderer, Console.Out);
                    return 0;
                }
                Directory.CreateDirectory(o.Out);
                if (o.Play != null) return Play(renderer, o, total);
                Console.WriteLine($"preview: {renderer.Gpu.DeviceName}, {o.Width}x{o.Height}, {o.DescribeOverrides()}{(o.Depth ? ", with the phone's depth (--depth)" : "")}, output {o.Out}");

                var template = new FrameSettings { Width = o.Width, Height = o.Height, Time = o.Time,
                    EnvironmentDepth = o.Depth ? EnvironmentDepthLevel.DepthTexture : EnvironmentDepthLevel.None };
                var shots = SelectShots(o, template);
                int frames = o.Frames;
                int count = shots.Count + frames + (o.WritesCameraImages ? 1 : 0);
                int index = 0;
                var written = new List<string>();

                foreach (var shot in shots)
                {
                    var result = renderer.Render(shot.Settings);
                    string file = Path.Combine(o.Out, shot.Name + ".png");
                    Png.Write(file, result.Frame, PngFormat.Rgb8);
                    written.Add(file);
                    Progress(++index, count, shot.Name + ".png", shot.Settings, result);
                }

                if (o.WritesCameraImages)
                {
                    var s = template.Clone();
                    s.Capture = Captures.CameraImage | Captures.Depth;
                    var result = renderer.Render(s);
                    Png.Write(Path.Combine(o.Out, "camera_image.png"), result.CameraImage, PngFormat.Rgb8);
                    Png.Write(Path.Combine(o.Out, "camera_depth_mm.png"), result.Depth, PngFormat.Rgb16);
                    written.Add(Path.Combine(o.Out, "camera_image.png"));
                    written.Add(Path.Combine(o.Out, "camera_depth_mm.png"));
                    Progress(++index, count, "camera_image.png + camera_depth_mm.png", s, result);
                }

                // The ripples' animation: the white boat crossing the water with its wake (Figures.Ripples), 2 s at 12 fps.
                if (shots.Any(s => s.Name == "ripples"))
                {
                    var ripples = shots.First(s => s.Name == "ripples");
                    var images = new List<Image>();
                    const int wakeFrames = 24;
                    for (int i = 0; i < wakeFrames; i++)
                    {
                        var s = ripples.Settings.Clone();
                        s.Time = Figures.RipplesTime - 2.0 + (i + 1) / 12.0;
                        var result = renderer.Render(s);
                        images.Add(result.Frame);
                        Progress(index, count, $"ripples_wake.png frame {i + 1}/{wakeFrames}", s, result);
                    }
                    string file = Path.Combine(o.Out, "ripples_wake.png");
                    Apng.Write(file, images, 1, 12, PngFormat.Rgb8);
                    written.Add(file);
                }

                if (frames > 0)
                {
                    var images = new List<Image>();
                    for (int i = 0; i < frames; i++)
                    {
                        var s = o.FrameTemplate(template);
                        s.Time = o.Time + (double)i / o.Fps;
                        if (o.Walk) s.Pose = CameraPath.Walk((float)i / frames);
                        var result = renderer.Render(s);
                        images.Add(result.Frame);
                        Progress(++index, count, $"water_animation.png frame {i + 1}/{frames}", s, result);
                    }
                    string file = Path.Combine(o.Out, "water_animation.png");
                    Apng.Write(file, images, 1, o.Fps, PngFormat.Rgb8);
                    written.Add(file);
                }

                Console.WriteLine($"preview: wrote {written.Count} files to {o.Out} in {total.Elapsed.TotalSeconds:0.0} s");
                foreach (string f in written) Console.WriteLine("  " + Path.GetFileName(f));
                return 0;
            }
        }

        // --play: the sample scene, one emulated session, its frames and its log.
        static int Play(PreviewRenderer renderer, Options o, Stopwatch total)
        {
            var options = new SamplePlay.Options { Width = o.Width, Height = o.Height, Seconds = o.Play.Value, Depth = o.Depth, Pose = CameraPath.Named(o.Pose) };
            Console.WriteLine($"preview: playing {SamplePlay.ScenePath} for {options.Seconds.ToString(CultureInfo.InvariantCulture)} s on {renderer.Gpu.DeviceName}, {o.Width}x{o.Height}{(o.Depth ? ", a phone with depth" : "")}, output {o.Out}");
            SamplePlay.Result result;
            try
            {
                result = SamplePlay.Run(renderer, options, line => Console.WriteLine("preview: " + line));
            }
            catch (ArgumentException e)
            {
                Console.Error.WriteLine("preview: " + e.Message);
                return 2;
            }
            string animation = Path.Combine(o.Out, "play.png"), log = Path.Combine(o.Out, "play.log");
            Apng.Write(animation, result.Frames, options.FrameEvery, 30, PngFormat.Rgb8);
            var lines = new List<string>
            {
                $"preview --play: {SamplePlay.ScenePath}, {result.SimulatedSeconds.ToString("0.000", CultureInfo.InvariantCulture)} simulated seconds, {o.Width}x{o.Height}, {result.Frames.Count} frames kept (1 in {options.FrameEvery})",
                $"water first drawn at frame {result.FirstFrameWithWater}",
                $"{result.Problems.Count} error(s), exception(s) or warning(s)",
            };
            lines.AddRange(result.Log);
            File.WriteAllLines(log, lines);
            Console.WriteLine($"preview: wrote play.png ({result.Frames.Count} frames) and play.log to {o.Out} in {total.Elapsed.TotalSeconds:0.0} s");
            if (result.Problems.Count == 0) return 0;
            Console.Error.WriteLine($"preview: the sample logged {result.Problems.Count} error(s) or warning(s):");
            foreach (string p in result.Problems) Console.Error.WriteLine("  " + p);
            return 1;
        }

        static List<Shot> SelectShots(Options o, FrameSettings template)
        {
            if (o.Shots == "none") return new List<Shot>();
            if (o.Shots == "frame")
            {
                var s = o.FrameTemplate(template);
                return new List<Shot> { new Shot { Name = "frame", Title = "one frame", Settings = s } };
            }
            var all = Figures.Stills(template).ToList();
            foreach (var shot in all) o.ApplyOverrides(shot.Settings);
            if (o.Shots == "all") return all;
            var names = o.Shots.Split(',').Select(n => n.Trim()).ToList();
            var unknown = names.Where(n => all.All(s => s.Name != n)).ToList();
            if (unknown.Count > 0) throw new ArgumentException($"unknown shot(s) {string.Join(", ", unknown)} (shots: {string.Join(", ", all.Select(s => s.Name))})");
            return all.Where(s => names.Contains(s.Name)).ToList();
        }

        static void Progress(int index, int count, string what, FrameSettings s, FrameResult r)
        {
            string note = r.ReflectionNote != null ? " (" + r.ReflectionNote + ")" : "";
            Console.WriteLine($"preview: [{index,2}/{count}] {what}: {s.Pose.Name} pose, t = {s.Time.ToString("0.00", CultureInfo.InvariantCulture)} s, {r.TotalMilliseconds:0} ms{note}");
        }

        // --size of the preview and of the bench: small = 270x600, phone = 1080x2400 (OPPO A54 5G, portrait), or WxH.
        public static (int Width, int Height) ParseSize(string v)
        {
            if (v == "small") return (270, 600);
            if (v == "phone") return (1080, 2400);
            var parts = v.Split('x');
            if (parts.Length == 2 && int.TryParse(parts[0], NumberStyles.None, CultureInfo.InvariantCulture, out int w)
                && int.TryParse(parts[1], NumberStyles.None, CultureInfo.InvariantCulture, out int h) && w >= 8 && h >= 8 && w <= 4096 && h <= 4096)
                return (w, h);
            throw new ArgumentException($"--size takes small, phone or WxH (8..4096), not '{v}'");
        }

        sealed class Options
        {
            public int Width = 270, Height = 600;
            public string Out = Path.Combine(RepoPaths.Out, "preview");
            public string Shots = "all";
            public int Frames = 24, Fps = 12;
            public double Time = GoldenScenes.Time;
            public string Pose = "default";
            public bool Walk;
            public Effects Effects = new Effects();
            public bool WriteReferences, Help, Depth;
            public double? Play;
            readonly List<(string material, string name, float[] values)> _sets = new List<(string, string, float[])>();

            public bool WritesCameraImages => Shots == "all";

            public FrameSettings FrameTemplate(FrameSettings template)
            {
                var s = template.Clone();
                s.Pose = Walk ? CameraPath.Walk(0f) : CameraPath.Named(Pose);
                s.Effects = Effects.Clone();
                ApplyOverrides(s);
                return s;
            }

            public void ApplyOverrides(FrameSettings s)
            {
                foreach (var (material, name, values) in _sets)
                    (material == "water" ? s.Water : s.Caustics)[name] = values;
            }

            public string DescribeOverrides() => _sets.Count == 0
                ? "the package's defaults"
                : "the package's defaults with " + string.Join("; ", _sets.Select(x => $"{x.material}.{x.name} = {string.Join(", ", x.values.Select(v => v.ToString(CultureInfo.InvariantCulture)))}"));

            public static Options Parse(string[] args)
            {
                var o = new Options();
                for (int i = 0; i < args.Length; i++)
                {
                    string a = args[i];
                    string Value() => i + 1 < args.Length ? args[++i] : throw new ArgumentException(a + " needs a value");
                    switch (a)
                    {
                        case "--help": case "-h": o.Help = true; break;
                        case "--size": (o.Width, o.Height) = ParseSize(Value()); break;
                        case "--out": o.Out = Path.GetFullPath(Value()); break;
                        case "--shots": o.Shots = Value(); break;
                        case "--frames": o.Frames = ParseInt(a, Value(), 0, 1000); break;
                        case "--fps": o.Fps = ParseInt(a, Value(), 1, 120); break;
                        case "--time": o.Time = ParseDouble(a, Value()); break;
                        case "--pose":
                            o.Pose = Value();
                            o.Walk = o.Pose == "walk";
                            if (!o.Walk) CameraPath.Named(o.Pose);
                            break;
                        case "--effects": o.Effects = ParseEffects(Value()); break;
                        case "--set": o._sets.Add(ParseSet(Value())); break;
                        case "--write-references": o.WriteReferences = true; break;
                        case "--depth": o.Depth = true; break;
                        case "--play":
                            o.Play = ParseDouble(a, Value());
                            if (o.Play < SamplePlay.MinimumSeconds || o.Play > 600.0) throw new ArgumentException($"--play takes {SamplePlay.MinimumSeconds:0} to 600 seconds, not {o.Play.Value.ToString(CultureInfo.InvariantCulture)}");
                            break;
                        default: throw new ArgumentException("unknown option " + a);
                    }
                }
                if (o.Play != null && o.Walk) throw new ArgumentException("--play films from one pose; --pose walk is for the animation");
                return o;
            }

            static int ParseInt(string option, string v, int min, int max)
            {
                if (int.TryParse(v, NumberStyles.Integer, CultureInfo.InvariantCulture, out int n) && n >= min && n <= max) return n;
                throw new ArgumentException($"{option} takes a whole number from {min} to {max}, not '{v}'");
            }

            static double ParseDouble(string option, string v)
            {
                if (double.TryParse(v, NumberStyles.Float, CultureInfo.InvariantCulture, out double d) && !double.IsNaN(d) && !double.IsInfinity(d)) return d;
                throw new ArgumentException($"{option} takes a number of seconds, not '{v}'");
            }

            static Effects ParseEffects(string v)
            {
                if (v == "all") return new Effects();
                var e = new Effects { Distortion = false, Refraction = false, Reflection = ReflectionMode.Off, Caustics = false, VirtualObjects = false };
                if (v == "none") return e;
                foreach (string item in v.Split(',').Select(s => s.Trim()))
                {
                    switch (item)
                    {
                        case "distortion": e.Distortion = true; break;
                        case "refraction": e.Refraction = true; break;
                        case "reflection": case "planar": e.Reflection = ReflectionMode.Planar; break;
                        case "analytic": e.Reflection = ReflectionMode.Analytic; break;
                        case "caustics": e.Caustics = true; break;
                        case "causticsplane": e.Caustics = true; e.CausticsTarget = CausticsTarget.Plane; break;
                        case "objects": e.VirtualObjects = true; break;
                        case "water": break;
                        case "nowater": e.Water = false; break;
                        default: throw new ArgumentException($"unknown effect '{item}' (distortion, refraction, planar, analytic, caustics, causticsplane, objects, water, nowater)");
                    }
                }
                return e;
            }

            static (string, string, float[]) ParseSet(string v)
            {
                int dot = v.IndexOf('.'), eq = v.IndexOf('=');
                if (dot < 0 || eq < dot) throw new ArgumentException($"--set takes water._Name=v or caustics._Name=v, not '{v}'");
                string material = v.Substring(0, dot).ToLowerInvariant();
                if (material != "water" && material != "caustics") throw new ArgumentException($"--set: '{material}' is not water or caustics");
                var values = v.Substring(eq + 1).Split(',').Select(s => float.TryParse(s, NumberStyles.Float, CultureInfo.InvariantCulture, out float f)
                    ? f : throw new ArgumentException($"--set: '{s}' is not a number")).ToArray();
                return (material, v.Substring(dot + 1, eq - dot - 1), values);
            }
        }
    }
}
