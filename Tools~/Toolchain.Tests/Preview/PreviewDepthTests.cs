using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Preview;
using SailingPlus.ARWater.Tools.Preview.Scene;
using UnityEngine;
using static SailingPlus.ARWater.Tools.Tests.Preview.PreviewTestRenderer;

namespace SailingPlus.ARWater.Tools.Tests.Preview
{
    using ColorSpace = SailingPlus.ARWater.Tools.Preview.Scene.ColorSpace;

    // The depth tier in the preview (FrameSettings.EnvironmentDepth, preview --depth): the simulated room's depth
    // image written into the depth buffer as AR Foundation's background does, URP's depth texture copied after the
    // opaques, the water's _DEPTH variant. Each check returns what is wrong; the real render gives nothing and a
    // planted mistake is caught. (Without depth the golden images show the frame is unchanged.)
    public class PreviewDepthTests
    {
        // The tint alone over the room: refraction without offset (so "behind" is the very pixel), no reflection,
        // no distortion or glint, no virtual objects, no outline band, URP's opaque texture at full size. Per pixel the
        // frame is then (the tint as absorption) lerp(behind, behind * tint, cover) * edge + behind * (1 - edge), so the
        // tint's share can be read back.
        static FrameSettings Tint(EnvironmentDepthLevel level)
        {
            var s = Small();
            s.Effects = new Effects { Distortion = false, Refraction = true, Reflection = ReflectionMode.Off, Caustics = false, VirtualObjects = false };
            s.Water["_RefractionStrength"] = new[] { 0f };
            s.Water["_SpecularStrength"] = new[] { 0f };
            s.Water["_OutlineFade"] = new[] { 0f };
            s.OpaqueDownsampling = 1;
            s.EnvironmentDepth = level;
            return s;
        }

        static readonly float[] TintColor = { 0.20f, 0.55f, 0.60f };   // _WaterColor's default rgb (sRGB)
        const float DefaultCover = 0.25f;                              // _WaterColor's default alpha

        // Per water pixel the tint's share: dot(frame - behind, behind * tint - behind) / |behind * tint - behind|^2 in
        // linear colour; NaN outside the water or where the filtered colour is too close to what is behind to tell.
        static float[] TintShare(FrameSettings s, bool[] mask)
        {
            var with = Render(s).Frame;
            var bare = s.Clone();
            bare.Effects.Water = false;
            var behind = Render(bare).Frame;
            var share = new float[mask.Length];
            for (int i = 0; i < mask.Length; i++)
            {
                share[i] = float.NaN;
                if (!mask[i]) continue;
                var f = with.GetPixel(i % with.Width, i / with.Width);
                var b = behind.GetPixel(i % with.Width, i / with.Width);
                float[] F = { ColorSpace.SrgbToLinear(f.r), ColorSpace.SrgbToLinear(f.g), ColorSpace.SrgbToLinear(f.b) };
                float[] B = { ColorSpace.SrgbToLinear(b.r), ColorSpace.SrgbToLinear(b.g), ColorSpace.SrgbToLinear(b.b) };
                float num = 0f, den = 0f;
                for (int c = 0; c < 3; c++)
                {
                    float t = B[c] * ColorSpace.SrgbToLinear(TintColor[c]) - B[c];
                    num += (F[c] - B[c]) * t;
                    den += t * t;
                }
                if (den > 0.01f) share[i] = num / den;
            }
            return share;
        }

        static bool[] Mask(FrameSettings like)
        {
            var s = like.Clone();
            s.EnvironmentDepth = EnvironmentDepthLevel.None;   // the whole quad, nothing hidden or faded
            return WaterMask(s);
        }

        static float Median(IEnumerable<float> values)
        {
            var v = values.Where(x => !float.IsNaN(x)).OrderBy(x => x).ToList();
            return v.Count == 0 ? float.NaN : v[v.Count / 2];
        }

        // ---- absorption: deeper water behind the surface shows more tint ----

        // The water lifted above the floor, so the room lies behind it at a depth that grows towards its far edge
        // (the view ray crosses the gap ever more obliquely). Returns the problems, and the medians it saw.
        static List<string> AbsorptionProblems(Dictionary<string, float[]> waterOverrides, out string seen)
        {
            var problems = new List<string>();
            var renderer = Shared;
            Vector3 centre = renderer.Scene.WaterCentre;
            renderer.Scene.WaterCentre = centre + new Vector3(0f, 0.1f, 0f);
            try
            {
                var none = Tint(EnvironmentDepthLevel.None);
                var depth = Tint(EnvironmentDepthLevel.DepthTexture);
                foreach (var kv in waterOverrides) none.Water[kv.Key] = depth.Water[kv.Key] = kv.Value;
                bool[] mask = Mask(none);
                int width = none.Width;
                var rows = Enumerable.Range(0, mask.Length).Where(i => mask[i]).Select(i => i / width).ToList();
                int top = rows.Min(), bottom = rows.Max(), third = (bottom - top) / 3;
                float[] without = TintShare(none, mask), with = TintShare(depth, mask);
                IEnumerable<float> Rows(float[] share, int from, int to) => Enumerable.Range(0, mask.Length).Where(i => i / width >= from && i / width <= to).Select(i => share[i]);
                float plain = Median(without), all = Median(with);
                float far = Median(Rows(with, top, top + third)), near = Median(Rows(with, bottom - third, bottom));
                seen = $"without depth {plain:0.000}, with depth {all:0.000} (far third {far:0.000}, near third {near:0.000})";

                // The estimate itself: without depth the tint covers exactly _WaterColor's alpha.
                if (Math.Abs(plain - DefaultCover) > 0.03f) problems.Add($"without depth the tint's share is {plain:0.000}, not the material's {DefaultCover}: the estimate is off");
                if (!(all > plain + 0.1f)) problems.Add($"with 10 cm of room behind the water the tint's share ({all:0.000}) is not clearly above the paper's ({plain:0.000})");
                if (!(far > near + 0.05f)) problems.Add($"the tint does not grow where more water lies behind it: far third {far:0.000}, near third {near:0.000}");
            }
            finally
            {
                renderer.Scene.WaterCentre = centre;
            }
            return problems;
        }

        [Test]
        public void DeeperWaterBehindTheSurfaceShowsMoreTint()
        {
            var problems = AbsorptionProblems(new Dictionary<string, float[]>(), out string seen);
            Assert.That(problems, Is.Empty, seen);
            TestContext.WriteLine(seen);
        }

        [Test]
        public void AWaterThatAbsorbsNothingIsCaught()
        {
            var problems = AbsorptionProblems(new Dictionary<string, float[]> { ["_Absorption"] = new[] { 0f } }, out string seen);
            Assert.That(problems, Has.Some.Contain("not clearly above"), seen);
        }

        // ---- holes in the depth image: unknown, not deep water ----

        // The left half of the depth image has no estimate (ARCore's 0), so the background writes the far clip value
        // there (ARCoreBackground.shader does so for holes, for real objects nearer than the near plane and before the
        // first depth image). The water there must render as without depth, not as 20 m of water; the right half keeps
        // its depth. Returns the problems, and the medians it saw.
        static List<string> HoleProblems(PlantedFault fault, out string seen)
        {
            var problems = new List<string>();
            var none = Tint(EnvironmentDepthLevel.None);
            var depth = Tint(EnvironmentDepthLevel.DepthTexture);
            depth.DepthHoleFraction = 0.5f;
            depth.Fault = fault;
            bool[] mask = Mask(none);
            int width = none.Width;
            float[] without = TintShare(none, mask), with = TintShare(depth, mask);
            var inHole = Enumerable.Range(0, mask.Length).Where(i => mask[i] && i % width < width / 2 - 2).ToList();
            float plain = Median(inHole.Select(i => without[i])), hole = Median(inHole.Select(i => with[i]));
            int off = inHole.Count(i => !float.IsNaN(without[i]) && !float.IsNaN(with[i]) && Math.Abs(with[i] - without[i]) > 0.05f);
            seen = $"in the hole: without depth {plain:0.000}, with depth {hole:0.000}, {off} of {inHole.Count} pixels off by more than 0.05";
            if (inHole.Count < 500) problems.Add($"only {inHole.Count} water pixels in the hole");
            if (!(Math.Abs(hole - plain) < 0.02f)) problems.Add($"where the depth image has a hole the tint's share is {hole:0.000}, not the share without depth ({plain:0.000})");
            if (off > inHole.Count / 50) problems.Add($"{off} of {inHole.Count} pixels in the hole differ from the frame without depth");
            return problems;
        }

        [Test]
        public void WhereTheDepthImageHasAHoleTheWaterRendersAsWithoutDepth()
        {
            var problems = HoleProblems(PlantedFault.None, out string seen);
            Assert.That(problems, Is.Empty, seen);
            TestContext.WriteLine(seen);
        }

        [Test]
        public void AHoleReadAsFarDepthIsCaught()
        {
            var problems = HoleProblems(PlantedFault.DepthHoleAsFarDistance, out string seen);
            Assert.That(problems, Has.Some.Contain("not the share without depth"), seen);
        }

        // ---- the soft edge where a real object rises through the water ----

        // On the floor, where the hand lies and its arm rises towards the camera: the water's visibility per pixel
        // (its tint share against the share without depth): 0 hidden by the real arm, 1 over the floor, between
        // them where the water fades.
        static (int hidden, int fading, int full) Visibility(EnvironmentDepthLevel level)
        {
            var none = Tint(EnvironmentDepthLevel.None);
            bool[] mask = Mask(none);
            float[] reference = TintShare(none, mask);
            var s = Tint(level);
            float[] share = TintShare(s, mask);
            int hidden = 0, fading = 0, full = 0;
            for (int i = 0; i < mask.Length; i++)
            {
                if (float.IsNaN(share[i]) || float.IsNaN(reference[i]) || reference[i] < 0.1f) continue;
                float v = share[i] / reference[i];
                if (v < 0.1f) hidden++;
                else if (v > 0.15f && v < 0.85f) fading++;
                else if (v > 0.9f) full++;
            }
            return (hidden, fading, full);
        }

        // The depth image's noise around the table the water lies on: the water sunk 1 cm below the floor, so the floor
        // reads up to ~2 cm in front of it along the view rays, under half the band (3 % of ~1.8 m). The water must
        // stay fully visible there, not dimmed (a fade starting at the surface would show the noise as mottling).
        [Test]
        public void TheFloorReadingSlightlyInFrontOfTheWaterDoesNotDimIt()
        {
            // Away from the hand: the pixels the water on the floor shows fully with depth.
            var none = Tint(EnvironmentDepthLevel.None);
            bool[] mask = Mask(none);
            float[] reference = TintShare(none, mask), onFloor = TintShare(Tint(EnvironmentDepthLevel.DepthTexture), mask);
            var renderer = Shared;
            Vector3 centre = renderer.Scene.WaterCentre;
            renderer.Scene.WaterCentre = centre - new Vector3(0f, 0.01f, 0f);
            try
            {
                float[] share = TintShare(Tint(EnvironmentDepthLevel.DepthTexture), mask);
                var v = Enumerable.Range(0, mask.Length)
                    .Where(i => !float.IsNaN(share[i]) && !float.IsNaN(reference[i]) && reference[i] >= 0.1f && onFloor[i] / reference[i] > 0.98f)
                    .Select(i => share[i] / reference[i]).ToList();
                float median = Median(v);
                int dimmed = v.Count(x => x < 0.9f);
                string seen = $"visibility median {median:0.000}, {dimmed} of {v.Count} pixels below 0.9";
                TestContext.WriteLine(seen);
                Assert.That(v.Count, Is.GreaterThan(5000), seen);
                Assert.That(median, Is.GreaterThan(0.97f), "the water is dimmed by a surface within the noise tolerance: " + seen);
                Assert.That(dimmed, Is.LessThan(v.Count / 50), seen);
            }
            finally
            {
                renderer.Scene.WaterCentre = centre;
            }
        }

        [Test]
        public void TheWaterFadesSoftlyWhereTheHandRisesThroughItInsteadOfBeingCut()
        {
            var soft = Visibility(EnvironmentDepthLevel.DepthTexture);
            // Occlusion alone (no depth texture): the pulled depth test hides the arm, with a hard edge.
            var cut = Visibility(EnvironmentDepthLevel.DepthBuffer);
            string seen = $"depth texture: {soft}, depth buffer only: {cut} (hidden, fading, full)";
            TestContext.WriteLine(seen);
            Assert.That(soft.hidden, Is.GreaterThan(50), "the real arm in front of the water hides it: " + seen);
            Assert.That(cut.hidden, Is.GreaterThan(50), "occlusion hides the arm with the depth buffer alone too: " + seen);
            Assert.That(soft.full, Is.GreaterThan(soft.hidden * 5), "the floor the water lies on does not hide it: " + seen);
            Assert.That(cut.full, Is.GreaterThan(cut.hidden * 5), "nor with the depth buffer alone (the pulled test): " + seen);
            Assert.That(soft.fading, Is.GreaterThan(20), "a soft band around the hand: " + seen);
            Assert.That(soft.fading, Is.GreaterThan(cut.fading * 3 + 5), "the depth test alone cuts the water where the soft edge fades it: " + seen);
        }

        // ---- virtual objects crossing the water: the boats' hulls ----

        // Where the water visibly draws: opaque magenta water (every effect off, no outline band) against no water,
        // with the boats, at the frame's depth level and planted fault.
        static bool[] Drawn(FrameSettings like)
        {
            var s = like.Clone();
            s.Effects = new Effects { Distortion = false, Refraction = false, Reflection = ReflectionMode.Off, Caustics = false, VirtualObjects = true };
            s.Water.Clear();
            s.Water["_WaterColor"] = new[] { 1f, 0f, 1f, 1f };
            s.Water["_SpecularStrength"] = new[] { 0f };
            s.Water["_OutlineFade"] = new[] { 0f };
            var with = Render(s).Frame;
            s.Effects.Water = false;
            var without = Render(s).Frame;
            var drawn = new bool[with.Width * with.Height];
            for (int i = 0; i < drawn.Length; i++) drawn[i] = PixelDifference(with, without, i) > 0.1f;
            return drawn;
        }

        // The boats float in the water, so their hulls cross its surface: near the waterline a hull lies within the
        // band (bias * distance) in front of the water, where the pulled depth test lets the water win. Without depth
        // (the exact depth test) the water is hidden wherever a boat is in front of it; with the depth tier it must be
        // hidden there too, while elsewhere it shows exactly where the pulled test alone shows it (the floor it lies on,
        // in the depth buffer and read slightly in front, does not hide it). Returns the problems, and the counts it saw.
        static List<string> HullProblems(PlantedFault fault, out string seen)
        {
            var problems = new List<string>();
            var none = Small();
            none.Effects.VirtualObjects = true;
            var depth = none.Clone();
            depth.EnvironmentDepth = EnvironmentDepthLevel.DepthTexture;
            depth.Fault = fault;
            // The pulled test alone (before the depth image): the floor does not hide the water there (the tests above).
            var pulled = depth.Clone();
            pulled.Fault = PlantedFault.DepthImageWithheld;
            var quadSettings = none.Clone();
            quadSettings.Effects.VirtualObjects = false;
            bool[] quad = WaterMask(quadSettings), drawnNone = Drawn(none), drawnDepth = Drawn(depth), drawnPulled = Drawn(pulled);
            int inFront = 0, overdrawn = 0, shownPulled = 0, lost = 0;
            for (int i = 0; i < quad.Length; i++)
            {
                if (!quad[i]) continue;
                if (!drawnNone[i])
                {
                    inFront++;
                    if (drawnDepth[i]) overdrawn++;
                }
                else if (drawnPulled[i])
                {
                    shownPulled++;
                    if (!drawnDepth[i]) lost++;
                }
            }
            seen = $"{inFront} water pixels behind the boats, {overdrawn} of them drawn over with depth; of the {shownPulled} pixels the water shows on "
                   + $"without depth and with the pulled test alone, {lost} hidden";
            if (inFront < 100) problems.Add($"only {inFront} water pixels lie behind the boats: the scene does not test the hulls");
            if (overdrawn > inFront / 200) problems.Add($"the water draws over {overdrawn} of the {inFront} pixels where a boat is in front of it");
            // Away from the boats nothing may change: the floor the water lies on (and the real hand) as before.
            if (lost > shownPulled / 200) problems.Add($"the water is hidden on {lost} of {shownPulled} pixels where no boat is in front of it: the real surface counts as virtual");
            return problems;
        }

        [Test]
        public void TheWaterNeverDrawsOverAHullCrossingItsSurface()
        {
            var problems = HullProblems(PlantedFault.None, out string seen);
            Assert.That(problems, Is.Empty, seen);
            TestContext.WriteLine(seen);
        }

        // The depth tier as it was (the pulled test alone, no depth image): the hulls are drawn over near the waterline.
        [Test]
        public void WithoutTheDepthImageTheWaterDrawingOverTheHullsIsCaught()
        {
            var problems = HullProblems(PlantedFault.DepthImageWithheld, out string seen);
            Assert.That(problems, Has.Some.Contain("draws over"), seen);
            TestContext.WriteLine(seen);
        }

        // ---- the caustics plane and the boats ----

        // The caustics plane alone (no water) under the boats: the boats' pixels its light changes, at a depth level.
        // With depth it draws before the virtual opaques (CausticsPlacement.DrawQueue), so a hull within the band in
        // front of it covers its light instead of receiving it; without depth the exact depth test does the same.
        static (int boats, int lit) PlaneLightOnBoats(EnvironmentDepthLevel level, PlantedFault fault)
        {
            var s = Small();
            s.Effects = new Effects { Water = false, Caustics = true, CausticsTarget = CausticsTarget.Plane, VirtualObjects = true };
            s.EnvironmentDepth = level;
            s.Fault = fault;
            var lit = Render(s).Frame;
            var dark = s.Clone();
            dark.Effects.Caustics = false;
            var unlit = Render(dark).Frame;
            var empty = dark.Clone();
            empty.Effects.VirtualObjects = false;
            var room = Render(empty).Frame;
            int boats = 0, changed = 0;
            for (int i = 0; i < lit.Width * lit.Height; i++)
            {
                if (PixelDifference(unlit, room, i) < 0.05f) continue;   // no virtual object drawn here
                boats++;
                if (PixelDifference(lit, unlit, i) > 0.02f) changed++;
            }
            return (boats, changed);
        }

        [Test]
        public void WithDepthTheCausticsPlaneAddsNoLightToTheBoats()
        {
            var none = PlaneLightOnBoats(EnvironmentDepthLevel.None, PlantedFault.None);
            var depth = PlaneLightOnBoats(EnvironmentDepthLevel.DepthTexture, PlantedFault.None);
            var after = PlaneLightOnBoats(EnvironmentDepthLevel.DepthTexture, PlantedFault.CausticsAfterOpaques);
            string seen = $"boat pixels lit by the plane: without depth {none.lit} of {none.boats}, with depth {depth.lit} of {depth.boats}, "
                          + $"with depth drawn after the opaques {after.lit} of {after.boats}";
            TestContext.WriteLine(seen);
            Assert.That(depth.boats, Is.GreaterThan(500), seen);
            Assert.That(depth.lit, Is.LessThanOrEqualTo(depth.boats / 200), "the plane's light falls on the boats: " + seen);
            // The planted order: its pulled test lets the light onto the hulls within the band.
            Assert.That(after.lit, Is.GreaterThan(depth.lit + 20), seen);
        }
    }
}
