using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater;
using SailingPlus.ARWater.Tools.Preview;
using UnityEngine;
using UnityEngine.Emulation;

namespace SailingPlus.ARWater.Tools.Tests.Preview
{
    // preview --play: the sample scene played in one emulated session and drawn on lavapipe. A short run at a small
    // size through the command itself writes the frames and the log; the water shows where the tap put it only after
    // the tap; nothing but info messages is logged. Each check returns what is wrong, so planted mistakes show it
    // catches them.
    [NonParallelizable]
    public class PreviewPlayTests
    {
        const int Width = 90, Height = 200;
        const double Seconds = 2.0;

        [TearDown]
        public void TearDown()
        {
            Engine.Reset();
            Engine.isPlaying = false;
        }

        static SamplePlay.Options Short(PlayFault fault = PlayFault.None)
            => new SamplePlay.Options { Width = Width, Height = Height, Seconds = Seconds, Fault = fault };

        // What is wrong with a run's frames: none, too few, or the water not appearing at the tapped point after the
        // tap (the window round the tap point barely changes between two frames before it, and must change far more
        // between the last frame before it and the last frame).
        static List<string> FrameProblems(IReadOnlyList<Image> frames, IReadOnlyList<int> frameNumbers, Vector2 tapScreen, int tapFrame)
        {
            var problems = new List<string>();
            int expected = (int)Math.Ceiling(Seconds / SamplePlay.Step / 3.0);
            if (frames.Count != expected) problems.Add($"{frames.Count} frames, expected {expected}");
            if (frames.Count < 3) return problems;
            if (frames.Any(f => f.Width != Width || f.Height != Height)) problems.Add("a frame of the wrong size");
            int before = -1;
            for (int i = 0; i < frameNumbers.Count; i++)
                if (frameNumbers[i] < tapFrame) before = i;
            if (before < 1) return problems.Append("no two frames before the tap").ToList();
            var at = new Vector2Int((int)tapScreen.x, Height - 1 - (int)tapScreen.y);
            float noise = WindowDifference(frames[before - 1], frames[before], at);
            float placed = WindowDifference(frames[before], frames[frames.Count - 1], at);
            if (!(placed > 0.06f && placed > 4f * noise))
                problems.Add($"the tapped point changes by {placed:0.000} once the water is placed (frames before the tap differ by {noise:0.000} there)");
            return problems;
        }

        // Mean absolute channel difference over a 15 x 15 window round a pixel (row 0 at the top).
        static float WindowDifference(Image a, Image b, Vector2Int centre)
        {
            double sum = 0;
            int n = 0;
            for (int y = Math.Max(0, centre.y - 7); y <= Math.Min(a.Height - 1, centre.y + 7); y++)
                for (int x = Math.Max(0, centre.x - 7); x <= Math.Min(a.Width - 1, centre.x + 7); x++)
                {
                    var p = a.GetPixel(x, y);
                    var q = b.GetPixel(x, y);
                    sum += Math.Abs(p.r - q.r) + Math.Abs(p.g - q.g) + Math.Abs(p.b - q.b);
                    n += 3;
                }
            return (float)(sum / n);
        }

        static int TapEndFrame(IReadOnlyList<ScriptedEvent> events) => events.Where(e => e.Kind == "tap").Max(e => e.Frame);

        [Test]
        public void TheCommandPlaysTheSampleIntoFramesAndALogWithTheWaterPlacedByTheTap()
        {
            string dir = Path.Combine(Path.GetTempPath(), "arwater-play-" + Guid.NewGuid().ToString("N"));
            try
            {
                var output = new StringWriter();
                TextWriter saved = Console.Out;
                Console.SetOut(output);
                int rc;
                try
                {
                    rc = PreviewCommand.Run(new[] { "--play", "2", "--size", $"{Width}x{Height}", "--out", dir });
                }
                finally
                {
                    Console.SetOut(saved);
                }
                Assert.That(rc, Is.EqualTo(0), output.ToString());
                ApngAnimation animation = Apng.Read(Path.Combine(dir, "play.png"));
                string[] log = File.ReadAllLines(Path.Combine(dir, "play.log"));

                // The same script the command ran: where and when it tapped.
                var events = SamplePlay.DefaultScript((int)Math.Round(Seconds / SamplePlay.Step), Vector2.zero, Width);
                int tapEnd = TapEndFrame(events);
                string tapLine = log.FirstOrDefault(l => l.Contains("event: tap: finger 0 down at ("));
                Assert.That(tapLine, Is.Not.Null, string.Join("\n", log));
                string[] xy = tapLine.Substring(tapLine.IndexOf("at (", StringComparison.Ordinal) + 4).TrimEnd(')').Split(", ");
                var tap = new Vector2(float.Parse(xy[0], CultureInfo.InvariantCulture), float.Parse(xy[1], CultureInfo.InvariantCulture));
                var numbers = Enumerable.Range(0, animation.Frames.Count).Select(i => 1 + 3 * i).ToList();
                Assert.That(FrameProblems(animation.Frames, numbers, tap, tapEnd), Is.Empty);
                Assert.That(animation.DelaysSeconds.All(d => Math.Abs(d - 0.1) < 1e-9), Is.True, "10 fps");

                Assert.That(log.Where(l => l.Contains(") Error:") || l.Contains(") Warning:") || l.Contains(") Exception:") || l.Contains(") Assert:")), Is.Empty);
                Assert.That(log.Count(l => l.Contains("event: panel: ")), Is.EqualTo(13), "the header hiding and showing the panel, each effect off and on, the reflection's three modes, two quality tiers");
                Assert.That(log, Does.Contain("water first drawn at frame " + tapEnd), "the tap placed the water on the frame it ended");
            }
            finally
            {
                if (Directory.Exists(dir)) Directory.Delete(dir, true);
            }
        }

        [Test]
        public void ThePinchResizesTheWaterAndThePanelSwitchesWhatRuns()
        {
            SamplePlay.Result r = SamplePlay.Run(PreviewTestRenderer.Shared, Short());
            Assert.That(r.Problems, Is.Empty);
            Assert.That(r.FinalWaterScale, Is.EqualTo(1.3f).Within(0.03f), "the pinch spread the fingers 1.3 times as far");
            Assert.That(r.SimulatedSeconds, Is.EqualTo(Seconds).Within(1e-6));
            // The sample's AR components ran on the simulated AR data: ARLightEstimation pointed the scene's light as
            // the estimate (the room's window light) and the frames were lit with it; ARWaterDepth found no depth.
            Vector3 towards = PreviewTestRenderer.Shared.Scene.Light.DirectionToLight;
            Assert.That(r.LastFrame.MainLightDirection, Is.Not.Null);
            Assert.That(Vector3.Angle(r.LastFrame.MainLightDirection.Value, towards), Is.LessThan(0.5f));
            Assert.That(r.LastFrame.DepthLevel, Is.EqualTo(EnvironmentDepthLevel.None));
            Assert.That(r.LastFrame.Reflection, Is.EqualTo(ReflectionDecision.Render), "the panel pass ends with every effect back on");
        }

        // The sample's AR plane (its plane prefab over the found floor) is drawn while placing, over a good part of the
        // frame, and not from the frame the tap places the water on.
        static List<string> PlaneProblems(SamplePlay.Result r)
        {
            var problems = new List<string>();
            int tapEnd = TapEndFrame(r.Events);
            int pixels = Width * Height;
            if (!r.FrameNumbers.Where((f, i) => f < tapEnd && r.PlanePixels[i] > pixels / 5).Any())
                problems.Add($"no frame before the tap (frame {tapEnd}) shows the floor's plane over a fifth of the frame");
            foreach (var (f, i) in r.FrameNumbers.Select((f, i) => (f, i)).Where(x => x.f >= tapEnd && r.PlanePixels[x.i] > 0))
                problems.Add($"frame {f}, after the tap, draws the plane ({r.PlanePixels[i]} pixels)");
            return problems;
        }

        [Test]
        public void ThePlanesShowWhilePlacingAndNotOnceTheWaterIsPlaced()
        {
            SamplePlay.Result r = SamplePlay.Run(PreviewTestRenderer.Shared, Short());
            Assert.That(PlaneProblems(r), Is.Empty);
        }

        // Planted: without TapToPlace nothing is placed and nothing hides the planes.
        [Test]
        public void WithoutTapToPlaceThePlanesStayAndTheCheckSaysSo()
        {
            SamplePlay.Result r = SamplePlay.Run(PreviewTestRenderer.Shared, Short(PlayFault.TapToPlaceDisabled));
            Assert.That(PlaneProblems(r), Has.Some.Contains("after the tap, draws the plane"));
        }

        // The scripted tap on the placed water drops a ring: the energy of the sample's WaterRipples state, drawn into the
        // frames, jumps right after it (before it only the boats' wakes from the pinch, dying down). Planted: TapToPlace
        // disabled (no water, no ring) fails here.
        [Test]
        public void ATapOnThePlacedWaterMakesARing()
        {
            SamplePlay.Result r = SamplePlay.Run(PreviewTestRenderer.Shared, Short());
            Assert.That(RingProblems(r), Is.Empty);
        }

        [Test]
        public void WithoutTapToPlaceThereIsNoRingAndTheCheckSaysSo()
        {
            SamplePlay.Result r = SamplePlay.Run(PreviewTestRenderer.Shared, Short(PlayFault.TapToPlaceDisabled));
            Assert.That(RingProblems(r), Is.Not.Empty);
        }

        static List<string> RingProblems(SamplePlay.Result r)
        {
            var problems = new List<string>();
            int ringFrame = r.Events.Where(e => e.Kind == "ring").Max(e => e.Frame);
            int lastBefore = r.FrameNumbers.FindLastIndex(f => f < ringFrame);
            int firstAfter = r.FrameNumbers.FindIndex(f => f >= ringFrame + 3);
            if (lastBefore < 0 || firstAfter < 0) return problems.Append("no frames around the ring tap").ToList();
            double before = r.RippleEnergy[lastBefore], after = r.RippleEnergy[firstAfter];
            if (!(after > 1e-6 && after > 2.0 * before))
                problems.Add($"the ripples' energy is {after:G3} just after the ring tap, {before:G3} just before it");
            return problems;
        }

        // On a phone with depth ARWaterDepth gives the AR camera the depth tier, and the frames are drawn with it.
        [Test]
        public void OnAPhoneWithDepthARWaterDepthDecidesTheTier()
        {
            var o = Short();
            o.Depth = true;
            SamplePlay.Result r = SamplePlay.Run(PreviewTestRenderer.Shared, o);
            Assert.That(r.Problems, Is.Empty);
            Assert.That(r.LastFrame.DepthLevel, Is.EqualTo(EnvironmentDepthLevel.DepthTexture));
            Assert.That(r.LastFrame.Water.IsKeywordEnabled("_DEPTH"), Is.True, "the water's depth variant");
        }

        // Planted: TapToPlace disabled. The run logs nothing wrong, but the frames show no water where the tap was.
        [Test]
        public void TheFrameCheckCatchesATapThatPlacesNothing()
        {
            SamplePlay.Result r = SamplePlay.Run(PreviewTestRenderer.Shared, Short(PlayFault.TapToPlaceDisabled));
            Assert.That(r.FirstFrameWithWater, Is.EqualTo(-1));
            var problems = FrameProblems(r.Frames, r.FrameNumbers, r.TapScreen, TapEndFrame(r.Events));
            Assert.That(problems.Any(p => p.Contains("once the water is placed")), Is.True, string.Join("; ", problems));
        }

        // Planted: the water's material removed. WaterSurface says so in the log, and the command would exit 1.
        [Test]
        public void AReportedProblemIsCaughtInTheLog()
        {
            SamplePlay.Result r = SamplePlay.Run(PreviewTestRenderer.Shared, Short(PlayFault.WaterMaterialMissing));
            Assert.That(r.Problems, Is.Not.Empty, string.Join("\n", r.Log));
        }
    }
}
