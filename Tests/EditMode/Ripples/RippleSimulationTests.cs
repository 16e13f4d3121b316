using System;
using NUnit.Framework;
using UnityEngine;

namespace SailingPlus.ARWater.Tests
{
    // The discrete equations of the ripples (RippleSimulation), run on the CPU: energy, stability and frame-rate
    // independence. Tools~/Toolchain.Tests/Ripples runs the shader on lavapipe against the same functions.
    public class RippleSimulationTests
    {
        const int N = 32;
        static readonly Vector2 Cell = new Vector2(1f / 256f, 1f / 256f);
        const float StepLength = 1f / 120f;

        sealed class Grid
        {
            public float[] current = new float[N * N], previous = new float[N * N], next = new float[N * N];

            public void Step(in RippleCoefficients k)
            {
                RippleSimulation.Step(current, previous, next, N, N, k);
                float[] old = previous;
                previous = current;
                current = next;
                next = old;
            }

            // The energy of the last step (previous -> current).
            public double Energy(in RippleCoefficients k) => RippleSimulation.Energy(previous, current, N, N, k);
        }

        static Grid Dropped(float x = 12.3f, float y = 17.8f)
        {
            var g = new Grid();
            RippleSimulation.AddSource(g.current, g.previous, N, N, new Vector4(x, y, 4f, 2f));
            return g;
        }

        [Test]
        public void ADropsEnergyFallsAtEveryStepWithDamping()
        {
            var k = RippleSimulation.Coefficients(0.25f, 1f, 0.3f, StepLength, Cell);
            Grid g = Dropped();
            g.Step(k);
            double first = g.Energy(k), last = first;
            for (int i = 0; i < 3000; i++)
            {
                g.Step(k);
                double e = g.Energy(k);
                Assert.That(e, Is.LessThanOrEqualTo(last * (1 + 1e-6) + 1e-12), "step " + i);
                last = e;
            }
            Assert.That(last, Is.LessThan(first * 0.2), "25 s of damping at 1/s must take most of the energy");
        }

        [Test]
        public void ADropsEnergyIsConservedWithoutDampingOrEdgeLoss()
        {
            var k = RippleSimulation.Coefficients(0.25f, 0f, 0f, StepLength, Cell);
            Grid g = Dropped();
            g.Step(k);
            double first = g.Energy(k);
            Assert.That(first, Is.GreaterThan(0.0));
            for (int i = 0; i < 3000; i++)
            {
                g.Step(k);
                Assert.That(Math.Abs(g.Energy(k) - first), Is.LessThanOrEqualTo(1e-3 * first), "step " + i);
            }
        }

        // The ring of a drop in the middle reaches the edge, comes back (mirror edges) and fades.
        [Test]
        public void ARingReflectsOffTheEdgeAndFades()
        {
            var k = RippleSimulation.Coefficients(0.25f, 0.6f, 0.3f, StepLength, Cell);
            Grid g = Dropped(15.5f, 15.5f);
            float centreStart = Math.Abs(g.current[16 * N + 16]);
            // Out to the edge (16 cells at 64 cells per second) and back: the centre moves again from the reflection.
            float quietest = float.MaxValue, echo = 0f;
            for (int i = 1; i <= 120 * 2; i++)
            {
                g.Step(k);
                float centre = Math.Abs(g.current[16 * N + 16]);
                if (i > 20 && i < 40) quietest = Math.Min(quietest, centre);
                if (i > 50 && i < 110) echo = Math.Max(echo, centre);
            }
            Assert.That(echo, Is.GreaterThan(2f * quietest), "the reflected ring comes back to the centre");
            for (int i = 0; i < 120 * 20; i++) g.Step(k);
            float peak = 0f;
            foreach (float h in g.current) peak = Math.Max(peak, Math.Abs(h));
            Assert.That(peak, Is.LessThan(0.02f * centreStart), "after 20 s the ring has faded");
        }

        // Every allowed setting is stable: the wave speed is clamped to the limit, and at the limit nothing grows.
        [TestCase(1000f, 0f, 0f)]
        [TestCase(1000f, 0f, 1f)]
        [TestCase(1000f, 100f, 1f)]
        [TestCase(0.31f, 0f, 0f)]
        public void EverySettingIsStable(float speed, float damping, float edgeLoss)
        {
            var k = RippleSimulation.Coefficients(speed, damping, edgeLoss, StepLength, Cell);
            Assert.That(k.kx + k.kz, Is.LessThanOrEqualTo(RippleSimulation.MaximumCourant + 1e-5f));
            Assert.That(k.waveSpeed, Is.LessThanOrEqualTo(RippleSimulation.MaximumWaveSpeed(StepLength, Cell)));
            Grid g = Dropped();
            for (int i = 0; i < 5000; i++)
            {
                g.Step(k);
                if (i % 10 == 0) RippleSimulation.AddSource(g.current, g.previous, N, N, new Vector4(i % N, (i * 7) % N, 2f, 0.5f));
            }
            foreach (float h in g.current) Assert.That(float.IsFinite(h) && Math.Abs(h) < 1000f, "height " + h);
        }

        [Test]
        public void TheLimitIsCdtSqrtOfTheInverseCellsSquaredAndNonSquareCellsAreClamped()
        {
            var cell = new Vector2(0.004f, 0.002f);
            float max = RippleSimulation.MaximumWaveSpeed(StepLength, cell);
            double courant = max * StepLength * Math.Sqrt(1.0 / (cell.x * cell.x) + 1.0 / (cell.y * cell.y));
            Assert.That(courant, Is.EqualTo(Math.Sqrt(RippleSimulation.MaximumCourant)).Within(1e-5));
            Assert.That(Math.Sqrt(RippleSimulation.MaximumCourant), Is.LessThan(1.0));
            var k = RippleSimulation.Coefficients(10f, 0f, 0f, StepLength, cell);
            Assert.That(k.kx + k.kz, Is.EqualTo(RippleSimulation.MaximumCourant).Within(1e-4f));
            Assert.That(k.waveSpeed, Is.EqualTo(max).Within(1e-6f));
        }

        [Test]
        public void NonFiniteSettingsGiveAStillSurfaceNotNaN()
        {
            var k = RippleSimulation.Coefficients(float.NaN, float.PositiveInfinity, float.NaN, StepLength, Cell);
            Assert.That(float.IsFinite(k.kx) && float.IsFinite(k.kz) && float.IsFinite(k.damping) && float.IsFinite(k.edgeDamping));
            Assert.That(k.waveSpeed, Is.EqualTo(0f));
        }

        [Test]
        public void ABurstOf100SourcesLeavesNoNaN()
        {
            var k = RippleSimulation.Coefficients(1000f, 0.6f, 0.3f, StepLength, Cell);
            var g = new Grid();
            var random = new System.Random(14);
            for (int i = 0; i < 100; i++)
                RippleSimulation.AddSource(g.current, g.previous, N, N,
                    new Vector4((float)random.NextDouble() * 40f - 4f, (float)random.NextDouble() * 40f - 4f, (float)random.NextDouble() * 6f, (float)random.NextDouble() * 20f - 10f));
            for (int i = 0; i < 2000; i++) g.Step(k);
            foreach (float h in g.current) Assert.That(float.IsFinite(h), "height " + h);
        }

        // The same schedule of whole steps at any frame rate: 10 minutes at 30 and at 60 fps give the same surface.
        [Test]
        public void TenMinutesAt30And60FpsGiveTheSameSurface()
        {
            float[] at30 = Simulate(30, out long steps30), at60 = Simulate(60, out long steps60);
            Assert.That(steps30, Is.EqualTo(600L * 60), "fixed steps at 30 fps");
            Assert.That(steps60, Is.EqualTo(steps30), "fixed steps at 60 fps");
            Assert.That(at60, Is.EqualTo(at30), "surfaces");
        }

        // The frame loop of WaterRipples.Simulate on the CPU: the emulated clock sums float frame times in double.
        static float[] Simulate(int fps, out long steps)
        {
            const int rate = 60, subSteps = 2;
            var k = RippleSimulation.Coefficients(0.25f, 0.02f, 0.1f, 1f / (rate * subSteps), Cell);
            Grid g = Dropped();
            double time = 0.0;
            float frame = 1f / fps;
            steps = 0;
            for (int f = 0; f < 600 * fps; f++)
            {
                time += frame;
                int due = RippleSimulation.DueSteps(time, rate, steps, WaterRipples.MaximumStepsPerFrame, out long skipped);
                steps += due + skipped;
                for (int s = 0; s < due * subSteps; s++) g.Step(k);
            }
            return g.current;
        }

        [Test]
        public void DueStepsCountsWholeStepsAndSkipsTheBacklogOfAHitch()
        {
            Assert.That(RippleSimulation.DueSteps(0.0, 60, 0, 8, out _), Is.EqualTo(0));
            Assert.That(RippleSimulation.DueSteps(1.0 / 60 - 1e-9, 60, 0, 8, out _), Is.EqualTo(1), "a step a few ns short counts");
            Assert.That(RippleSimulation.DueSteps(1.5 / 60, 60, 1, 8, out _), Is.EqualTo(0));
            Assert.That(RippleSimulation.DueSteps(2.0, 60, 0, 8, out long skipped), Is.EqualTo(8));
            Assert.That(skipped, Is.EqualTo(112));
            Assert.That(RippleSimulation.DueSteps(double.NaN, 60, 0, 8, out _), Is.EqualTo(0));
        }

        [Test]
        public void TheGridCoversTheWaterAtTheCellSizeWithinItsLimits()
        {
            Assert.That(RippleSimulation.Resolution(new Vector2(1f, 1f), 1f / 256f), Is.EqualTo(new Vector2Int(256, 256)));
            Assert.That(RippleSimulation.Resolution(new Vector2(2f, 0.5f), 1f / 256f), Is.EqualTo(new Vector2Int(512, 128)));
            Assert.That(RippleSimulation.Resolution(new Vector2(100f, 0.001f), 1f / 256f), Is.EqualTo(new Vector2Int(RippleSimulation.MaximumResolution, RippleSimulation.MinimumResolution)));
            Assert.That(RippleSimulation.Resolution(new Vector2(float.NaN, 1f), 0f), Is.EqualTo(new Vector2Int(RippleSimulation.MinimumResolution, RippleSimulation.MinimumResolution)));
        }

        [Test]
        public void APinchKeepsTheGridUntilTheWaterIsAQuarterLargerOrSmaller()
        {
            var grid = new Vector2Int(256, 256);
            Assert.That(RippleSimulation.NeedsNewGrid(grid, new Vector2Int(300, 256)), Is.False);
            Assert.That(RippleSimulation.NeedsNewGrid(grid, new Vector2Int(210, 256)), Is.False);
            Assert.That(RippleSimulation.NeedsNewGrid(grid, new Vector2Int(330, 256)), Is.True);
            Assert.That(RippleSimulation.NeedsNewGrid(grid, new Vector2Int(256, 200)), Is.True);
            Assert.That(RippleSimulation.NeedsNewGrid(default, grid), Is.True, "no grid yet");
        }

        [Test]
        public void ASourceIsASmoothBumpOfItsRadius()
        {
            Assert.That(RippleSimulation.SourceWeight(5f, 5f, 5f, 5f, 3f), Is.EqualTo(1f).Within(1e-6f));
            Assert.That(RippleSimulation.SourceWeight(6.5f, 5f, 5f, 5f, 3f), Is.EqualTo(0.5f).Within(1e-6f));
            Assert.That(RippleSimulation.SourceWeight(8f, 5f, 5f, 5f, 3f), Is.EqualTo(0f).Within(1e-6f));
            Assert.That(RippleSimulation.SourceWeight(20f, 5f, 5f, 5f, 3f), Is.EqualTo(0f).Within(1e-6f));
        }

        [Test]
        public void AFlatSurfaceStaysFlatAndAnEdgeCellMirrorsItself()
        {
            var k = RippleSimulation.Coefficients(0.25f, 0.6f, 0.3f, StepLength, Cell);
            var g = new Grid();
            for (int i = 0; i < N * N; i++) g.current[i] = g.previous[i] = 3f;
            g.Step(k);
            foreach (float h in g.current) Assert.That(h, Is.EqualTo(3f).Within(1e-6f));
            Assert.That(RippleSimulation.IsEdge(0, 5, N, N) && RippleSimulation.IsEdge(N - 1, 5, N, N) && RippleSimulation.IsEdge(5, N - 1, N, N));
            Assert.That(RippleSimulation.IsEdge(1, 1, N, N), Is.False);
        }
    }
}
