using System;
using System.Numerics;
using NUnit.Framework;
using Vector2 = UnityEngine.Vector2;
using Vector4 = UnityEngine.Vector4;

namespace SailingPlus.ARWater.Tests
{
    public class WaterClockTests
    {
        const double Day = 86400.0;
        static readonly Vector2 DefaultJump = new Vector2(0.24F, 0.2F); // the water material's _JumpU, _JumpV
        const float FlowOffset = -0.5F, Tiling = 3F;                    // the material's defaults

        // frac(cycles * jump) computed exactly: a float is mantissa / 2^k, so the product is an integer over 2^k.
        static double ExactFracOfProduct(double cycles, float jump)
        {
            double mantissa = jump;
            int k = 0;
            while (mantissa != Math.Floor(mantissa)) { mantissa *= 2.0; k++; }
            BigInteger denominator = BigInteger.One << k;
            BigInteger product = new BigInteger(cycles) * new BigInteger(mantissa);
            BigInteger remainder = ((product % denominator) + denominator) % denominator;
            return (double)remainder / (double)denominator;
        }

        static void AssertExact(double time, float speed, Vector2 jump)
        {
            double t = time * speed;
            double cycles = Math.Floor(t);
            Vector4 phase = WaterClock.FlowPhase(time, speed, jump);
            string at = " at time " + time + " s, speed " + speed;
            Assert.That(phase.x, Is.EqualTo(t - cycles).Within(6e-8), "frac(t)" + at);
            Assert.That(phase.y, Is.EqualTo(ExactFracOfProduct(cycles, jump.x)).Within(6e-8), "jump x" + at);
            Assert.That(phase.z, Is.EqualTo(ExactFracOfProduct(cycles, jump.y)).Within(6e-8), "jump y" + at);
            Assert.That(phase.w, Is.EqualTo(0F));
        }

        [Test]
        public void FlowPhase_AtZeroIsZero()
            => Assert.That(WaterClock.FlowPhase(0.0, 0.25F, DefaultJump), Is.EqualTo(new Vector4(0F, 0F, 0F, 0F)));

        [TestCase(0.0)]
        [TestCase(Day)]
        [TestCase(Day + 1.0 / 60.0)]
        [TestCase(7.0 * Day + 0.3)]
        [TestCase(365.0 * Day + 12.345)]
        [TestCase(-Day - 0.7)]
        public void FlowPhase_MatchesTheExactComputationAfterDays(double time)
        {
            AssertExact(time, 0.25F, DefaultJump);
            AssertExact(time, 1F, DefaultJump);
            AssertExact(time, 0.3F, new Vector2(-0.37F, 0.1F));
        }

        [Test]
        public void FlowPhase_KeepsPrecisionWhereAFloatTimeWouldNot()
        {
            // One frame after a day: a float time in seconds (what _Time.y is) can't resolve it.
            double time = Day + 1.0 / 60.0;
            float naive = (float)time - (float)Math.Floor((float)time);
            double exact = time - Math.Floor(time);
            Assert.That(Math.Abs(naive - exact), Is.GreaterThan(1e-3), "premise: float time is too coarse here");
            Assert.That(WaterClock.FlowPhase(time, 1F, DefaultJump).x, Is.EqualTo(exact).Within(6e-8));
        }

        [Test]
        public void FlowPhase_StaysInZeroToOne()
        {
            var rng = new Random(51);
            double[] specials = { 1.0 - 1e-12, 21600.0 - 1e-9, -1e-12, 1e12 + 0.5, -3e9 };
            for (int i = 0; i < 2000 + specials.Length; i++)
            {
                double time = i < specials.Length ? specials[i] : (rng.NextDouble() - 0.3) * Math.Pow(10.0, rng.Next(0, 10));
                float speed = i < specials.Length ? 1F : (float)(rng.NextDouble() * 4.0 - 1.0);
                var jump = new Vector2((float)(rng.NextDouble() * 2.0 - 1.0), (float)(rng.NextDouble() * 2.0 - 1.0));
                Vector4 phase = WaterClock.FlowPhase(time, speed, jump);
                for (int c = 0; c < 3; c++)
                    Assert.That(phase[c] >= 0F && phase[c] < 1F, Is.True, "component " + c + " = " + phase[c].ToString("R") + " at t = " + time * speed);
                Assert.That(phase.w, Is.EqualTo(0F));
            }
        }

        [Test]
        public void FlowPhase_NonFiniteInputIsDefined()
        {
            var zero = new Vector4(0F, 0F, 0F, 0F);
            Assert.That(WaterClock.FlowPhase(double.NaN, 0.25F, DefaultJump), Is.EqualTo(zero));
            Assert.That(WaterClock.FlowPhase(double.PositiveInfinity, 0.25F, DefaultJump), Is.EqualTo(zero));
            Assert.That(WaterClock.FlowPhase(double.NegativeInfinity, 0.25F, DefaultJump), Is.EqualTo(zero));
            Assert.That(WaterClock.FlowPhase(10.0, float.NaN, DefaultJump), Is.EqualTo(zero));
            Assert.That(WaterClock.FlowPhase(10.0, float.PositiveInfinity, DefaultJump), Is.EqualTo(zero));
            Vector4 nanJump = WaterClock.FlowPhase(10.5, 1F, new Vector2(float.NaN, 0.2F));
            Assert.That(nanJump.x, Is.EqualTo(0.5F));
            Assert.That(nanJump.y, Is.EqualTo(0F), "NaN jump counts as 0");
            Assert.That(nanJump.z, Is.EqualTo(ExactFracOfProduct(10.0, 0.2F)).Within(6e-8));
        }

        // Catlike Coding's FlowUVW ("Texture Distortion") at the unwrapped time, in double:
        //   time = t + noise; progress = frac(time + phaseOffset);
        //   uv' = (uv - flow * (progress + flowOffset)) * tiling + phaseOffset + (time - progress) * jump.
        static void Catlike(double uvX, double uvY, double flowX, double flowY, Vector2 jump, double t, double noise, double phaseOffset,
            out double x, out double y, out double weight, out double progress)
        {
            double time = t + noise;
            progress = time + phaseOffset - Math.Floor(time + phaseOffset);
            x = (uvX - flowX * (progress + FlowOffset)) * Tiling + phaseOffset + (time - progress) * jump.x;
            y = (uvY - flowY * (progress + FlowOffset)) * Tiling + phaseOffset + (time - progress) * jump.y;
            weight = 1.0 - Math.Abs(1.0 - 2.0 * progress);
        }

        // The shader's wrapped form (Tools~/DESIGN.md, "Time"), in float as the GPU computes it.
        static void Wrapped(float uvX, float uvY, float flowX, float flowY, Vector2 jump, Vector4 phase, float noise, float phaseOffset,
            out float x, out float y, out float weight)
        {
            float s = phase.x + noise + phaseOffset;
            float progress = s - (float)Math.Floor(s);
            float cycles = s - progress;
            x = (uvX - flowX * (progress + FlowOffset)) * Tiling + phaseOffset + phase.y + cycles * jump.x;
            y = (uvY - flowY * (progress + FlowOffset)) * Tiling + phaseOffset + phase.z + cycles * jump.y;
            weight = 1F - Math.Abs(1F - 2F * progress);
        }

        static double Mod1Distance(double a, double b)
        {
            double d = a - b;
            return Math.Abs(d - Math.Round(d));
        }

        [Test]
        public void ShaderUV_EqualsCatlikeFlowAtTheUnwrappedTime()
        {
            // The wrapped form equals Catlike's FlowUVW mod 1 in UV, up to a constant shift of phaseOffset * jump
            // for phase B (Catlike's (time - progress) is a half-integer there): time-independent, so no seam.
            var rng = new Random(52);
            double[] starts = { 0.0, Day, 7.0 * Day, 365.0 * Day };
            foreach (double start in starts)
            {
                for (int i = 0; i < 500; i++)
                {
                    double time = start + rng.NextDouble() * 100.0;
                    float speed = (float)(0.05 + rng.NextDouble());
                    float uvX = (float)rng.NextDouble(), uvY = (float)rng.NextDouble();
                    float flowX = (float)(rng.NextDouble() * 2.0 - 1.0), flowY = (float)(rng.NextDouble() * 2.0 - 1.0);
                    float noise = (float)rng.NextDouble();
                    Vector4 phase = WaterClock.FlowPhase(time, speed, DefaultJump);
                    foreach (float phaseOffset in new[] { 0F, 0.5F })
                    {
                        Catlike(uvX, uvY, flowX, flowY, DefaultJump, time * speed, noise, phaseOffset, out double cx, out double cy, out double cw, out double progress);
                        Wrapped(uvX, uvY, flowX, flowY, DefaultJump, phase, noise, phaseOffset, out float wx, out float wy, out float ww);
                        string at = "time " + time + ", speed " + speed + ", phase offset " + phaseOffset;
                        Assert.That(ww, Is.EqualTo(cw).Within(1e-5), "weight, " + at);
                        // At a progress wrap the weight is 0 and float rounding may pick either side: nothing is seen.
                        if (progress < 1e-4 || progress > 1.0 - 1e-4) continue;
                        Assert.That(Mod1Distance(wx, cx + phaseOffset * DefaultJump.x), Is.LessThan(2e-5), "u, " + at);
                        Assert.That(Mod1Distance(wy, cy + phaseOffset * DefaultJump.y), Is.LessThan(2e-5), "v, " + at);
                    }
                }
            }
        }

        [Test]
        public void ShaderUV_IsContinuousAcrossAPhaseWrap()
        {
            const float speed = 0.25F, noise = 0.37F;
            const double step = 1e-4; // cycles either side of the wrap
            const float uvX = 0.3F, uvY = 0.8F, flowX = 0.9F, flowY = -0.6F;
            foreach (double wrap in new[] { 1.0, 21600.0, 151200.0, 7889400.0 }) // 4 s, a day, a week, a year at 0.25 /s
            {
                foreach (float phaseOffset in new[] { 0F, 0.5F })
                {
                    Vector4 before = WaterClock.FlowPhase((wrap - step) / speed, speed, DefaultJump);
                    Vector4 after = WaterClock.FlowPhase((wrap + step) / speed, speed, DefaultJump);
                    Assert.That(before.x, Is.GreaterThan(0.99F), "test setup: the phase wraps in between");
                    Assert.That(after.x, Is.LessThan(0.01F), "test setup: the phase wraps in between");
                    Wrapped(uvX, uvY, flowX, flowY, DefaultJump, before, noise, phaseOffset, out float bx, out float by, out float bw);
                    Wrapped(uvX, uvY, flowX, flowY, DefaultJump, after, noise, phaseOffset, out float ax, out float ay, out float aw);
                    // Over 2 * step cycles the UV flows by flow * tiling * 2 * step; the jump bookkeeping adds nothing.
                    double expectedMove = Tiling * 2.0 * step;
                    string at = "wrap at cycle " + wrap + ", phase offset " + phaseOffset;
                    Assert.That(Mod1Distance(ax, bx), Is.LessThan(expectedMove * Math.Abs(flowX) + 1e-5), "u jumps, " + at);
                    Assert.That(Mod1Distance(ay, by), Is.LessThan(expectedMove * Math.Abs(flowY) + 1e-5), "v jumps, " + at);
                    Assert.That(Math.Abs(aw - bw), Is.LessThan(4.0 * step + 1e-5), "weight jumps, " + at);
                }
            }
        }
    }
}
