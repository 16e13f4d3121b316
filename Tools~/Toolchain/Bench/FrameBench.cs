using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using SailingPlus.ARWater.Tools.Preview;
using SailingPlus.ARWater.Tools.Vulkan;

namespace SailingPlus.ARWater.Tools.Bench
{
    // Frame times of each configuration: the headless preview's AR frame (Toolchain/Preview) on lavapipe.
    public static class FrameBench
    {
        // The passes of FrameResult.Timings that the phone runs each frame (URP and the package's components) ...
        public static readonly IReadOnlyList<string> PhonePassPrefixes = new[]
        {
            "camera feed copy", "planar reflection", "background + opaques + caustics", "depth texture copy", "opaque texture copy", "water", "final blit",
            "ripple simulation",
        };

        // ... and those it does not: the preview simulates the phone camera (ARCore delivers that image), renders
        // a capture layer for tests, and reads images back for its PNGs.
        public static readonly IReadOnlyList<string> NotPhonePassPrefixes = new[] { "camera image", "caustics layer", "coverage", "readback" };

        public const double FrameInterval = 1.0 / 30.0;   // the AR camera's rate: the flow advances as on the phone

        // true: timed; false: left out; null: a pass the bench does not know (left out, and reported).
        public static bool? IsPhoneWork(string pass)
        {
            if (PhonePassPrefixes.Any(p => pass.StartsWith(p, StringComparison.Ordinal))) return true;
            if (NotPhonePassPrefixes.Any(p => pass.StartsWith(p, StringComparison.Ordinal))) return false;
            return null;
        }

        // The preview's effects for a configuration (the preview turns them into the same material keywords).
        public static Effects EffectsOf(BenchConfiguration c) => new Effects
        {
            Water = true,
            Distortion = c.Distortion,
            Refraction = c.Refraction,
            Reflection = c.Reflection,
            Caustics = c.Caustics,
            CausticsTarget = c.CausticsOnPlane ? CausticsTarget.Plane : CausticsTarget.Water,
            VirtualObjects = true,
        };

        // The package's component and material defaults (not the figures' "paper" look), at the given pose.
        public static FrameSettings SettingsOf(BenchConfiguration c, int width, int height, double time, CameraPose pose = null) => new FrameSettings
        {
            Width = width,
            Height = height,
            Time = time,
            Pose = pose ?? CameraPath.Default,
            Effects = EffectsOf(c),
            // The simulated phone camera is not timed; rendering it at 1x instead of 2x only saves bench time.
            CameraSupersampling = 1,
            Capture = Captures.Frame,
            OpaqueDownsampling = c.OpaqueDownsampling,
            EnvironmentDepth = c.Depth ? EnvironmentDepthLevel.DepthTexture : EnvironmentDepthLevel.None,
            // The preview's ripples: the white boat sailing on the water through the bench's frames (at its place at 1 s:
            // its wake is added every frame, a Sources pass each) and a tap's ring.
            Ripples = c.Ripples ? Figures.RippleHistory(1.0) : null,
            // The plane in the paper's sun-map mode (CausticsKeywords).
            Caustics = c.CausticsOnPlane ? new Dictionary<string, float[]>(StringComparer.Ordinal) { ["_CausticsMode"] = new[] { 1f } }
                : new Dictionary<string, float[]>(StringComparer.Ordinal),
        };

        // Pixels of a reflection capture the pass wrote: the target is cleared to alpha 0, every shader drawn
        // into it writes alpha 1.
        public static long CoveredPixels(Images.Image reflection)
        {
            long n = 0;
            for (int y = 0; y < reflection.Height; y++)
                for (int x = 0; x < reflection.Width; x++)
                    if (reflection[x, y, 3] > 0.5f) n++;
            return n;
        }

        // The Adreno 619 estimate of a configuration's passes; null without the ir3 statistics of every shader it draws.
        public static List<PassEstimate> EstimateOf(BenchResult result, BenchConfiguration c, FrameTiming t, int width, int height)
        {
            AdrenoStats Stats(string role) => result.ShaderOf(c, role)?.Adreno?.Stats;
            var water = Stats(ShaderCosts.WaterRole);
            var caustics = Stats(ShaderCosts.CausticsRole);
            var plane = Stats(ShaderCosts.BackgroundPlaneRole);
            var step = Stats(ShaderCosts.RippleStepRole);
            var sources = Stats(ShaderCosts.RippleSourcesRole);
            if (water == null || (c.CausticsKeywords != null && caustics == null) || (c.ReflectionPass && plane == null)
                || (c.Ripples && (step == null || sources == null))) return null;
            var passes = AdrenoEstimate.Of(width, height, t.FeedScale, t.FeedReaders != CameraFeedReaders.None,
                water, t.WaterFragments, caustics, t.CausticsFragments, plane, t.ReflectionPixelsDrawn, t.ReflectionWidth, t.ReflectionHeight,
                t.DepthCopy, t.OpaqueCopy ? c.OpaqueDownsampling : 0);
            if (c.Ripples) passes.InsertRange(0, AdrenoEstimate.Ripples(step, sources, t.RippleCells, t.RippleStepPasses, t.RippleSourcePasses));
            return passes;
        }

        // The `reflection` configuration at every pose of the preview: the pixels its pass draws and the water's screen bounds.
        public static List<ReflectionAtPose> ReflectionByPose(PreviewRenderer renderer, BenchCommand.Options options, double time)
        {
            var list = new List<ReflectionAtPose>();
            foreach (var pose in CameraPath.All)
            {
                var s = SettingsOf(BenchConfiguration.Find("reflection"), options.Width, options.Height, time, pose);
                s.Capture = Captures.Reflection;
                var frame = renderer.Render(s);
                var at = new ReflectionAtPose { Pose = pose.Name, WaterInView = frame.WaterInView, Note = frame.ReflectionNote };
                if (frame.ReflectionRendered && frame.ReflectionTexture != null)
                {
                    at.TextureWidth = frame.ReflectionFullSize.x;
                    at.TextureHeight = frame.ReflectionFullSize.y;
                    at.Viewport = frame.ReflectionViewport;
                    at.PartSize = new UnityEngine.Vector2Int(frame.ReflectionTexture.Width, frame.ReflectionTexture.Height);
                    at.PixelsDrawn = CoveredPixels(frame.ReflectionTexture);
                    if (frame.WaterInView)
                    {
                        at.WaterViewport = frame.WaterViewport;
                        at.PixelsDrawnOutsideBounds = CoveredOutside(frame.ReflectionTexture, frame.ReflectionUVTransform, frame.WaterViewport, frame.ReflectionFullSize);
                    }
                }
                list.Add(at);
            }
            return list;
        }

        // The covered texels of a rendered reflection texture (rows top first) whose area, taken back to the view
        // through the water's remap (uv' = uv * xy + zw), reaches outside bounds ([0,1], y up) by more than a
        // thousandth of a texel of the full texture: what the pass drew that the water does not need.
        public static long CoveredOutside(Images.Image texture, UnityEngine.Vector4 transform, UnityEngine.Rect bounds, UnityEngine.Vector2Int fullSize)
        {
            double tx = 1e-3 / Math.Max(fullSize.x, 1), ty = 1e-3 / Math.Max(fullSize.y, 1);
            double Back(double textureUV, float scale, float offset) => (textureUV - offset) / scale;
            long n = 0;
            for (int y = 0; y < texture.Height; y++)
            {
                // Image row y is texture v from 1 - (y + 1) / h to 1 - y / h.
                double v0 = Back(1.0 - (y + 1.0) / texture.Height, transform.y, transform.w), v1 = Back(1.0 - (double)y / texture.Height, transform.y, transform.w);
                bool rowOutside = Math.Min(v0, v1) < bounds.yMin - ty || Math.Max(v0, v1) > bounds.yMax + ty;
                for (int x = 0; x < texture.Width; x++)
                {
                    if (!(texture[x, y, 3] > 0.5f)) continue;
                    double u0 = Back((double)x / texture.Width, transform.x, transform.z), u1 = Back((x + 1.0) / texture.Width, transform.x, transform.z);
                    if (rowOutside || Math.Min(u0, u1) < bounds.xMin - tx || Math.Max(u0, u1) > bounds.xMax + tx) n++;
                }
            }
            return n;
        }

        public static void Measure(BenchResult result, BenchCommand.Options options, TextWriter log)
        {
            PreviewRenderer renderer;
            try
            {
                renderer = new PreviewRenderer();
            }
            catch (VulkanUnavailableException e)
            {
                result.TimingNote = "no Vulkan device: " + e.Message;
                log.WriteLine("bench: " + result.TimingNote);
                return;
            }
            using (renderer)
            {
                result.Machine.VulkanDevice = $"lavapipe, device {renderer.Gpu.DeviceName}, Vulkan {renderer.Gpu.ApiVersion}";
                var pose = CameraPath.Named(options.Pose);
                string threads = Environment.GetEnvironmentVariable("LP_NUM_THREADS");
                result.TimingMethod = $"The frame is the headless preview's AR frame (`PreviewRenderer.Render`) from its `{pose.Name}` pose " +
                                      "with the package's component and material defaults, the flow advancing 1/30 s per frame; the " +
                                      "configurations take turns frame by frame, so a busier stretch of the shared machine falls on all alike. " +
                                      "Frame time = the sum of the preview's passes a phone runs (camera feed copy, planar reflection, " +
                                      "background + opaques + caustics, depth texture copy with refraction's leak test or the depth tier, opaque texture copy, water, " +
                                      "final blit), each submitted and waited for on its own, as wall-clock time; the simulated phone camera " +
                                      "image and depth image and the readbacks are left out. " +
                                      $"lavapipe rasterises with {(string.IsNullOrEmpty(threads) ? "its default thread count (one per core)" : "LP_NUM_THREADS=" + threads + " threads")}.";
                var configurations = result.Configurations;
                var frames = configurations.ToDictionary(c => c.Id, _ => new List<double>());
                var passes = configurations.ToDictionary(c => c.Id, _ => new Dictionary<string, List<double>>(StringComparer.Ordinal));
                var leftOut = new Dictionary<string, List<double>>(StringComparer.Ordinal);
                var unknown = new HashSet<string>(StringComparer.Ordinal);
                var clock = Stopwatch.StartNew();

                // Warm-up: pipelines are created on first use, inside the passes' timings.
                for (int i = 0; i < options.Warmup; i++)
                    foreach (var c in configurations)
                        renderer.Render(SettingsOf(c, options.Width, options.Height, i * FrameInterval, pose));
                log.WriteLine($"bench: warm-up done ({clock.Elapsed.TotalSeconds:F0} s); timing {options.Frames} frames x {configurations.Count} configurations at {options.Width}x{options.Height}");

                // Round robin, so that a slower stretch of a shared machine falls on every configuration alike.
                for (int i = 0; i < options.Frames; i++)
                {
                    foreach (var c in configurations)
                    {
                        var frame = renderer.Render(SettingsOf(c, options.Width, options.Height, (options.Warmup + i) * FrameInterval, pose));
                        double total = 0;
                        foreach (var p in frame.Timings)
                        {
                            bool? phone = IsPhoneWork(p.Pass);
                            if (phone == null && unknown.Add(p.Pass))
                                log.WriteLine($"bench: warning: the preview has a pass the bench does not know, left out of the frame time: '{p.Pass}'");
                            if (phone != true)
                            {
                                if (!leftOut.TryGetValue(p.Pass, out var skipped)) leftOut[p.Pass] = skipped = new List<double>();
                                skipped.Add(p.Milliseconds);
                                continue;
                            }
                            total += p.Milliseconds;
                            if (!passes[c.Id].TryGetValue(p.Pass, out var list)) passes[c.Id][p.Pass] = list = new List<double>();
                            list.Add(p.Milliseconds);
                        }
                        frames[c.Id].Add(total);
                    }
                    if ((i + 1) % 10 == 0) log.WriteLine($"bench: {i + 1}/{options.Frames} frames ({clock.Elapsed.TotalSeconds:F0} s)");
                }

                var timings = new List<FrameTiming>();
                foreach (var c in configurations)
                {
                    var t = new FrameTiming
                    {
                        Configuration = c,
                        Frame = FrameStatistics.Of(frames[c.Id]),
                        Passes = passes[c.Id].Select(kv => (kv.Key, FrameStatistics.MedianOf(kv.Value))).ToList(),
                    };
                    // One more frame, not timed: the fragments each surface shades and the reflection's pixels (the estimate).
                    var s = SettingsOf(c, options.Width, options.Height, options.Warmup * FrameInterval, pose);
                    s.Capture = Captures.Coverage | (c.ReflectionPass ? Captures.Reflection : 0);
                    var frame = renderer.Render(s);
                    t.WaterFragments = frame.WaterFragments;
                    t.CausticsFragments = frame.CausticsFragments;
                    t.FeedReaders = frame.FeedReaders;
                    t.FeedScale = frame.FeedScale;
                    t.OpaqueCopy = s.OpaqueTexture;
                    t.DepthCopy = frame.DepthTextureCopied;
                    t.RippleCells = frame.RippleCells;
                    t.RippleStepPasses = frame.RippleStepPasses;
                    t.RippleSourcePasses = frame.RippleSourcePasses;
                    if (c.ReflectionPass)
                    {
                        if (frame.ReflectionRendered && frame.ReflectionTexture != null)
                        {
                            t.ReflectionWidth = frame.ReflectionTexture.Width;
                            t.ReflectionHeight = frame.ReflectionTexture.Height;
                            t.ReflectionFullWidth = frame.ReflectionFullSize.x;
                            t.ReflectionFullHeight = frame.ReflectionFullSize.y;
                            t.ReflectionPixelsDrawn = CoveredPixels(frame.ReflectionTexture);
                        }
                        else
                        {
                            t.ReflectionNote = frame.ReflectionNote ?? "not rendered";
                        }
                    }
                    t.Estimate = EstimateOf(result, c, t, options.Width, options.Height);
                    timings.Add(t);
                }
                result.Timings = timings;
                result.ReflectionByPose = ReflectionByPose(renderer, options, options.Warmup * FrameInterval);
                if (configurations.Any(c => c.Id == "all") && configurations.Any(c => c.Id == BenchConfiguration.OpaqueFullId))
                {
                    double time = options.Warmup * FrameInterval;
                    var downsampled = renderer.Render(SettingsOf(BenchConfiguration.Find("all"), options.Width, options.Height, time, pose)).Frame;
                    var full = renderer.Render(SettingsOf(BenchConfiguration.Find(BenchConfiguration.OpaqueFullId), options.Width, options.Height, time, pose)).Frame;
                    result.OpaqueFullAgainstDownsampled = FrameDifference.Of(full, downsampled);
                }
                result.LeftOutPasses = leftOut.Select(kv => (kv.Key, FrameStatistics.MedianOf(kv.Value))).ToList();
            }
        }
    }
}
