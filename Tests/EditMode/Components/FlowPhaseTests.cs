using NUnit.Framework;
using UnityEngine;

namespace SailingPlus.ARWater.Tests
{
    // What WaterSurface pushes as _FlowPhase each frame, from the time and the material's _FlowSpeed and _JumpU/_JumpV.
    public class FlowPhaseTests
    {
        static readonly Vector2 s_Jump = new Vector2(0.24f, 0.2f);

        [Test]
        public void ThePhaseIsTheWrappedTimeAndJumpsOfTheWholeCycles()
        {
            // t = 2.5 s at 1 cycle/s: progress 0.5 and two whole cycles of jump.
            Vector4 phase = FlowProperties.Phase(2.5, 1f, s_Jump);
            Assert.That(phase.x, Is.EqualTo(0.5f).Within(1e-6f));
            Assert.That(phase.y, Is.EqualTo(0.48f).Within(1e-6f));
            Assert.That(phase.z, Is.EqualTo(0.4f).Within(1e-6f));
            Assert.That(phase.w, Is.EqualTo(0f));
        }

        [Test]
        public void TheMaterialsSpeedScalesTime()
        {
            // 10 s at 0.25 cycles/s is 2.5 cycles.
            Vector4 slow = FlowProperties.Phase(10.0, 0.25f, s_Jump);
            Vector4 fast = FlowProperties.Phase(2.5, 1f, s_Jump);
            Assert.That(Vector4.Distance(slow, fast), Is.LessThan(1e-6f));
        }

        [Test]
        public void OnlyTheJumpsXyMatter()
        {
            Vector4 a = FlowProperties.Phase(7.3, 0.25f, s_Jump);
            Vector4 b = FlowProperties.Phase(7.3, 0.25f, new Vector4(0.24f, 0.2f, 99f, -3f));
            Assert.That(a, Is.EqualTo(b));
        }

        [Test]
        public void AfterADayThePhaseIsStillWrappedAndExact()
        {
            // In float, time * speed at t = 1 day would have lost the fraction; the push keeps it exact.
            double day = 86400.0;
            Vector4 phase = FlowProperties.Phase(day + 0.5 / 0.25, 0.25f, s_Jump);
            Assert.That(phase.x, Is.EqualTo(0.5f).Within(1e-4f));
            Assert.That(phase.y, Is.InRange(0f, 1f));
            Assert.That(phase.z, Is.InRange(0f, 1f));
        }
    }
}
