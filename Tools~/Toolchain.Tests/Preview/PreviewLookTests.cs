using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Preview;
using SailingPlus.ARWater.Tools.Tests.Textures;
using static SailingPlus.ARWater.Tools.Tests.Preview.PreviewTestRenderer;

namespace SailingPlus.ARWater.Tools.Tests.Preview
{

    // Issue 12, "make it look like water": properties of the rendered frame for each point (caustics as light in a
    // network, no shimmer, an empty reflection does not darken, no refraction leaks, a soft outline). Each check
    // returns what is wrong; the real render must give nothing, and a planted mistake must be caught.
    public class PreviewLookTests
    {
        const float Byte = 1f / 255f;

        // ---- caustics: light that adds, in connected lines ----

        // Caustics on or off at the preview's own size over the room, no sensor noise (the frames compare exactly),
        // the default pose: refraction (what the water's caustics light) and distortion, nothing else.
        static FrameSettings Caustics(bool on, bool plane = false, float? mode = null)
        {
            var s = Small(270, 600);
            s.SensorNoise = 0f;
            s.Effects = new Effects { Water = !plane, Refraction = true, Reflection = ReflectionMode.Off, Caustics = on, CausticsTarget = plane ? CausticsTarget.Plane : CausticsTarget.Water, VirtualObjects = false };
            if (mode is float m) s.Caustics["_CausticsMode"] = new[] { m };
            return s;
        }

        // Pixels of the water's (or plane's) screen area, the water drawn as the mask of both (same quad, same UV).
        static bool[] s_Area;
        static bool[] Area => s_Area ??= WaterMask(Caustics(false));

        // Light only adds: no pixel under the water gets darker with the caustics (beyond a byte of rounding), and
        // some get clearly brighter. Returns the brightened pixels too.
        static List<string> DarkeningProblems(FrameSettings on, FrameSettings off, out bool[] lit)
        {
            var problems = new List<string>();
            var a = Render(on).Frame;
            var b = Render(off).Frame;
            lit = new bool[Area.Length];
            int darker = 0, brighter = 0, area = 0;
            for (int i = 0; i < Area.Length; i++)
            {
                if (!Area[i]) continue;
                area++;
                float most = 0f, least = 0f;
                for (int c = 0; c < 3; c++)
                {
                    float d = a.Pixels[i * 4 + c] - b.Pixels[i * 4 + c];
                    most = Math.Max(most, d);
                    least = Math.Min(least, d);
                }
                if (least < -1.5f * Byte) darker++;
                if (most > 0.03f) { brighter++; lit[i] = true; }
            }
            if (darker > 0) problems.Add($"{darker} of {area} pixels under the caustics got darker");
            if (brighter < area / 50) problems.Add($"only {brighter} of {area} pixels got brighter: no caustics to see");
            return problems;
        }

        [Test]
        public void TheWatersCausticsOnlyAddLight()
        {
            var problems = DarkeningProblems(Caustics(true), Caustics(false), out _);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void ThePlanesCausticsOnlyAddLightAndPaintingThemIsCaught()
        {
            var problems = DarkeningProblems(Caustics(true, plane: true), Caustics(false, plane: true), out _);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
            // Planted: the plane drawn without its additive blend paints its dark gaps over the ground (as the paper's
            // alpha = saturate(r + g + b) did at the soft edge of its cells).
            var painted = Caustics(true, plane: true);
            painted.Fault = PlantedFault.CausticsOpaque;
            Assert.That(DarkeningProblems(painted, Caustics(false, plane: true), out _), Has.Some.Contains("darker"));
        }

        // The measure of "a network of lines, not isolated spots", on the pixels the caustics brighten (by more than
        // 0.03): connected, the largest 8-connected component holds more than a quarter of them (lines joined round
        // dark cells make one big component, isolated spots many small ones); and lines, not patches, fewer than 40 %
        // of them interior (all 8 neighbours lit; a line a few pixels wide has few, a blob most). Measured here: the
        // water's and the plane's baked caustics about 90 % connected with 15-20 % interior, the paper's sun map at
        // its default scale 100 % connected (its dense disks merge) with about 75 % interior.
        const double NetworkShare = 0.25, LineInterior = 0.40;

        static double ConnectedShare(FrameSettings on, FrameSettings off, out int lit, out double interior)
        {
            DarkeningProblems(on, off, out bool[] mask);
            int w = on.Width, h = on.Height, inner = 0, count = 0;
            for (int y = 1; y < h - 1; y++)
                for (int x = 1; x < w - 1; x++)
                {
                    if (!mask[y * w + x]) continue;
                    count++;
                    bool all = true;
                    for (int dy = -1; dy <= 1; dy++)
                        for (int dx = -1; dx <= 1; dx++)
                            all &= mask[(y + dy) * w + x + dx];
                    if (all) inner++;
                }
            interior = (double)inner / Math.Max(count, 1);
            return TextureChecks.LargestComponentShare(mask, on.Width, on.Height, wrap: false, out lit);
        }

        [Test]
        public void TheCausticsFormConnectedLinesAndTheSunMapsSpotsAreCaught()
        {
            double water = ConnectedShare(Caustics(true), Caustics(false), out int waterLit, out double waterInterior);
            double plane = ConnectedShare(Caustics(true, plane: true), Caustics(false, plane: true), out int planeLit, out double planeInterior);
            double sun = ConnectedShare(Caustics(true, plane: true, mode: 1f), Caustics(false, plane: true), out int sunLit, out double sunInterior);
            string seen = $"largest connected share: water {water:P0} of {waterLit} (interior {waterInterior:P0}), plane {plane:P0} of {planeLit} (interior {planeInterior:P0}), sun map {sun:P0} of {sunLit} (interior {sunInterior:P0})";
            TestContext.Progress.WriteLine(seen);
            Assert.That(water, Is.GreaterThan(NetworkShare), seen);
            Assert.That(plane, Is.GreaterThan(NetworkShare), seen);
            Assert.That(waterInterior, Is.LessThan(LineInterior), seen);
            Assert.That(planeInterior, Is.LessThan(LineInterior), seen);
            // Planted: the paper's sun-map ray (its own mode, kept for comparison) lights fat spots that merge.
            Assert.That(sun < NetworkShare || sunInterior > LineInterior, Is.True, seen);
        }

        // ---- no shimmer at phone size ----

        // Every effect at phone size, stills 1/30 s apart: at most 1 % of the water pixels change by more than 0.1 (a
        // tenth of the range), so the surface moves without sparkling noise; and some do change (it moves).
        static List<string> ShimmerProblems(Action<FrameSettings> plant, out string seen)
        {
            var problems = new List<string>();
            FrameSettings At(double t)
            {
                var s = new FrameSettings { Width = 1080, Height = 2400, Time = t, SensorNoise = 0f, CameraSupersampling = 1 };
                plant?.Invoke(s);
                return s;
            }
            var mask = WaterMask(At(2.0));
            var a = Render(At(2.0)).Frame;
            var b = Render(At(2.0 + 1.0 / 30.0)).Frame;
            int water = 0, jumped = 0, moved = 0;
            for (int i = 0; i < mask.Length; i++)
            {
                if (!mask[i]) continue;
                water++;
                float d = PixelDifference(a, b, i);
                if (d > 0.1f) jumped++;
                if (d > 1.5f * Byte) moved++;
            }
            double share = (double)jumped / water;
            seen = $"{jumped} of {water} water pixels ({share:P2}) change by more than 0.1 in 1/30 s; {moved} change at all";
            if (share > 0.01) problems.Add(seen + ": shimmer");
            if (moved < water / 200) problems.Add(seen + ": the water does not move");
            return problems;
        }

        [Test]
        public void StillsAThirtiethOfASecondApartDoNotShimmerAtPhoneSize()
        {
            var problems = ShimmerProblems(null, out string seen);
            TestContext.Progress.WriteLine(seen);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void FlowRacingAtAFrameRatesSpeedShimmersAndIsCaught()
        {
            // Planted: _FlowSpeed taken per frame at 30 fps (0.375 * 30 cycles per second): the ripples and the
            // caustics they carry boil.
            var problems = ShimmerProblems(s => s.Water["_FlowSpeed"] = new[] { 11.25f }, out string seen);
            TestContext.Progress.WriteLine(seen);
            Assert.That(problems, Has.Some.Contains("shimmer"));
        }

        // ---- an empty reflection does not darken ----

        // Looking down (the image): much of the reflection texture holds nothing. Flat water (no distortion,
        // so the reflection lookup is the pixel's own screen UV), no refraction, caustics or glint, a strong mirror.
        static FrameSettings LookingDown(bool reflection)
        {
            var s = Small(270, 600);
            s.Pose = CameraPath.Down;
            s.SensorNoise = 0f;
            s.Effects = new Effects { Distortion = false, Refraction = false, Reflection = reflection ? ReflectionMode.Planar : ReflectionMode.Off, Caustics = false, VirtualObjects = true };
            s.Water["_ReflectionStrength"] = new[] { 20f };
            s.Water["_SpecularStrength"] = new[] { 0f };
            s.Capture = Captures.Reflection;
            return s;
        }

        static List<string> EmptyReflectionProblems(PlantedFault fault, out string seen)
        {
            var problems = new List<string>();
            var on = LookingDown(true);
            on.Fault = fault;
            var with = Render(on);
            var without = Render(LookingDown(false)).Frame;
            var mask = WaterMask(LookingDown(false));
            // Which texels hold nothing: the real reflection pass's alpha (a planted clear colour would hide them).
            var reflection = Render(LookingDown(true)).Reflection;
            int empty = 0, darker = 0, filled = 0, changed = 0;
            for (int i = 0; i < mask.Length; i++)
            {
                if (!mask[i]) continue;
                int x = i % with.Frame.Width, y = i / with.Frame.Width;
                // The reflection texture is screen-aligned at half size: this pixel's texel, and its neighbours (the
                // bilinear lookup reads them too), all empty or all filled.
                int rx = x * reflection.Width / with.Frame.Width, ry = y * reflection.Height / with.Frame.Height;
                bool allEmpty = true, allFilled = true;
                for (int dy = -1; dy <= 1; dy++)
                    for (int dx = -1; dx <= 1; dx++)
                    {
                        float alpha = reflection[Math.Clamp(rx + dx, 0, reflection.Width - 1), Math.Clamp(ry + dy, 0, reflection.Height - 1), 3];
                        allEmpty &= alpha <= 0f;
                        allFilled &= alpha >= 1f;
                    }
                float d = PixelDifference(with.Frame, without, i);
                if (allEmpty)
                {
                    empty++;
                    if (d > 1.5f * Byte) darker++;
                }
                if (allFilled)
                {
                    filled++;
                    if (d > 0.02f) changed++;
                }
            }
            seen = $"{empty} water pixels over empty reflection texels, {darker} of them changed; {filled} over filled ones, {changed} changed";
            if (empty < mask.Count(m => m) / 20) problems.Add(seen + ": too few empty texels to judge");
            if (darker > 0) problems.Add(seen + ": an empty reflection darkens the water");
            if (changed < filled / 4) problems.Add(seen + ": the reflection itself does not show");
            return problems;
        }

        [Test]
        public void AnEmptyReflectionShowsWhatIsBehindTheWater()
        {
            var problems = EmptyReflectionProblems(PlantedFault.None, out string seen);
            TestContext.Progress.WriteLine(seen);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void AReflectionClearedToOpaqueBlackIsCaught()
        {
            // Planted: the reflection target cleared with alpha 1, as if its alpha were ignored: empty texels are black.
            Assert.That(EmptyReflectionProblems(PlantedFault.ReflectionAlphaIgnored, out _), Has.Some.Contains("darkens"));
        }

        // ---- no refraction leaks ----

        // The green capsule standing on the water (in front of it: it is drawn over the water, which is transparent and
        // behind it), strong refraction, nothing else: the water beside it must not show its green (the floor seen
        // through the water is orange, so green there can only come from the capsule).
        static FrameSettings Leak(bool boat, float strength, PlantedFault fault)
        {
            var s = Small(270, 600);
            s.SensorNoise = 0f;
            s.Effects = new Effects { Refraction = true, Reflection = ReflectionMode.Off, Caustics = false, VirtualObjects = boat, OnlyGroups = boat ? new[] { "capsule" } : null };
            s.Water["_RefractionStrength"] = new[] { strength };
            // Steep ripples, as the paper's full normal strength, so the offset reaches well past the sail's edges.
            s.Water["_NormalStrength"] = new[] { 1f };
            s.Water["_SpecularStrength"] = new[] { 0f };
            s.Fault = fault;
            return s;
        }

        static List<string> LeakProblems(PlantedFault fault, out string seen)
        {
            const float strength = 0.1f;
            var problems = new List<string>();
            var with = Render(Leak(true, strength, fault)).Frame;
            var without = Render(Leak(false, strength, fault)).Frame;
            int w = with.Width, h = with.Height;
            // Where the capsule is drawn in front of the water: its pixels (the frame without water, with and without
            // it) over the water's area that the water does not cover (its mask with the capsule).
            var water = WaterMask(Leak(true, strength, PlantedFault.None));
            var waterWithoutBoat = WaterMask(Leak(false, strength, PlantedFault.None));
            var bare = Leak(true, strength, PlantedFault.None);
            bare.Effects.Water = false;
            var bareWith = Render(bare).Frame;
            bare.Effects.VirtualObjects = false;
            var bareWithout = Render(bare).Frame;
            var inFront = new bool[w * h];
            for (int i = 0; i < inFront.Length; i++)
                inFront[i] = PixelDifference(bareWith, bareWithout, i) > 0.02f && !water[i] && waterWithoutBoat[i];
            // The reach of the refraction offset: strength times a steep normal's xz (0.5), in pixels per axis.
            int rx = (int)Math.Ceiling(strength * 0.5f * w), ry = (int)Math.Ceiling(strength * 0.5f * h);
            bool Near(bool[] m, int x, int y, int ax, int ay)
            {
                for (int yy = Math.Max(0, y - ay); yy <= Math.Min(h - 1, y + ay); yy++)
                    for (int xx = Math.Max(0, x - ax); xx <= Math.Min(w - 1, x + ax); xx++)
                        if (m[yy * w + xx]) return true;
                return false;
            }
            int candidates = 0, leaks = 0;
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++)
                {
                    int i = y * w + x;
                    // Water pixels the offset can carry the capsule into, beyond the 3 pixels URP's 2x-downsampled
                    // opaque texture and its bilinear lookup blur across its edge.
                    if (!water[i] || !Near(inFront, x, y, rx, ry) || Near(inFront, x, y, 3, 3)) continue;
                    candidates++;
                    float r = with.Pixels[i * 4], g = with.Pixels[i * 4 + 1];
                    if (g > r + 0.05f && PixelDifference(with, without, i) > 0.1f) leaks++;
                }
            seen = $"{leaks} of {candidates} water pixels within reach of the capsule show its green";
            if (candidates < 200) problems.Add(seen + ": too few pixels to judge");
            if (leaks > candidates / 200) problems.Add(seen + ": refraction leaks what is in front of the water");
            return problems;
        }

        [Test]
        public void RefractionShowsNothingInFrontOfTheWater()
        {
            var problems = LeakProblems(PlantedFault.None, out string seen);
            TestContext.Progress.WriteLine(seen);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void RefractionWithoutItsLeakTestIsCaught()
        {
            // Planted: today's water, no _REFRACTION_DEPTH: the offset lookup lands on the capsule.
            var problems = LeakProblems(PlantedFault.RefractionLeaks, out string seen);
            TestContext.Progress.WriteLine(seen);
            Assert.That(problems, Has.Some.Contains("leaks"));
        }

        // ---- a soft outline ----

        // Every effect, the default pose, no virtual objects (their silhouettes would count as outline): how much the
        // water changes the frame, by distance from its outline.
        static List<string> OutlineProblems(PlantedFault fault, out string seen)
        {
            var problems = new List<string>();
            var s = Small(270, 600);
            s.SensorNoise = 0f;
            s.Effects.VirtualObjects = false;
            s.Fault = fault;
            var mask = WaterMask(s);
            var with = Render(s).Frame;
            var bare = s.Clone();
            bare.Effects.Water = false;
            var without = Render(bare).Frame;
            int w = with.Width, h = with.Height;
            // Pixel distance to the nearest pixel outside the water (4-connected breadth-first search).
            var distance = Enumerable.Repeat(int.MaxValue, w * h).ToArray();
            var queue = new Queue<int>();
            for (int i = 0; i < mask.Length; i++)
                if (!mask[i]) { distance[i] = 0; queue.Enqueue(i); }
            while (queue.Count > 0)
            {
                int p = queue.Dequeue(), x = p % w, y = p / w;
                foreach (var (nx, ny) in new[] { (x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1) })
                {
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    int q = ny * w + nx;
                    if (distance[q] > distance[p] + 1) { distance[q] = distance[p] + 1; queue.Enqueue(q); }
                }
            }
            double edge = 0, inner = 0;
            int edgeCount = 0, innerCount = 0;
            for (int i = 0; i < mask.Length; i++)
            {
                if (!mask[i]) continue;
                float d = PixelDifference(with, without, i);
                if (distance[i] <= 1) { edge += d; edgeCount++; }
                else if (distance[i] >= 20) { inner += d; innerCount++; }
            }
            edge /= Math.Max(edgeCount, 1);
            inner /= Math.Max(innerCount, 1);
            seen = $"the water changes the frame by {edge:0.####} on average on its outermost pixels ({edgeCount} px), {inner:0.####} 20 px or more inside ({innerCount} px)";
            if (innerCount < 1000 || edgeCount < 100) problems.Add(seen + ": too few pixels to judge");
            if (edge > 0.25 * inner) problems.Add(seen + ": a hard edge");
            return problems;
        }

        [Test]
        public void TheWaterFadesOutOverItsOutlineBand()
        {
            var problems = OutlineProblems(PlantedFault.None, out string seen);
            TestContext.Progress.WriteLine(seen);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void AHardOutlineIsCaught()
        {
            Assert.That(OutlineProblems(PlantedFault.HardOutline, out _), Has.Some.Contains("hard edge"));
        }
    }
}
