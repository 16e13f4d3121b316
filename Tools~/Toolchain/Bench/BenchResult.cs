using System;
using System.Collections.Generic;
using System.Linq;

namespace SailingPlus.ARWater.Tools.Bench
{
    // Frame times of one configuration on lavapipe.
    public sealed class FrameTiming
    {
        public BenchConfiguration Configuration;
        public FrameStatistics Frame;                          // milliseconds per frame, the passes a phone runs
        public IReadOnlyList<(string Pass, double MedianMs)> Passes = Array.Empty<(string, double)>();
        public int ReflectionWidth, ReflectionHeight;          // the texture rendered; 0 when there is no reflection pass
        public int ReflectionFullWidth, ReflectionFullHeight;  // the full texture it is a part of (ReflectionViewport)
        public long ReflectionPixelsDrawn;                     // pixels of the reflection target written by the pass
        public string ReflectionNote;                          // why the reflection pass was skipped, if it was
        public long WaterFragments = -1, CausticsFragments = -1; // pixels each shades (FrameResult, Captures.Coverage)
        public CameraFeedReaders FeedReaders;                  // None: the camera-feed copy was skipped (nothing reads it)
        public float FeedScale = 0.5f;                         // ARCameraFeed's scale the preview used
        public bool OpaqueCopy = true;                         // URP's opaque texture copied
        public bool DepthCopy;                                 // URP's depth texture copied (leak test or depth tier)
        public long RippleCells;                               // the ripple grid's cells (0: no ripples)
        public int RippleStepPasses, RippleSourcePasses;       // the ripple shader's passes the estimated frame ran
        public List<PassEstimate> Estimate;                    // Adreno 619 estimate; null without ir3 statistics

        public double EstimateMs => Estimate == null ? double.NaN : AdrenoEstimate.Total(Estimate);

        // Median of the pass whose name starts with prefix (e.g. "water"), NaN when the frame has none.
        public double PassMedian(string prefix)
        {
            foreach (var (pass, ms) in Passes)
                if (pass.StartsWith(prefix, StringComparison.Ordinal)) return ms;
            return double.NaN;
        }
    }

    // The planar reflection at one pose: what the pass drew, and the water's part of the view it needs.
    public sealed class ReflectionAtPose
    {
        public string Pose;
        public int TextureWidth, TextureHeight;      // the full reflection texture; 0: the reflection was skipped (Note says why)
        public UnityEngine.Rect Viewport;            // what PlanarReflection rendered, in the view ([0,1], y up), from the water's remap
        public UnityEngine.Vector2Int PartSize;      // into a texture of this size (ReflectionViewport.Choose)
        public long PixelsDrawn;                     // coverage of the reflection pass
        public long PixelsDrawnOutsideBounds;        // of those, texels whose area, taken back through the remap, reaches outside the bounds
        public bool WaterInView;
        public UnityEngine.Rect WaterViewport;       // the water's screen bounds ([0,1], y up; ScreenBounds)
        public string Note;
        public long PartPixels => (long)PartSize.x * PartSize.y;
        // The bounds' texels at the full texture's density (not rounded).
        public double BoundsTexels => WaterInView ? WaterViewport.width * (double)TextureWidth * WaterViewport.height * TextureHeight : 0.0;
        // Texels rendered per texel of the full texture over the rendered viewport, per axis (1: the configured density).
        public double DensityX => Viewport.width > 0f ? PartSize.x / (Viewport.width * (double)TextureWidth) : double.NaN;
        public double DensityY => Viewport.height > 0f ? PartSize.y / (Viewport.height * (double)TextureHeight) : double.NaN;
    }

    // The machine the numbers come from.
    public sealed class MachineInfo
    {
        public string Cpu = "unknown";
        public int LogicalCores;
        public string Os = "unknown";
        public string Runtime = "unknown";
        public string VulkanDevice;                            // null: no Vulkan device
        public string VulkanDriverPackage;                     // e.g. "mesa-vulkan-drivers 22.3.6-1+deb12u2"
        public string AdrenoCompiler;                          // null: not available
    }

    // Everything one bench run measured; the console table and Documentation~/performance.md are written from it.
    // How two frames differ: the mean of each pixel's largest channel difference (in 1/255), the share of pixels
    // differing by more than 2/255 and the number by more than 16/255.
    public sealed class FrameDifference
    {
        public double Mean;
        public double ShareOverTwo;
        public long OverSixteen;

        public static FrameDifference Of(Images.Image a, Images.Image b)
        {
            if (a.Width != b.Width || a.Height != b.Height) throw new ArgumentException("frames of different sizes");
            double sum = 0;
            long overTwo = 0, overSixteen = 0, n = (long)a.Width * a.Height;
            for (int y = 0; y < a.Height; y++)
                for (int x = 0; x < a.Width; x++)
                {
                    double d = 0;
                    for (int c = 0; c < 3; c++) d = Math.Max(d, Math.Abs(a[x, y, c] - b[x, y, c]) * 255.0);
                    sum += d;
                    if (d > 2) overTwo++;
                    if (d > 16) overSixteen++;
                }
            return new FrameDifference { Mean = sum / n, ShareOverTwo = (double)overTwo / n, OverSixteen = overSixteen };
        }
    }

    public sealed class BenchResult
    {
        public string CommandLine = "Tools~/bench";
        public DateTime GeneratedUtc = DateTime.UtcNow;
        public double ElapsedSeconds;
        public MachineInfo Machine = new MachineInfo();
        public IReadOnlyList<BenchConfiguration> Configurations = BenchConfiguration.All;

        public IReadOnlyList<ShaderCost> Shaders = Array.Empty<ShaderCost>();
        public string AdrenoNote;                              // the skip message when there are no Adreno statistics

        public int Width, Height, Frames, WarmupFrames;
        public IReadOnlyList<FrameTiming> Timings = Array.Empty<FrameTiming>();
        public string TimingNote;                              // why frames were not timed, when they were not
        public string TimingMethod;                            // how the frame time is made up (which passes)
        // The preview's passes the frame time leaves out, with their medians over all configurations.
        public IReadOnlyList<(string Pass, double MedianMs)> LeftOutPasses = Array.Empty<(string, double)>();
        public IReadOnlyList<ReflectionAtPose> ReflectionByPose = Array.Empty<ReflectionAtPose>();
        // The all-effects frame with URP's opaque texture at full size against 2x Bilinear (null: not measured).
        public FrameDifference OpaqueFullAgainstDownsampled;

        public FrameTiming TimingOf(BenchConfiguration c) => Timings.FirstOrDefault(t => t.Configuration.Id == c.Id);
        public FrameTiming BaseTiming => TimingOf(BenchConfiguration.Base);

        // Median frame time over the base shader's, both from this run; NaN without timings.
        public double RatioToBase(BenchConfiguration c)
        {
            var t = TimingOf(c);
            var b = BaseTiming;
            return t == null || b == null ? double.NaN : FrameStatistics.Ratio(t.Frame.Median, b.Frame.Median);
        }

        public ShaderCost ShaderOf(BenchConfiguration c, string role)
            => Shaders.FirstOrDefault(s => s.Configuration.Id == c.Id && s.Role == role);
    }
}
