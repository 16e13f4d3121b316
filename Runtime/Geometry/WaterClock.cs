using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // The water's animation clock (Tools~/DESIGN.md, "Time"). The shader's flow needs time only through
    // frac(t) and floor(t) * jump (mod 1), so C# computes those in double and the shader never sees a large
    // float time: after a day (86,400 s, above 2^16) a float's 24-bit mantissa resolves only 1/128 s,
    // coarser than a 60 Hz frame, and the water would stutter.
    internal static class WaterClock
    {
        // The largest float below 1: a double just under 1 must not round up to 1 and leave [0, 1).
        const float BelowOne = 1F - 1F / 16777216F;

        // _FlowPhase = (frac(t), frac(floor(t) * jump.x), frac(floor(t) * jump.y), 0) with t = time * speed,
        // all in double, each component in [0, 1). The products are exact while |floor(t)| < 2^29 cycles
        // (the jump is a float, 24 significant bits), about 68 years at 0.25 cycles per second.
        // NaN or infinite time * speed counts as t = 0 (phase (0, 0, 0, 0)); a NaN jump component as 0.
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
