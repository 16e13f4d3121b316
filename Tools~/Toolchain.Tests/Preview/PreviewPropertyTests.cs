using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Preview;
using UnityEngine;
using static SailingPlus.ARWater.Tools.Tests.Preview.PreviewTestRenderer;

namespace SailingPlus.ARWater.Tools.Tests.Preview
{
    using Material = SailingPlus.ARWater.Tools.Preview.Material;

    // Properties of the rendered AR frame that hold whatever the exact pixels: each check returns what is wrong,
    // the real render must give nothing, and a planted mistake (a wrong setting or PlantedFault) must be caught.
    public class PreviewPropertyTests
    {
        const float Byte = 1f / 255f;

        // ---- reflection ----

        static FrameSettings FlatMirror(string onlyGroup)
        {
            var s = Small();
            s.Effects = new Effects { Distortion = false, Refraction = false, Reflection = ReflectionMode.Planar, Caustics = false, VirtualObjects = onlyGroup != null };
            if (onlyGroup != null) s.Effects.OnlyGroups = new[] { onlyGroup };
            // No tint and a strong mirror: these tests check where the reflection lies, not how strong it looks.
            s.Water["_WaterColor"] = new[] { 0.1f, 0.3f, 0.35f, 0f };
            s.Water["_ReflectionStrength"] = new[] { 20f };
            s.Capture = Captures.Reflection;
            return s;
        }

        // Pixels that change when the one boat is added: (x, y) in the image's pixels.
        static List<(int x, int y)> Changed(Image with, Image without, float threshold)
        {
            var list = new List<(int, int)>();
            for (int y = 0; y < with.Height; y++)
                for (int x = 0; x < with.Width; x++)
                    if (PixelDifference(with, without, y * with.Width + x) > threshold) list.Add((x, y));
            return list;
        }

        // Average run width of the changed pixels over the top and the bottom quarter of their rows.
        static (float top, float bottom) QuarterWidths(List<(int x, int y)> pixels)
        {
            int y0 = pixels.Min(p => p.y), y1 = pixels.Max(p => p.y);
            float span = Math.Max(1, y1 - y0);
            float Width(Func<int, bool> rows)
            {
                var groups = pixels.Where(p => rows(p.y)).GroupBy(p => p.y).ToList();
                return groups.Count == 0 ? 0f : (float)groups.Average(g => g.Max(p => p.x) - g.Min(p => p.x) + 1);
            }
            return (Width(y => y <= y0 + span * 0.25f), Width(y => y >= y1 - span * 0.25f));
        }

        static List<string> MirroredBoatProblems(FrameSettings with, FrameSettings without)
        {
            var problems = new List<string>();
            var a = Render(with);
            var b = Render(without);
            var boat = Shared.Scene.Boats.Single(x => x.Group == with.Effects.OnlyGroups[0]);
            var camera = a.Camera;
            float scale = (float)a.Reflection.Width / a.Frame.Width;

            // The waterline: the highest point of the hull's waterline on screen (bow or stern).
            var dir = Quaternion.Euler(0f, boat.Heading, 0f) * Vector3.forward * (0.5f * boat.Length);
            float waterline = Math.Min(camera.WorldToImagePixel(boat.Position + dir).Value.y, camera.WorldToImagePixel(boat.Position - dir).Value.y);
            float mastTop = camera.WorldToImagePixel(boat.WorldMastTop).Value.y;
            var mirroredTop = boat.WorldMastTop;
            mirroredTop.y = -mirroredTop.y;
            float mirroredMastTop = camera.WorldToImagePixel(mirroredTop).Value.y;

            // In _ReflectionTex (screen-aligned, half size): the mirrored boat only, below the waterline, upside down.
            var reflected = Changed(a.Reflection, b.Reflection, 0.1f);
            if (reflected.Count < 20) problems.Add($"the boat barely shows in the reflection texture ({reflected.Count} texels)");
            else
            {
                float top = reflected.Min(p => p.y) / scale, bottom = reflected.Max(p => p.y) / scale;
                if (top < waterline - 3f) problems.Add($"the reflection reaches row {top:0} above the waterline at row {waterline:0}");
                if (Math.Abs(bottom - mirroredMastTop) > 6f) problems.Add($"the reflection ends at row {bottom:0}, the mirrored mast top projects to row {mirroredMastTop:0}");
                var (topWidth, bottomWidth) = QuarterWidths(reflected);
                if (!(topWidth > bottomWidth)) problems.Add($"the reflection is not upside down: {topWidth:0.#} texels wide at its top, {bottomWidth:0.#} at its bottom");
            }

            // In the frame: the boat itself points up (sail apex on top), and the water below it shows the reflection.
            var changed = Changed(a.Frame, b.Frame, 0.08f);
            var above = changed.Where(p => p.y < waterline).ToList();
            var below = changed.Where(p => p.y > waterline + 0.35f * (mirroredMastTop - waterline) && p.y <= mirroredMastTop + 2).ToList();
            if (above.Count < 20) problems.Add($"the boat barely shows in the frame ({above.Count} pixels above its waterline)");
            else
            {
                var (topWidth, bottomWidth) = QuarterWidths(above);
                if (!(topWidth < bottomWidth)) problems.Add($"the boat itself should narrow towards its mast top: {topWidth:0.#} px at the top, {bottomWidth:0.#} at the bottom");
                if (Math.Abs(above.Min(p => p.y) - mastTop) > 4f) problems.Add($"the boat's top is at row {above.Min(p => p.y)}, its mast top projects to row {mastTop:0}");
            }
            if (below.Count < 10) problems.Add($"no reflection on the water under the boat ({below.Count} changed pixels between the waterline and the mirrored mast top)");
            return problems;
        }

        [Test]
        public void TheReflectionOfABoatIsMirroredBelowIt()
        {
            var problems = MirroredBoatProblems(FlatMirror("boat 2"), FlatMirror(null));
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void AReflectionCameraThatDoesNotMirrorIsCaught()
        {
            var with = FlatMirror("boat 2");
            with.Fault = PlantedFault.ReflectionNotMirrored;
            var without = FlatMirror(null);
            without.Fault = PlantedFault.ReflectionNotMirrored;
            Assert.That(MirroredBoatProblems(with, without), Is.Not.Empty);
        }

        // ---- refraction ----

        static FrameSettings RefractionOnly(bool refraction)
        {
            var s = Small();
            s.Effects = new Effects { Distortion = true, Refraction = refraction, Reflection = ReflectionMode.Off, Caustics = false, VirtualObjects = false };
            return s;
        }

        static List<string> RefractionMaskProblems(FrameSettings on, FrameSettings off)
        {
            var problems = new List<string>();
            var mask = WaterMask(off);
            var a = Render(on).Frame;
            var b = Render(off).Frame;
            int outside = 0, inside = 0;
            for (int i = 0; i < mask.Length; i++)
            {
                float d = PixelDifference(a, b, i);
                if (!mask[i] && d > 1.5f * Byte) outside++;
                if (mask[i] && d > 2f * Byte) inside++;
            }
            int water = Count(mask);
            if (water < mask.Length / 10) problems.Add($"the water covers only {water} pixels");
            if (outside > 0) problems.Add($"{outside} pixels outside the water's screen mask changed with refraction");
            if (inside < water / 4) problems.Add($"refraction changed only {inside} of the {water} water pixels");
            return problems;
        }

        [Test]
        public void RefractionChangesOnlyPixelsUnderTheWater()
        {
            var problems = RefractionMaskProblems(RefractionOnly(true), RefractionOnly(false));
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void RefractionOutsideTheWaterIsCaught()
        {
            var on = RefractionOnly(true);
            on.Fault = PlantedFault.WaterOversized;
            Assert.That(RefractionMaskProblems(on, RefractionOnly(false)), Is.Not.Empty);
        }

        static float[] DefaultTint => new Material(ShaderPass.Load("Water", "ARWaterForward")).Get("_WaterColor");

        static float WorstDifferenceUnderWater(float strength, float tintAlpha)
        {
            var s = RefractionOnly(true);
            s.OpaqueDownsampling = 1;       // URP's "None": the opaque texture has the camera's resolution
            s.Water["_RefractionStrength"] = new[] { strength };
            // No glint either: the main light's sparkles are light on top of the water, not what it lets through.
            s.Water["_SpecularStrength"] = new[] { 0f };
            var tint = DefaultTint;
            s.Water["_WaterColor"] = new[] { tint[0], tint[1], tint[2], tintAlpha };
            var with = Render(s).Frame;
            var mask = WaterMask(s);
            s.Effects.Water = false;
            var without = Render(s).Frame;
            float worst = 0f;
            for (int i = 0; i < mask.Length; i++) worst = Math.Max(worst, PixelDifference(with, without, i));
            return worst;
        }

        [Test]
        public void NoRefractionStrengthAndNoTintShowTheBackgroundUnchanged()
        {
            Assert.That(WorstDifferenceUnderWater(0f, 0f), Is.LessThanOrEqualTo(1.5f * Byte));
            // The same check sees the default strength and the default tint.
            var probe = new Material(ShaderPass.Load("Water", "ARWaterForward"));
            Assert.That(WorstDifferenceUnderWater(probe.GetFloat("_RefractionStrength"), 0f), Is.GreaterThan(0.05f));
            Assert.That(WorstDifferenceUnderWater(0f, DefaultTint[3]), Is.GreaterThan(0.05f));
        }

        // ---- flow over time ----

        // The water alone over the room; no sensor noise, so only the water moves between frames.
        static FrameSettings Water(double time)
        {
            var s = Small(time: time);
            s.Effects = new Effects { Caustics = false, VirtualObjects = false };
            s.SensorNoise = 0f;
            return s;
        }

        static bool[] s_Mask;
        static bool[] Mask => s_Mask ??= WaterMask(Water(0.0));

        static (double mean, double stddev) Statistics(Image frame)
        {
            var values = new List<double>();
            for (int i = 0; i < Mask.Length; i++)
            {
                if (!Mask[i]) continue;
                values.Add((frame.Pixels[i * 4] + frame.Pixels[i * 4 + 1] + frame.Pixels[i * 4 + 2]) / 3.0);
            }
            double mean = values.Average();
            return (mean, Math.Sqrt(values.Average(v => (v - mean) * (v - mean))));
        }

        static double MeanDifference(Image a, Image b)
        {
            double sum = 0;
            int n = 0;
            for (int i = 0; i < Mask.Length; i++)
            {
                if (!Mask[i]) continue;
                sum += PixelDifference(a, b, i);
                n++;
            }
            return sum / n;
        }

        // The share of water pixels that change between two frames 1/30 s apart.
        static double ChangedShare(FrameSettings s0, FrameSettings s1)
        {
            var a = Render(s0).Frame;
            var b = Render(s1).Frame;
            int changed = 0, water = 0;
            for (int i = 0; i < Mask.Length; i++)
            {
                if (!Mask[i]) continue;
                water++;
                if (PixelDifference(a, b, i) > 1.5f * Byte) changed++;
            }
            return (double)changed / water;
        }

        [Test]
        public void TheFlowAnimates()
        {
            // The flow is slow (0.375 cycles per second): a frame at 30 fps moves a few per cent of the pixels by
            // more than one 8-bit step, half a second most of them.
            Assert.That(ChangedShare(Water(2.0), Water(2.0 + 1.0 / 30.0)), Is.GreaterThan(0.005), "consecutive frames (1/30 s apart) must differ under the water");
            Assert.That(ChangedShare(Water(2.0), Water(2.5)), Is.GreaterThan(0.3), "frames half a second apart must differ under the water");
            // The same measure on still water (no distortion, nothing moves) finds nothing.
            var still0 = Water(2.0);
            var still1 = Water(2.5);
            still0.Effects.Distortion = still1.Effects.Distortion = false;
            Assert.That(ChangedShare(still0, still1), Is.LessThan(0.001));
        }

        // Over `periods` flow periods, `perPeriod` samples each: the water's mean brightness, and how far the
        // moving water is from flat water (ripple strength: mean difference to the same frame without
        // distortion), which a flow fading in and out with its phase would make pulse.
        static List<string> PulseProblems(Action<FrameSettings, double> plant, int periods, int perPeriod)
        {
            var problems = new List<string>();
            var probe = new Material(ShaderPass.Load("Water", "ARWaterForward"));
            double period = 1.0 / probe.GetFloat("_FlowSpeed");
            var flat = Water(0.0);
            flat.Effects.Distortion = false;
            var flatFrame = Render(flat).Frame;
            var samples = new List<(double t, double mean, double ripple)>();
            for (int i = 0; i < periods * perPeriod; i++)
            {
                double t = 0.05 + period * i / perPeriod;
                var s = Water(t);
                plant?.Invoke(s, t);
                var frame = Render(s).Frame;
                samples.Add((t, Statistics(frame).mean, MeanDifference(frame, flatFrame)));
            }
            double meanOfMeans = samples.Average(x => x.mean), meanRipple = samples.Average(x => x.ripple);
            double meanSwing = samples.Max(x => Math.Abs(x.mean - meanOfMeans));
            double rippleSwing = samples.Max(x => Math.Abs(x.ripple - meanRipple)) / meanRipple;
            if (meanSwing > 0.01) problems.Add($"the water's mean brightness swings by {meanSwing:0.####} over time (mean {meanOfMeans:0.###})");
            if (rippleSwing > 0.15) problems.Add($"the ripples' strength swings by {rippleSwing * 100:0.#} % over time");
            return problems;
        }

        [Test]
        public void TheFlowHasNoPulseAtItsPhasePeriod()
        {
            var problems = PulseProblems(null, 3, 12);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void APulsingFlowIsCaught()
        {
            // A flow whose strength fades with the phase (one phase only, no cross-fade): what the check must see.
            var probe = new Material(ShaderPass.Load("Water", "ARWaterForward"));
            float speed = probe.GetFloat("_FlowSpeed");
            var problems = PulseProblems((s, t) =>
            {
                double phase = t * speed - Math.Floor(t * speed);
                s.Water["_NormalStrength"] = new[] { (float)(1.0 - Math.Abs(1.0 - 2.0 * phase)) };
            }, 2, 8);
            Assert.That(problems, Is.Not.Empty);
        }

        // The change across each phase wrap, against the change over the same step half a period later.
        static List<string> SeamProblems(PlantedFault fault)
        {
            var problems = new List<string>();
            var probe = new Material(ShaderPass.Load("Water", "ARWaterForward"));
            double period = 1.0 / probe.GetFloat("_FlowSpeed");
            const double step = 0.02;
            for (int k = 1; k <= 3; k++)
            {
                Image At(double t)
                {
                    var s = Water(t);
                    s.Fault = fault;
                    return Render(s).Frame;
                }
                double wrap = k * period;
                double acrossWrap = MeanDifference(At(wrap - step), At(wrap + step));
                double midPeriod = MeanDifference(At(wrap - 0.5 * period - step), At(wrap - 0.5 * period + step));
                if (acrossWrap > 2.0 * midPeriod + 0.002)
                    problems.Add($"at the phase wrap t = {wrap} s the water jumps: {acrossWrap:0.####} against {midPeriod:0.####} half a period earlier");
            }
            return problems;
        }

        [Test]
        public void TheFlowIsSeamlessAcrossPhaseWraps()
        {
            var problems = SeamProblems(PlantedFault.None);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void AFrozenJumpIsCaughtAtThePhaseWrap()
        {
            Assert.That(SeamProblems(PlantedFault.FrozenJump), Is.Not.Empty);
        }

        static List<string> SameWaterProblems(double t0, double t1, PlantedFault fault, float[] jump)
        {
            var problems = new List<string>();
            var s0 = Water(t0);
            var s1 = Water(t1);
            s0.Fault = s1.Fault = fault;
            if (jump != null)
            {
                s0.Water["_JumpU"] = s1.Water["_JumpU"] = new[] { jump[0] };
                s0.Water["_JumpV"] = s1.Water["_JumpV"] = new[] { jump[1] };
            }
            var a = Render(s0).Frame;
            var b = Render(s1).Frame;
            var (m0, d0) = Statistics(a);
            var (m1, d1) = Statistics(b);
            if (Math.Abs(m0 - m1) > 0.003) problems.Add($"mean brightness {m0:0.####} at t = {t0} s, {m1:0.####} at t = {t1} s");
            if (Math.Abs(d0 - d1) > 0.003) problems.Add($"contrast {d0:0.####} at t = {t0} s, {d1:0.####} at t = {t1} s");
            double diff = MeanDifference(a, b);
            if (diff > 0.002) problems.Add($"the water differs by {diff:0.####} on average between t = {t0} s and t = {t1} s");
            return problems;
        }

        [Test]
        public void TheWaterAfterOneDayLooksAsAtTheStart()
        {
            var problems = SameWaterProblems(0.37, 86400.37, PlantedFault.None, null);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void ASinglePrecisionClockIsCaught()
        {
            // Float time has a 1 s step at 10^7 s (115 days), so its phase is lost; WaterClock's double is not.
            // A jump that binary floats hold exactly keeps the real clock's frame identical there too (the
            // default 0.24 as a float is 0.2399999946, which shifts the pattern by a harmless 1 % of a tile).
            var exactJump = new[] { 0.25f, 0.125f };
            var real = SameWaterProblems(0.37, 1e7 + 0.37, PlantedFault.None, exactJump);
            Assert.That(real, Is.Empty, string.Join("\n", real));
            Assert.That(SameWaterProblems(0.37, 1e7 + 0.37, PlantedFault.SinglePrecisionClock, exactJump), Is.Not.Empty);
        }

        // ---- the main light's glint ----

        // Distortion alone (no refraction, reflection or caustics) over the room, no sensor noise: the glint is the
        // only thing that reads the water's normal, so it is all that differs from the flat base shader.
        static FrameSettings GlintOnly(double time, float? strength = null, float? shininess = null)
        {
            // The preview's own size: at 144x320 a sparkle is about a pixel.
            var s = Small(270, 600, time);
            s.Effects = new Effects { Refraction = false, Reflection = ReflectionMode.Off, Caustics = false, VirtualObjects = false };
            s.SensorNoise = 0f;
            if (strength is float k) s.Water["_SpecularStrength"] = new[] { k };
            if (shininess is float n) s.Water["_Shininess"] = new[] { n };
            return s;
        }

        static bool[] s_GlintMask;
        static bool[] GlintMask => s_GlintMask ??= WaterMask(GlintOnly(0.0));

        // Water pixels the glint brightens by more than 0.15 in every channel (white light added), and those of them it
        // clips: every channel at 254/255 or more, a flat white blot whose shape is lost.
        static HashSet<int> Highlights(Image frame, Image without, out int clipped)
        {
            var set = new HashSet<int>();
            clipped = 0;
            for (int i = 0; i < GlintMask.Length; i++)
            {
                if (!GlintMask[i]) continue;
                bool lit = true, white = true;
                for (int c = 0; c < 3; c++)
                {
                    lit &= frame.Pixels[i * 4 + c] - without.Pixels[i * 4 + c] > 0.15f;
                    white &= frame.Pixels[i * 4 + c] >= 254f / 255f;
                }
                if (!lit) continue;
                set.Add(i);
                if (white) clipped++;
            }
            return set;
        }

        // Sparkles: a few water pixels (0.02 % to 10 %) turn into highlights, at most one in 50 of them clipped to white,
        // and a quarter second later most of them are elsewhere (the flow moves them); not none, not a white sheet, not
        // clipped blots, not a fixed pattern. (The calm defaults light about 0.02 % to 0.05 % with none clipped; the
        // rippled ones before it about 1.1 %, 5 % of them clipped.)
        static List<string> GlintProblems(Func<double, FrameSettings> settings)
        {
            var problems = new List<string>();
            int water = Count(GlintMask);
            var without = Render(GlintOnly(2.0, strength: 0f)).Frame;
            var a = Highlights(Render(settings(2.0)).Frame, without, out int clippedA);
            var b = Highlights(Render(settings(2.25)).Frame, without, out int clippedB);
            foreach (var (t, h, clipped) in new[] { (2.0, a, clippedA), (2.25, b, clippedB) })
            {
                if (h.Count < water / 5000) problems.Add($"at t = {t} s only {h.Count} of {water} water pixels are highlights: no glint");
                if (h.Count > water / 10) problems.Add($"at t = {t} s {h.Count} of {water} water pixels are highlights: a sheet, not sparkles");
                if (clipped > h.Count / 50) problems.Add($"at t = {t} s {clipped} of {h.Count} highlights clip to white");
            }
            int kept = a.Count(b.Contains);
            if (a.Count > 0 && kept > a.Count / 2) problems.Add($"{kept} of {a.Count} highlights are still there a quarter second later: the glints do not move");
            return problems;
        }

        [Test]
        public void TheDefaultGlintIsAFewSparklesMovingWithTheFlow()
        {
            var problems = GlintProblems(t => GlintOnly(t));
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void TheOldGlintClipsToWhiteAndIsCaught()
        {
            // Planted: the defaults before issue 12, real water's 0.02 on the full-strength normals (a peak of 1.3 times
            // the light): sparkles that clip.
            var problems = GlintProblems(t =>
            {
                var s = GlintOnly(t, strength: 0.02f);
                s.Water["_NormalStrength"] = new[] { 1f };
                return s;
            });
            Assert.That(problems, Has.Some.Contains("clip to white"), string.Join("\n", problems));
        }

        [Test]
        public void AGlintWithoutASharpLobeIsASheetAndIsCaught()
        {
            // Shininess 1 and full strength: the whole water facing the light turns white.
            Assert.That(GlintProblems(t => GlintOnly(t, strength: 1f, shininess: 1f)), Has.Some.Contains("a sheet"));
        }

        [Test]
        public void NoSpecularStrengthGivesTheWaterWithoutAGlint()
        {
            // Strength 0: distortion alone draws exactly the flat base shader again (what it drew before the glint).
            var off = GlintOnly(2.0, strength: 0f);
            var flat = GlintOnly(2.0, strength: 0f);
            flat.Effects.Distortion = false;
            Image a = Render(off).Frame, b = Render(flat).Frame;
            float worst = 0f;
            for (int i = 0; i < a.Width * a.Height; i++) worst = Math.Max(worst, PixelDifference(a, b, i));
            Assert.That(worst, Is.LessThanOrEqualTo(1.5f * Byte));
            // The same comparison sees the default glint.
            Image glint = Render(GlintOnly(2.0)).Frame;
            worst = 0f;
            for (int i = 0; i < a.Width * a.Height; i++) worst = Math.Max(worst, PixelDifference(glint, b, i));
            Assert.That(worst, Is.GreaterThan(0.2f));
        }
    }
}
