using System;
using System.Collections.Generic;
using System.Linq;
using SailingPlus.ARWater.Tools.Preview;

namespace SailingPlus.ARWater.Tools.Bench
{
    // The phone the paper measured: its GPU's throughput and memory bandwidth, each with where the number comes from.
    public static class Adreno619
    {
        // Assumption: 650 MHz, the Adreno 619's clock in the Snapdragon 480 as public SoC tables list it (Qualcomm's
        // product brief gives no clock).
        public const double ClockHz = 650e6;
        // Mesa's freedreno_devices.py (a619: a6xx gen1, num_sp_cores = 1): one shader processor.
        public const int ShaderProcessors = 1;
        // Assumption: 128 FP32 ALU lanes per a6xx SP (public spec tables; not in Qualcomm's documents): one ir3
        // instruction slot of one fragment per lane and clock.
        public const int AluLanesPerSp = 128;
        // Qualcomm's Snapdragon Game Developer Guide, FAQ "What is a good TEX to ALU ratio?": "On A5X GPUs, one texture
        // per fragment at full rate is equivalent to 16 full precision ALUs". Assumed to hold for the A6X Adreno 619.
        public const double AluPerTexture = 16;
        // LPDDR4X, 2 x 16 bit at 2133 MHz (4266 MT/s): 17.1 GB/s peak, the Snapdragon 480's memory; sustained is less,
        // so copy times are lower bounds.
        public const double BandwidthBytesPerSecond = 17.0e9;
        // Assumption: from 8 waves per SP up, other waves fill ir3's nop slots (latency); below, the missing share shows.
        public const int WavesHidingNops = 8;

        public const string Sources =
            "GPU clock 650 MHz (assumption: public Snapdragon 480 tables, not a Qualcomm figure); 1 shader processor (Mesa's " +
            "freedreno_devices.py, a619); 128 FP32 ALU lanes per SP (assumption: public spec tables); 1 texture fetch = 16 " +
            "ALU slots (Qualcomm Snapdragon Game Developer Guide FAQ, stated for A5X, assumed for A6X); 17 GB/s LPDDR4X " +
            "(2 x 16 bit, 4266 MT/s: peak, so copies are lower bounds); nops hidden from 8 waves per SP up (assumption)";
    }

    // One pass of the estimate: shading (fragments x cycles) plus memory traffic.
    public sealed class PassEstimate
    {
        public string Pass;
        public long Fragments;
        public double CyclesPerFragment;
        public double Bytes;
        public double ShadingMs => Fragments * CyclesPerFragment / (Adreno619.ShaderProcessors * Adreno619.AluLanesPerSp * Adreno619.ClockHz) * 1000.0;
        public double MemoryMs => Bytes / Adreno619.BandwidthBytesPerSecond * 1000.0;
        public double Ms => ShadingMs + MemoryMs;
    }

    // A static estimate of what the package's passes cost an Adreno 619 per frame: for each pass, the fragments the
    // preview counted times the ir3 cycles per fragment, plus the bytes copies, blits and tile stores move over the
    // memory bandwidth. The same for every configuration (the camera background, the boats' own shading, the
    // final blit and CPU work) is left out: compare configurations, or their differences with the paper's deltas.
    public static class AdrenoEstimate
    {
        // Bytes per pixel on the phone: RGBA8 camera feed and colour (HDR off in the sample), RGBA8 reflection
        // (PlanarReflection's default; its HDR choice, B10G11R11, is 4 bytes too), 32-bit depth.
        public const int ColorBytes = 4, ReflectionBytes = 4, DepthBytes = 4;

        // Cycles per fragment: ALU issue slots (nops only where too few waves hide them) against texture fetches at
        // 16 ALU slots each; the two units overlap across waves, so the larger bounds the fragment.
        public static double CyclesPerFragment(AdrenoStats s)
        {
            if (s == null) return double.NaN;
            int instr = s["instr"] ?? 0;
            int nonNops = s["non_nops"] ?? instr;
            int nops = instr - nonNops;
            int waves = s["max_waves"] ?? 16;
            double alu = nonNops + nops * Math.Max(0.0, 1.0 - (double)waves / Adreno619.WavesHidingNops);
            double tex = (s["tex_total"] ?? 0) * Adreno619.AluPerTexture;
            return Math.Max(alu, tex);
        }

        // The passes of one configuration. `feedCopied`: the camera-feed copy ran; fragments of -1: not counted.
        public static List<PassEstimate> Of(int width, int height, float feedScale, bool feedCopied,
            AdrenoStats water, long waterFragments, AdrenoStats caustics, long causticsFragments,
            AdrenoStats backgroundPlane, long reflectionPixels, int reflectionWidth, int reflectionHeight,
            bool depthCopy, int opaqueDownsampling)
        {
            var passes = new List<PassEstimate>();
            long screen = (long)width * height;
            if (feedCopied)
            {
                var feed = ReflectionTextureSize.Compute(width, height, feedScale);
                // Reads the camera image (assumed screen-sized RGBA8; ARCore's YUV image is of that order) and writes the copy.
                passes.Add(new PassEstimate { Pass = "camera feed copy", Bytes = screen * ColorBytes + (long)feed.x * feed.y * ColorBytes });
            }
            if (reflectionWidth > 0)
                // The boats' fragments are costed as the background plane's (the preview draws them with its own shaders);
                // the cleared target needs no load, its colour is stored once.
                passes.Add(new PassEstimate
                {
                    Pass = "planar reflection", Fragments = Math.Max(0, reflectionPixels), CyclesPerFragment = Cycles(backgroundPlane),
                    Bytes = (long)reflectionWidth * reflectionHeight * ReflectionBytes,
                });
            if (causticsFragments > 0)
                passes.Add(new PassEstimate { Pass = "caustics", Fragments = causticsFragments, CyclesPerFragment = Cycles(caustics) });
            if (depthCopy)
                // The depth attachment stored, read and written as URP's depth texture.
                passes.Add(new PassEstimate { Pass = "depth texture copy", Bytes = 3.0 * screen * DepthBytes });
            if (opaqueDownsampling > 0)
                // The colour stored, read, written at 1 / downsampling of each axis (URP's Opaque Downsampling) and loaded
                // again for the water; 0: no copy.
                passes.Add(new PassEstimate
                {
                    Pass = "opaque texture copy",
                    Bytes = screen * ColorBytes * 3.0 + screen / (double)(opaqueDownsampling * opaqueDownsampling) * ColorBytes,
                });
            if (waterFragments > 0)
                passes.Add(new PassEstimate { Pass = "water", Fragments = waterFragments, CyclesPerFragment = Cycles(water) });
            return passes;
        }

        // WaterRipples' passes of one frame: each shades every cell of the grid and reads and writes its RGBA16F state
        // once (the neighbours' reads hit the texture cache).
        public const int RippleStateBytes = 8;

        public static IEnumerable<PassEstimate> Ripples(AdrenoStats step, AdrenoStats sources, long cells, int stepPasses, int sourcePasses)
        {
            if (stepPasses > 0)
                yield return new PassEstimate { Pass = $"ripple steps x{stepPasses}", Fragments = cells * stepPasses, CyclesPerFragment = Cycles(step), Bytes = 2.0 * cells * RippleStateBytes * stepPasses };
            if (sourcePasses > 0)
                yield return new PassEstimate { Pass = $"ripple sources x{sourcePasses}", Fragments = cells * sourcePasses, CyclesPerFragment = Cycles(sources), Bytes = 2.0 * cells * RippleStateBytes * sourcePasses };
        }

        static double Cycles(AdrenoStats s)
        {
            double c = CyclesPerFragment(s);
            return double.IsNaN(c) ? 0.0 : c;
        }

        public static double Total(IEnumerable<PassEstimate> passes) => passes.Sum(p => p.Ms);
    }
}
