using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // The flow phase in double, so the shader never sees a float time that stutters after a day (Tools~/DESIGN.md,
    // "Time").
    internal static class WaterClock
    {
        // The largest float below 1: a double just under 1 must not round up to 1 and leave [0, 1).
        const float BelowOne = 1F - 1F / 16777216F;

        // (frac(t), frac(floor(t) * jump)), t = time * speed, exact for about 68 years at 0.25 Hz; NaN counts as 0.
        public static Vector4 FlowPhase(double time, float speed, Vector2 jump)
        {
            double t = time * speed;
            if (!Finite.Is(t)) t = 0.0;
            double cycles = Math.Floor(t);
            return new Vector4(
                Frac(t - cycles),
                Frac(cycles * Finite.Or(jump.x, 0F)),
                Frac(cycles * Finite.Or(jump.y, 0F)),
                0F);
        }

        static float Frac(double value)
        {
            if (!Finite.Is(value)) return 0F;
            float f = (float)(value - Math.Floor(value));
            return f < 1F ? f : BelowOne;
        }
    }
}
